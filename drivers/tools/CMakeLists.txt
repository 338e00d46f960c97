# The drivers' programs: the simulated CURI arm and the leader-pose streamer.
add_library(birp_drivers_tool_support STATIC joint_limits_csv.cpp tool_support.cpp
                                          trajectory_csv.cpp)
target_include_directories(birp_drivers_tool_support PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(birp_drivers_tool_support PUBLIC birp_drivers birp_cli11 PRIVATE birp_warnings)

add_executable(birp-sim-arm birp_sim_arm.cpp)
target_link_libraries(birp-sim-arm PRIVATE birp_drivers_tool_support birp_warnings)

add_executable(birp-leader birp_leader.cpp)
target_link_libraries(birp-leader PRIVATE birp_drivers_tool_support birp_warnings)
