file(GLOB OFFLINE_TEST_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_test.cpp)
list(REMOVE_ITEM OFFLINE_TEST_SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/cli_test.cpp)
add_executable(offline_tests ${OFFLINE_TEST_SOURCES})
target_link_libraries(offline_tests PRIVATE birp_offline birp_test_support GTest::gtest_main
                                            nlohmann_json::nlohmann_json birp_warnings)
birp_precompile_headers(offline_tests <gtest/gtest.h>)
target_compile_definitions(offline_tests PRIVATE
  BIRP_SHARED_DIR="${BIRP_SHARED_DIR}"
  BIRP_GOLDEN_DIR="${PROJECT_SOURCE_DIR}/tests/golden"
  BIRP_PYTHON="/usr/bin/python3")
gtest_discover_tests(offline_tests
  PROPERTIES LABELS unit
  DISCOVERY_TIMEOUT 120)

# The command line as a user runs it: exit statuses, messages, files written or not. In a cross
# build the tests run under the emulator and so must the birp they start (empty natively).
list(JOIN CMAKE_CROSSCOMPILING_EMULATOR " " birp_cli_launcher)
add_executable(offline_cli_tests cli_test.cpp)
target_link_libraries(offline_cli_tests PRIVATE birp_offline birp_test_support GTest::gtest_main
                                                birp_warnings)
target_compile_definitions(offline_cli_tests PRIVATE
  BIRP_SHARED_DIR="${BIRP_SHARED_DIR}"
  BIRP_CLI="$<TARGET_FILE:birp_cli>"
  BIRP_CLI_LAUNCHER="${birp_cli_launcher}"
  BIRP_PYTHON="/usr/bin/python3")
add_dependencies(offline_cli_tests birp_cli)
gtest_discover_tests(offline_cli_tests
  PROPERTIES LABELS integration
  DISCOVERY_TIMEOUT 120)

# birp fk and ik against kinematics computed independently, in Python, from the robot's data in
# ../shared and from the vendor's DH table (provenance in the script).
add_test(NAME offline.kinematics_cli_matches_independent_kinematics
  COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/kinematics_cli_test.py
          ${BIRP_SHARED_DIR}/data/curi/curi_arms.json $<TARGET_FILE:birp_cli>
          ${CMAKE_CROSSCOMPILING_EMULATOR})
set_tests_properties(offline.kinematics_cli_matches_independent_kinematics
  PROPERTIES LABELS integration)
