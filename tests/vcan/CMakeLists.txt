# Tests that need a CAN interface: each ctest runs its program through run-in-vcan (the host's
# vcan, or a Debian-kernel VM), with can-utils and python3-can as independent peers.
set(BIRP_VCAN_RUN ${CMAKE_CURRENT_SOURCE_DIR}/run-in-vcan)
set(BIRP_VCAN_OUTPUT ${CMAKE_CURRENT_BINARY_DIR}/output)
file(MAKE_DIRECTORY ${BIRP_VCAN_OUTPUT})

function(birp_vcan_program name)
  add_executable(${name} ${ARGN})
  target_link_libraries(${name} PRIVATE birp_drivers birp_drivers_tool_support birp::birp
                                        GTest::gtest_main birp_warnings)
  target_compile_definitions(${name} PRIVATE
    BIRP_VCAN_OUTPUT_DIR="${BIRP_VCAN_OUTPUT}"
    BIRP_VCAN_SOURCE_DIR="${CMAKE_CURRENT_SOURCE_DIR}"
    BIRP_SIM_ARM_PATH="$<TARGET_FILE:birp-sim-arm>"
    BIRP_LEADER_PATH="$<TARGET_FILE:birp-leader>")
  add_dependencies(${name} birp-sim-arm birp-leader)
endfunction()

birp_vcan_program(vcan_socket_can_tests socket_can_vcan_test.cpp bus_load_vcan_test.cpp)
birp_vcan_program(vcan_arm_tests arm_vcan_test.cpp)
birp_vcan_program(vcan_leader_tests leader_vcan_test.cpp)
birp_vcan_program(vcan_runtime_tests runtime_vcan_test.cpp)
target_link_libraries(vcan_runtime_tests PRIVATE birp::runtime)
target_compile_definitions(vcan_runtime_tests PRIVATE
  BIRP_RUNTIME_PATH="$<TARGET_FILE:birp-runtime>"
  BIRP_CLI_PATH="$<TARGET_FILE:birp_cli>")
add_dependencies(vcan_runtime_tests birp-runtime birp_cli)
# The end-to-end test's control period and scheduling: CURI's 4 ms with SCHED_FIFO, except where
# the VM's one emulated CPU cannot carry that. The arm64 VM (an emulated Cortex-A53 running the
# runtime, the simulated arm's 7 drives and candump): 10 ms without SCHED_FIFO. Sanitizer builds
# in the amd64 VM: the controller's median compute time 4-15 ms; 20 ms.
if(BIRP_SANITIZE)
  set(BIRP_VCAN_RUNTIME_SETTINGS CYCLE_US="20000" REALTIME=0)
elseif(CMAKE_CROSSCOMPILING AND BIRP_TARGET_PROCESSOR STREQUAL "aarch64")
  set(BIRP_VCAN_RUNTIME_SETTINGS CYCLE_US="10000" REALTIME=0)
else()
  set(BIRP_VCAN_RUNTIME_SETTINGS CYCLE_US="4000" REALTIME=1)
endif()
list(TRANSFORM BIRP_VCAN_RUNTIME_SETTINGS PREPEND BIRP_VCAN_RUNTIME_)
target_compile_definitions(vcan_runtime_tests PRIVATE ${BIRP_VCAN_RUNTIME_SETTINGS})

function(birp_vcan_test name)
  add_test(NAME vcan.${name} COMMAND ${BIRP_VCAN_RUN} --share ${BIRP_VCAN_OUTPUT} -- ${ARGN}
           WORKING_DIRECTORY ${BIRP_VCAN_OUTPUT})
  set_tests_properties(vcan.${name} PROPERTIES LABELS vcan TIMEOUT 900)
endfunction()

birp_vcan_test(socket_can $<TARGET_FILE:vcan_socket_can_tests>)
birp_vcan_test(arm $<TARGET_FILE:vcan_arm_tests>)
birp_vcan_test(leader $<TARGET_FILE:vcan_leader_tests>)
# The two-arm box run needs a period CURI's drives would see (4 ms; 10 ms in the arm64 VM, which
# runs it): at the sanitizer build's 20 ms the receding horizon lags the box's pick-up by
# 2.1-2.2 cm, past the test's 2 cm, and the run costs CI a minute. Its code runs under the
# sanitizers in the in-memory two-arm loop tests and the in-process box test.
if(BIRP_SANITIZE)
  set(BIRP_VCAN_RUNTIME_FILTER --gtest_filter=-*BothArms*)
endif()
# Its tests run whole tasks in real time (a minute each under the sanitizers): two shards, each in
# its own VM, run side by side.
foreach(shard 0 1)
  birp_vcan_test(runtime_shard${shard} env GTEST_TOTAL_SHARDS=2 GTEST_SHARD_INDEX=${shard}
                 $<TARGET_FILE:vcan_runtime_tests> ${BIRP_VCAN_RUNTIME_FILTER})
endforeach()
# The aarch64 build runs the end-to-end runtime test in the arm64 VM (Debian's arm64 kernel on an
# emulated Cortex-A53) with the cross-built programs and the VM's own can-utils. Labelled
# vm-arm64, not vcan: the cross test presets leave out vcan, the tests of the host's architecture.
if(CMAKE_CROSSCOMPILING AND BIRP_TARGET_PROCESSOR STREQUAL "aarch64")
  function(birp_vm_arm64_test name)
    add_test(NAME vm-arm64.${name}
             COMMAND ${BIRP_VCAN_RUN} --arch arm64 --timeout 900 --share ${BIRP_VCAN_OUTPUT} --
                     ${ARGN}
             WORKING_DIRECTORY ${BIRP_VCAN_OUTPUT})
    set_tests_properties(vm-arm64.${name} PROPERTIES LABELS vm-arm64 TIMEOUT 900)
  endfunction()
  foreach(shard 0 1)  # side by side, as on the host
    birp_vm_arm64_test(runtime_shard${shard} env GTEST_TOTAL_SHARDS=2 GTEST_SHARD_INDEX=${shard}
                       $<TARGET_FILE:vcan_runtime_tests>)
  endforeach()
  # Again with the programs of the arm64 packages (install.packages unpacks them): what a
  # controller gets from apt is what runs the loop. The two-arm box run is left to the build's
  # programs above (the same code; its minute in the emulated VM does not fit CI's budget twice).
  birp_vm_arm64_test(runtime_from_package
                     env BIRP_PROGRAMS_DIR=${PROJECT_BINARY_DIR}/tests/install/packages/root/usr/bin
                     $<TARGET_FILE:vcan_runtime_tests> --gtest_filter=-*BothArms*)
  set_tests_properties(vm-arm64.runtime_from_package PROPERTIES
                       FIXTURES_REQUIRED birp_packages RUN_SERIAL ON)
endif()
birp_vcan_test(python_master /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/python_master.py
               --sim $<TARGET_FILE:birp-sim-arm>)
