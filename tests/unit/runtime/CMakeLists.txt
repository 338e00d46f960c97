file(GLOB RUNTIME_TEST_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_test.cpp)
add_executable(runtime_tests ${RUNTIME_TEST_SOURCES})
target_link_libraries(runtime_tests PRIVATE birp_runtime_loop birp_runtime_options birp_test_support
                                            GTest::gtest_main birp_warnings)
birp_precompile_headers(runtime_tests <gtest/gtest.h>)
# The program runs through the emulator in a cross build (empty natively).
list(JOIN CMAKE_CROSSCOMPILING_EMULATOR " " birp_runtime_launcher)
target_compile_definitions(runtime_tests PRIVATE
  BIRP_GOLDEN_DIR="${PROJECT_SOURCE_DIR}/tests/golden"
  BIRP_DEFAULT_RUNTIME_CONFIG="${PROJECT_SOURCE_DIR}/packaging/birp-runtime.toml"
  BIRP_RUNTIME_PATH="$<TARGET_FILE:birp-runtime>"
  BIRP_RUNTIME_LAUNCHER="${birp_runtime_launcher}")
add_dependencies(runtime_tests birp-runtime)
gtest_discover_tests(runtime_tests
  PROPERTIES LABELS unit
  DISCOVERY_TIMEOUT 120)
