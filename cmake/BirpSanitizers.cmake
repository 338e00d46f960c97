# Sanitizers apply to the whole build (third-party code included) so that reports have full stacks.
if(BIRP_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-sanitize-recover=all -fno-omit-frame-pointer)
  add_link_options(-fsanitize=address,undefined)
endif()

# The fuzz build (clang): every first- and third-party object carries libFuzzer's coverage
# instrumentation; only the fuzz targets link libFuzzer's main (tests/fuzz/CMakeLists.txt).
option(BIRP_LIBFUZZER "Build the fuzz targets with libFuzzer (clang only)" OFF)
if(BIRP_LIBFUZZER)
  if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
    message(FATAL_ERROR "BIRP_LIBFUZZER needs clang (the fuzz preset sets it)")
  endif()
  add_compile_options(-fsanitize=fuzzer-no-link)
endif()
