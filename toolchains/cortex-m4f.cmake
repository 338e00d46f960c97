# Cortex-M4 with the single-precision FPU (FPv4-SP-D16), hard-float calls. Tests run on QEMU's
# mps2-an386 (a Cortex-M4 on an MPS2 board).
set(BIRP_CPU_FLAGS -mcpu=cortex-m4 -mfpu=fpv4-sp-d16 -mfloat-abi=hard -mthumb)
set(BIRP_QEMU_MACHINE mps2-an386)
include(${CMAKE_CURRENT_LIST_DIR}/cortex-m-common.cmake)
