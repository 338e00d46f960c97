# One interface target carries the project's warning set; every first-party target links it.
add_library(birp_warnings INTERFACE)
target_compile_options(birp_warnings INTERFACE
  -Wall -Wextra -Wpedantic -Wconversion -Wsign-conversion -Wshadow -Wdouble-promotion
  -Wold-style-cast -Wcast-align -Wnon-virtual-dtor -Woverloaded-virtual -Wnull-dereference
  -Wformat=2 -Wimplicit-fallthrough -Wmisleading-indentation)
# Linux's bcm_msg_head ends in a zero-length array, which clang's -Wpedantic names at every use.
if(CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
  target_compile_options(birp_warnings INTERFACE -Wno-zero-length-array)
endif()
# GCC's own (the fuzz build uses clang, which has none of them).
if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
  target_compile_options(birp_warnings INTERFACE -Wduplicated-cond -Wduplicated-branches
                                                 -Wlogical-op)
  # A cast from std::size_t to std::uint32_t is needed where they differ (LP64) and "useless"
  # where they coincide (ILP32): the warning is only meaningful on 64-bit targets.
  if(CMAKE_SIZEOF_VOID_P EQUAL 8)
    target_compile_options(birp_warnings INTERFACE -Wuseless-cast)
  endif()
endif()
# 32-bit ARM GCC notes that passing some aggregates changed ABI in GCC 7.1: irrelevant when
# everything is built by one compiler.
if(CMAKE_SYSTEM_PROCESSOR MATCHES "^arm")
  target_compile_options(birp_warnings INTERFACE -Wno-psabi)
endif()
if(BIRP_WERROR)
  target_compile_options(birp_warnings INTERFACE -Werror)
endif()
