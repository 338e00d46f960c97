# Cortex-M7 with the double-precision FPU (FPv5-D16), hard-float calls. Tests run on QEMU's
# mps2-an500 (a Cortex-M7 on an MPS2 board).
set(BIRP_CPU_FLAGS -mcpu=cortex-m7 -mfpu=fpv5-d16 -mfloat-abi=hard -mthumb)
set(BIRP_QEMU_MACHINE mps2-an500)
include(${CMAKE_CURRENT_LIST_DIR}/cortex-m-common.cmake)
