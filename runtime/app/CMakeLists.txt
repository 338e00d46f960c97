# birp-runtime: the Linux robot loop on top of the portable RobotLoop (SocketCAN, clock, RT).
# Its settings (command line on CLI11, configuration file on toml++, task files on nlohmann-json)
# are a library of their own for the tests.
add_library(birp_runtime_options STATIC runtime_options.cpp runtime_config.cpp task_file.cpp)
target_include_directories(birp_runtime_options PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(birp_runtime_options PUBLIC birp_runtime birp_drivers
                      PRIVATE birp_cli11 birp_tomlplusplus birp_nlohmann_json birp_warnings)

add_executable(birp-runtime birp_runtime.cpp cycle_log_csv.cpp realtime_setup.cpp)
target_link_libraries(birp-runtime PRIVATE birp_runtime_loop birp_runtime_options birp_warnings)
