file(GLOB DRIVERS_TEST_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_test.cpp)
add_executable(drivers_tests ${DRIVERS_TEST_SOURCES})
# libbirp only for CURI's joint limits in the simulated arm (tests may use every layer).
target_link_libraries(drivers_tests PRIVATE birp_drivers birp_drivers_tool_support birp::birp
                                            birp_test_support GTest::gtest_main birp_warnings)
gtest_discover_tests(drivers_tests
  PROPERTIES LABELS unit
  DISCOVERY_TIMEOUT 120)
