file(GLOB DRIVERS_TEST_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_test.cpp)
add_executable(drivers_tests ${DRIVERS_TEST_SOURCES})
# libbirp only for CURI's joint limits in the simulated arm (tests may use every layer).
target_link_libraries(drivers_tests PRIVATE birp_drivers birp_drivers_tool_support birp::birp
                                            birp_test_support GTest::gtest_main birp_warnings)
birp_precompile_headers(drivers_tests <gtest/gtest.h>)
# birp-sim-arm refuses an arm whose node IDs would pass 127 before it opens a bus (it used to
# accept the options and fail at power-on with "the joint limits or node IDs do not make an arm").
add_test(NAME drivers.sim_arm_refuses_node_ids_past_127
  COMMAND birp-sim-arm --interface no-such-bus --first-node 125 --joints 7)
set_tests_properties(drivers.sim_arm_refuses_node_ids_past_127 PROPERTIES LABELS unit
  PASS_REGULAR_EXPRESSION "node IDs 125 to 131; CANopen's end at 127")
gtest_discover_tests(drivers_tests
  PROPERTIES LABELS unit
  DISCOVERY_TIMEOUT 120)
