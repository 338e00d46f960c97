# Google Benchmark programs: built with the project, run by hand or by scripts/bench, never as
# tests (speed is measured here, not asserted).
find_package(benchmark REQUIRED)

function(birp_benchmark name)
  add_executable(${name} ${ARGN})
  target_link_libraries(${name} PRIVATE birp::birp birp_test_support benchmark::benchmark_main
                                        birp_warnings)
endfunction()

birp_benchmark(libbirp_bench product_of_experts_bench.cpp linear_quadratic_tracker_bench.cpp
               inverse_kinematics_bench.cpp)

if(BIRP_HOSTED)
  birp_benchmark(runtime_bench runtime_cycle_bench.cpp)
  target_link_libraries(runtime_bench PRIVATE birp::runtime)
  target_compile_definitions(runtime_bench PRIVATE BIRP_GOLDEN_DIR="${PROJECT_SOURCE_DIR}/tests/golden")
  if(TARGET birp_offline)
    birp_benchmark(offline_bench offline_bench.cpp)
    target_link_libraries(offline_bench PRIVATE birp_offline)
  endif()
endif()
