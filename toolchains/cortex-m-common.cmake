# Shared by the Cortex-M toolchain files, which set BIRP_CPU_FLAGS and BIRP_QEMU_MACHINE before
# including it. Debian's gcc-arm-none-eabi with newlib-nano; no OS, no heap use, no exceptions.
set(CMAKE_SYSTEM_NAME Generic)
set(CMAKE_SYSTEM_PROCESSOR arm)

# CPU flags and the C++ dialect of the robot side ride on the compiler command itself (mandatory
# arguments, a documented CMake form), so that a user's -DCMAKE_CXX_FLAGS=... cannot drop them:
# with CMAKE_CXX_FLAGS_INIT it did, and an armv4t soft-float build came out. newlib-nano's
# headers come with nano.specs, so it belongs to compiling as well as linking.
set(BIRP_TARGET_FLAGS ${BIRP_CPU_FLAGS} --specs=nano.specs)
set(CMAKE_C_COMPILER arm-none-eabi-gcc ${BIRP_TARGET_FLAGS})
set(CMAKE_CXX_COMPILER arm-none-eabi-g++ ${BIRP_TARGET_FLAGS} -fno-exceptions -fno-rtti)
# Size policy, not ABI: a user may replace these. -fno-math-errno lets sqrt become vsqrt.
set(CMAKE_C_FLAGS_INIT "-ffunction-sections -fdata-sections -fno-math-errno")
set(CMAKE_CXX_FLAGS_INIT "-ffunction-sections -fdata-sections -fno-math-errno")
set(CMAKE_EXE_LINKER_FLAGS_INIT "--specs=nosys.specs -Wl,--gc-sections")
# Nothing links without a board's startup code and memory layout (tests/mcu has one).
set(CMAKE_TRY_COMPILE_TARGET_TYPE STATIC_LIBRARY)

set(CMAKE_FIND_ROOT_PATH /usr/lib/arm-none-eabi)
set(CMAKE_FIND_ROOT_PATH_MODE_PROGRAM NEVER)
set(CMAKE_FIND_ROOT_PATH_MODE_LIBRARY ONLY)
set(CMAKE_FIND_ROOT_PATH_MODE_INCLUDE ONLY)
set(CMAKE_FIND_ROOT_PATH_MODE_PACKAGE BOTH)  # Eigen's (header-only) config is the host's

# ctest runs images on an emulated MPS2 board: semihosting carries the output and main's exit
# code back; -icount shift=0 makes the virtual clock count instructions (1 ns each), so that the
# SysTick readings of tests/mcu are deterministic instruction counts. The image path follows.
set(CMAKE_CROSSCOMPILING_EMULATOR
    qemu-system-arm -M ${BIRP_QEMU_MACHINE} -nographic -monitor none
    -semihosting-config enable=on,target=native -icount shift=0 -kernel)
