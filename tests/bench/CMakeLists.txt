# Google Benchmark programs: built with the project and run by hand (docs/performance.md). Speed
# is measured here, never asserted. Each program also runs once, briefly, as the test
# bench.<program> (label bench), so that a benchmark that no longer runs, reports an error, or
# allocates where it counts allocations fails a test instead of waiting for the next measurement.
find_package(benchmark REQUIRED)
add_custom_target(birp_benchmarks)  # all of them, for a build preset's target list

# birp_benchmark(name [SMOKE_FILTER regex] sources...): SMOKE_FILTER selects what the test runs
# (Google Benchmark's --benchmark_filter; a leading - leaves out what matches).
function(birp_benchmark name)
  cmake_parse_arguments(PARSE_ARGV 1 arg "" "SMOKE_FILTER" "")
  add_executable(${name} ${arg_UNPARSED_ARGUMENTS})
  target_link_libraries(${name} PRIVATE birp::birp birp_test_support benchmark::benchmark_main
                                        birp_warnings)
  add_dependencies(birp_benchmarks ${name})
  if(NOT arg_SMOKE_FILTER)
    set(arg_SMOKE_FILTER ".")
  endif()
  add_test(NAME bench.${name}
           COMMAND ${name} --benchmark_min_time=0.01 --benchmark_filter=${arg_SMOKE_FILTER})
  set_tests_properties(bench.${name} PROPERTIES
    LABELS bench
    FAIL_REGULAR_EXPRESSION "ERROR OCCURRED;allocs=[1-9]")
endfunction()

birp_benchmark(libbirp_bench product_of_experts_bench.cpp linear_quadratic_tracker_bench.cpp
               inverse_kinematics_bench.cpp)

if(BIRP_HOSTED)
  birp_benchmark(runtime_bench runtime_cycle_bench.cpp)
  target_link_libraries(runtime_bench PRIVATE birp::runtime)
  target_compile_definitions(runtime_bench PRIVATE BIRP_GOLDEN_DIR="${PROJECT_SOURCE_DIR}/tests/golden")
  if(TARGET birp_offline)
    # The dense batch oracle at T = 200 takes minutes and gigabytes: measured, not smoke-run.
    birp_benchmark(offline_bench SMOKE_FILTER -GenerateDense offline_bench.cpp)
    target_link_libraries(offline_bench PRIVATE birp_offline)
  endif()
endif()
