# birp-runtime: the Linux robot loop on top of the portable RobotLoop (SocketCAN, clock, RT).
add_executable(birp-runtime birp_runtime.cpp cycle_log_csv.cpp realtime_setup.cpp
                            runtime_options.cpp)
target_link_libraries(birp-runtime PRIVATE birp_runtime_loop birp_drivers_tool_support
                                           birp_warnings)
