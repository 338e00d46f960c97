# drivers: the OS-free protocol core (also for Cortex-M) and the Linux SocketCAN layer on top.
add_library(birp_drivers_core STATIC
  src/arm_config.cpp
  src/arm_master.cpp
  src/bus_load.cpp
  src/cia402.cpp
  src/cia402_drive.cpp
  src/emcy.cpp
  src/joint_scaling.cpp
  src/leader_pose.cpp
  src/leader_pose_receiver.cpp
  src/nmt.cpp
  src/sdo.cpp
  src/sdo_client.cpp
  src/simulated_arm.cpp
  src/simulated_drive.cpp
  src/status.cpp)
add_library(birp::drivers_core ALIAS birp_drivers_core)
target_include_directories(birp_drivers_core PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_libraries(birp_drivers_core PRIVATE $<BUILD_INTERFACE:birp_warnings>)
set_target_properties(birp_drivers_core PROPERTIES EXPORT_NAME drivers_core)
target_compile_features(birp_drivers_core PUBLIC cxx_std_20)

add_library(birp_drivers STATIC
  src/bcm_sync_producer.cpp
  src/bounded_file.cpp
  src/monotonic_clock.cpp
  src/socket_can_bus.cpp
  src/stop_request.cpp)
add_library(birp::drivers ALIAS birp_drivers)
target_link_libraries(birp_drivers PUBLIC birp_drivers_core PRIVATE $<BUILD_INTERFACE:birp_warnings>)
set_target_properties(birp_drivers PROPERTIES EXPORT_NAME drivers)

add_subdirectory(tools)
