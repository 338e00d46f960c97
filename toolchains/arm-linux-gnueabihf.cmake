# 32-bit ARM Linux controllers (Debian armhf): ARMv7-A, Thumb-2, VFPv3-D16, hard-float calls.
set(BIRP_TARGET_TRIPLE arm-linux-gnueabihf)
set(BIRP_TARGET_PROCESSOR armv7l)
set(BIRP_QEMU_USER qemu-arm)
set(BIRP_CPU_FLAGS -march=armv7-a+fp -mfpu=vfpv3-d16 -mfloat-abi=hard -mthumb)
include(${CMAKE_CURRENT_LIST_DIR}/linux-arm-common.cmake)
