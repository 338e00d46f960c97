file(GLOB RUNTIME_TEST_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_test.cpp)
add_executable(runtime_tests ${RUNTIME_TEST_SOURCES})
target_link_libraries(runtime_tests PRIVATE birp_runtime_loop birp_test_support GTest::gtest_main
                                            birp_warnings)
target_compile_definitions(runtime_tests PRIVATE
  BIRP_GOLDEN_DIR="${PROJECT_SOURCE_DIR}/tests/golden")
gtest_discover_tests(runtime_tests
  PROPERTIES LABELS unit
  DISCOVERY_TIMEOUT 120)
