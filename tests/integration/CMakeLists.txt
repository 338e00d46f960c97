# Across the layers in one process: models fitted by offline/, run by runtime/.
file(GLOB INTEGRATION_TEST_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_test.cpp)
add_executable(integration_tests ${INTEGRATION_TEST_SOURCES})
target_link_libraries(integration_tests PRIVATE birp_offline birp::runtime birp_runtime_options
                                                birp_test_support
                                                GTest::gtest_main birp_warnings)
birp_precompile_headers(integration_tests <gtest/gtest.h>)
gtest_discover_tests(integration_tests
  PROPERTIES LABELS integration
  DISCOVERY_TIMEOUT 120)
