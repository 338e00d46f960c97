file(GLOB LIBBIRP_TEST_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_test.cpp)
add_executable(libbirp_tests ${LIBBIRP_TEST_SOURCES})
target_link_libraries(libbirp_tests PRIVATE birp::birp birp_test_support GTest::gtest_main
                                            nlohmann_json::nlohmann_json birp_warnings)
birp_precompile_headers(libbirp_tests <gtest/gtest.h>)
target_compile_definitions(libbirp_tests PRIVATE
  BIRP_SHARED_DIR="${BIRP_SHARED_DIR}"
  BIRP_GOLDEN_DIR="${PROJECT_SOURCE_DIR}/tests/golden")
gtest_discover_tests(libbirp_tests
  PROPERTIES LABELS unit
  DISCOVERY_TIMEOUT 120)
