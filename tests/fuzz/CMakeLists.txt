# Fuzz targets for every parser of outside input (docs/reliability.md): the model blob, the
# demonstration files (canonical CSV, NPY, Motive take), task JSON, the robot programs' leader
# trajectory and joint limits, birp-runtime's configuration and task files, and the code fed from the bus (leader pose, CANopen/CiA 402 master,
# simulated drives). Each is a libFuzzer target (LLVMFuzzerTestOneInput) and a ctest (label fuzz)
# over its seeds (made by make_seeds.py, with Debian's python3 and numpy, from the real files and
# recorded bus traffic) and its regression inputs (regressions/<target>/: every crash found):
# - the fuzz preset (clang, BIRP_LIBFUZZER) links libFuzzer: coverage-guided for
#   BIRP_FUZZ_SECONDS per target, what it finds kept in the build tree's corpus/<target>;
# - other builds link fuzz_driver.cpp: the seeds and regressions, then a bounded, seeded number
#   of random inputs (unguided: weak on its own, there so that every build runs the regressions).
set(BIRP_FUZZ_SECONDS 30 CACHE STRING "Seconds each libFuzzer ctest runs its target")

set(BIRP_FUZZ_SEEDS ${CMAKE_CURRENT_BINARY_DIR}/seeds)
add_test(NAME fuzz.seeds
  COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/make_seeds.py
          --shared ${BIRP_SHARED_DIR} --golden ${PROJECT_SOURCE_DIR}/tests/golden
          --recordings ${CMAKE_CURRENT_SOURCE_DIR}/recordings
          --runtime-config ${PROJECT_SOURCE_DIR}/packaging/birp-runtime.toml --out ${BIRP_FUZZ_SEEDS})
set_tests_properties(fuzz.seeds PROPERTIES LABELS fuzz FIXTURES_SETUP fuzz_seeds)

# What the fuzz preset builds: the targets and what they link, nothing else.
add_custom_target(birp_fuzz_targets)

# birp_fuzz_target(NAME RUNS n SOURCES ... LIBRARIES ...): RUNS random inputs without libFuzzer.
function(birp_fuzz_target name)
  cmake_parse_arguments(FUZZ "" "RUNS" "SOURCES;LIBRARIES" ${ARGN})
  add_executable(${name} ${FUZZ_SOURCES})
  target_link_libraries(${name} PRIVATE ${FUZZ_LIBRARIES} birp_warnings)
  add_dependencies(birp_fuzz_targets ${name})
  set(inputs ${BIRP_FUZZ_SEEDS}/${name})
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/regressions/${name})
    list(APPEND inputs ${CMAKE_CURRENT_SOURCE_DIR}/regressions/${name})
  endif()
  if(BIRP_LIBFUZZER)
    target_link_options(${name} PRIVATE -fsanitize=fuzzer)
    set(corpus ${CMAKE_CURRENT_BINARY_DIR}/corpus/${name})
    set(artifacts ${CMAKE_CURRENT_BINARY_DIR}/artifacts)
    file(MAKE_DIRECTORY ${corpus} ${artifacts})
    add_test(NAME fuzz.${name}
      COMMAND ${name} -max_total_time=${BIRP_FUZZ_SECONDS} -timeout=10 -rss_limit_mb=2048
              -print_final_stats=1 -artifact_prefix=${artifacts}/${name}- ${corpus} ${inputs})
  else()
    target_sources(${name} PRIVATE fuzz_driver.cpp)
    add_test(NAME fuzz.${name} COMMAND ${name} --runs ${FUZZ_RUNS} --seed 20261213 ${inputs})
  endif()
  set_tests_properties(fuzz.${name} PROPERTIES LABELS fuzz FIXTURES_REQUIRED fuzz_seeds)
endfunction()

set(bus birp_drivers_core birp::birp)
birp_fuzz_target(leader_pose_fuzz RUNS 500000 SOURCES leader_pose_fuzz.cpp LIBRARIES ${bus})
birp_fuzz_target(arm_master_fuzz RUNS 200000 SOURCES arm_master_fuzz.cpp LIBRARIES ${bus})
birp_fuzz_target(simulated_arm_fuzz RUNS 200000 SOURCES simulated_arm_fuzz.cpp LIBRARIES ${bus})
birp_fuzz_target(leader_trajectory_fuzz RUNS 20000 SOURCES leader_trajectory_fuzz.cpp
                 LIBRARIES birp_drivers_tool_support)
birp_fuzz_target(joint_limits_fuzz RUNS 20000 SOURCES joint_limits_fuzz.cpp
                 LIBRARIES birp_drivers_tool_support)
birp_fuzz_target(runtime_settings_fuzz RUNS 20000 SOURCES runtime_settings_fuzz.cpp
                 LIBRARIES birp_runtime_options)
if(TARGET birp_offline)
  birp_fuzz_target(model_blob_fuzz RUNS 20000 SOURCES model_blob_fuzz.cpp
                   LIBRARIES birp_runtime birp_offline)
  birp_fuzz_target(csv_table_fuzz RUNS 20000 SOURCES csv_table_fuzz.cpp LIBRARIES birp_offline)
  birp_fuzz_target(npy_table_fuzz RUNS 20000 SOURCES npy_table_fuzz.cpp LIBRARIES birp_offline)
  birp_fuzz_target(motive_take_fuzz RUNS 20000 SOURCES motive_take_fuzz.cpp
                   LIBRARIES birp_offline)
  birp_fuzz_target(task_json_fuzz RUNS 20000 SOURCES task_json_fuzz.cpp LIBRARIES birp_offline)
endif()
