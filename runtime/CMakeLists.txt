# runtime: the robot-side controller. The core (controller, planners, supervision) is portable
# and heap-free, and bare-metal builds build it too (tests/mcu runs it on a Cortex-M); the Linux
# main and its CAN loop sit on top, under if(BIRP_HOSTED).
add_library(birp_runtime STATIC
  src/curi_controller.cpp
  src/cycle_status.cpp)
add_library(birp::runtime ALIAS birp_runtime)
target_include_directories(birp_runtime PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>)
target_link_libraries(birp_runtime PUBLIC birp::birp PRIVATE birp_warnings)
