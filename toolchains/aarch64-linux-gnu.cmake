# 64-bit ARM Linux controllers (Debian arm64). Generic ARMv8-A, Debian's ABI: no CPU-specific
# tuning, so the binaries run on any ARMv8-A core (Cortex-A53 in the emulated VM, A72, ...).
set(BIRP_TARGET_TRIPLE aarch64-linux-gnu)
set(BIRP_TARGET_PROCESSOR aarch64)
set(BIRP_QEMU_USER qemu-aarch64)
set(BIRP_CPU_FLAGS -march=armv8-a)
include(${CMAKE_CURRENT_LIST_DIR}/linux-arm-common.cmake)
