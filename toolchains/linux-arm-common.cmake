# Shared by the ARM Linux toolchain files, which set BIRP_TARGET_TRIPLE, BIRP_TARGET_PROCESSOR,
# BIRP_QEMU_USER and BIRP_CPU_FLAGS before including it. Compilers and sysroots are Debian's
# g++-<triple> packages; tests run under qemu-user, which sees the host's files (../shared too).
set(CMAKE_SYSTEM_NAME Linux)
set(CMAKE_SYSTEM_PROCESSOR ${BIRP_TARGET_PROCESSOR})

# The CPU flags are part of the compiler command (a documented CMake form: items after the
# compiler are mandatory arguments), not CMAKE_CXX_FLAGS_INIT, which a user's
# -DCMAKE_CXX_FLAGS=... silently replaces. tests/toolchain checks that they survive.
set(CMAKE_C_COMPILER ${BIRP_TARGET_TRIPLE}-gcc ${BIRP_CPU_FLAGS})
set(CMAKE_CXX_COMPILER ${BIRP_TARGET_TRIPLE}-g++ ${BIRP_CPU_FLAGS})

set(CMAKE_FIND_ROOT_PATH /usr/${BIRP_TARGET_TRIPLE})
set(CMAKE_FIND_ROOT_PATH_MODE_PROGRAM NEVER)
set(CMAKE_FIND_ROOT_PATH_MODE_LIBRARY ONLY)
set(CMAKE_FIND_ROOT_PATH_MODE_INCLUDE ONLY)
# Header-only packages (Eigen, nlohmann_json) are found on the host: with ONLY, find_package
# fails on them. Packages with compiled libraries must not be found this way (GoogleTest is built
# from source in cross builds, see cmake/BirpGoogleTest.cmake).
set(CMAKE_FIND_ROOT_PATH_MODE_PACKAGE BOTH)

# ctest (and gtest_discover_tests) run the target's binaries through this.
set(CMAKE_CROSSCOMPILING_EMULATOR ${BIRP_QEMU_USER} -L /usr/${BIRP_TARGET_TRIPLE})
