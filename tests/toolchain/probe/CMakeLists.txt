# A one-object project that check_cpu_flags.cmake configures with this build's toolchain file and
# a user's CMAKE_CXX_FLAGS, to see which CPU the object is built for.
cmake_minimum_required(VERSION 3.25)
project(birp_toolchain_probe LANGUAGES CXX)
add_library(probe OBJECT probe.cpp)
