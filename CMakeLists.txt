cmake_minimum_required(VERSION 3.25)
project(birp VERSION 0.1.0 DESCRIPTION "Bimanual coordination by relative parameterization"
        LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)
set(CMAKE_ARCHIVE_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/lib)
set(CMAKE_LIBRARY_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/lib)

# A bare-metal toolchain turns the hosted parts off: only libbirp, the runtime's portable core and
# the MCU test images build.
option(BIRP_HOSTED "Build the Linux parts: offline tool, drivers, the runtime's Linux side" ON)
option(BIRP_BUILD_OFFLINE "Build the workstation tool (offline/; needs BIRP_HOSTED)" ON)
option(BIRP_BUILD_TESTS "Build the GoogleTest suites" ON)
option(BIRP_BUILD_BENCHMARKS "Build the Google Benchmark programs (tests/bench/)" ON)
# The Python module: AUTO builds it when python3-dev and pybind11-dev are there (and says why
# not otherwise), ON requires them, OFF skips it. Never in cross builds: no interpreter there.
set(BIRP_BUILD_PYTHON AUTO CACHE STRING "Build the Python module (python/): AUTO, ON or OFF")
set_property(CACHE BIRP_BUILD_PYTHON PROPERTY STRINGS AUTO ON OFF)
option(BIRP_WERROR "Treat compiler warnings as errors" OFF)
option(BIRP_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
set(BIRP_SHARED_DIR "${PROJECT_SOURCE_DIR}/../shared" CACHE PATH
    "The shared folder beside the checkout (paper, docs, third-party data read by tests)")

list(APPEND CMAKE_MODULE_PATH ${PROJECT_SOURCE_DIR}/cmake)
include(GNUInstallDirs)
include(BirpWarnings)
include(BirpSanitizers)
include(BirpPrecompiledHeaders)

# Eigen is header-only; cross builds use the host's copy (see docs/cross-compiling.md).
find_package(Eigen3 3.4 REQUIRED NO_MODULE)

# Before the product folders: python/ registers its pytest files itself.
if(BIRP_BUILD_TESTS)
  enable_testing()
endif()

add_subdirectory(libbirp)
add_subdirectory(runtime)
if(BIRP_HOSTED)
  include(BirpHostHeaders)
  add_subdirectory(drivers)
  if(BIRP_BUILD_OFFLINE)
    add_subdirectory(offline)
  endif()
  if(NOT BIRP_BUILD_PYTHON STREQUAL "OFF" AND BIRP_BUILD_OFFLINE AND NOT CMAKE_CROSSCOMPILING)
    add_subdirectory(python)
  else()
    message(STATUS "birp: the Python module is not built (BIRP_BUILD_PYTHON=${BIRP_BUILD_PYTHON}, "
                   "BIRP_BUILD_OFFLINE=${BIRP_BUILD_OFFLINE}, cross: ${CMAKE_CROSSCOMPILING})")
  endif()
endif()

include(BirpInstall)
if(BIRP_HOSTED)
  add_subdirectory(packaging)
endif()

if(BIRP_BUILD_TESTS)
  add_subdirectory(tests)
endif()
