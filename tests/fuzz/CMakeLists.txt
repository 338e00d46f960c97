# Fuzz targets for the code fed from the bus. Each is a libFuzzer target
# (LLVMFuzzerTestOneInput); with GCC it links fuzz_driver.cpp, which runs a bounded, seeded number
# of random inputs, and a ctest (label fuzz) runs each so that CI can fail on a crash. With
# clang, -DBIRP_LIBFUZZER=ON builds them against libFuzzer instead for open-ended runs.
option(BIRP_LIBFUZZER "Build the fuzz targets with libFuzzer (clang only)" OFF)

function(birp_fuzz_target name runs)
  add_executable(${name} ${ARGN})
  target_link_libraries(${name} PRIVATE birp_drivers_core birp::birp birp_warnings)
  if(BIRP_LIBFUZZER)
    target_compile_options(${name} PRIVATE -fsanitize=fuzzer)
    target_link_options(${name} PRIVATE -fsanitize=fuzzer)
  else()
    target_sources(${name} PRIVATE fuzz_driver.cpp)
    add_test(NAME fuzz.${name} COMMAND ${name} --runs ${runs} --seed 20261213)
    set_tests_properties(fuzz.${name} PROPERTIES LABELS fuzz)
  endif()
endfunction()

birp_fuzz_target(leader_pose_fuzz 500000 leader_pose_fuzz.cpp)
birp_fuzz_target(arm_master_fuzz 200000 arm_master_fuzz.cpp)
birp_fuzz_target(simulated_arm_fuzz 200000 simulated_arm_fuzz.cpp)
