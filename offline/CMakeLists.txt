# offline: the workstation tool `birp` and the library its tests and benchmarks link.
find_package(nlohmann_json 3.10 REQUIRED)

add_library(birp_offline STATIC
  src/output_set.cpp
  src/anderson_acceleration.cpp
  src/arm_pose.cpp
  src/csv_table.cpp
  src/demonstration.cpp
  src/demonstration_file.cpp
  src/demonstration_table.cpp
  src/figure.cpp
  src/fit_settings.cpp
  src/fitted_model.cpp
  src/frame_layout.cpp
  src/meeting_grid.cpp
  src/model_figures.cpp
  src/model_file.cpp
  src/model_summary.cpp
  src/model_fitting.cpp
  src/motion_generation.cpp
  src/motion_metrics.cpp
  src/motive_import.cpp
  src/motive_take.cpp
  src/npy_table.cpp
  src/paper_experiments.cpp
  src/phase_samples.cpp
  src/pose_fitting.cpp
  src/pose_motion.cpp
  src/pose_task_motion.cpp
  src/robot_mapping.cpp
  src/run_review.cpp
  src/sigma_sweep.cpp
  src/svg_document.cpp
  src/synthetic_demonstrations.cpp
  src/task.cpp
  src/task_motion.cpp
  src/text_fields.cpp
  src/tp_gmm.cpp
  src/trajectory_file.cpp
  src/whole_file.cpp)
target_include_directories(birp_offline PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(birp_offline PUBLIC birp::birp PRIVATE nlohmann_json::nlohmann_json
                                          birp_warnings)
birp_precompile_headers(birp_offline)

# The executable is bin/birp; the target has another name because libbirp's library is `birp`.
add_executable(birp_cli
  cli/arguments.cpp
  cli/arm_selection.cpp
  cli/birp.cpp
  cli/distinct_paths.cpp
  cli/fit_command.cpp
  cli/fk_command.cpp
  cli/generate_command.cpp
  cli/ik_command.cpp
  cli/import_command.cpp
  cli/inspect_command.cpp
  cli/meeting_grid_command.cpp
  cli/paper_command.cpp
  cli/paper_settings.cpp
  cli/plot_command.cpp
  cli/review_command.cpp
  cli/pose_output.cpp
  cli/progress.cpp
  cli/sweep_command.cpp
  cli/synth_command.cpp)
target_link_libraries(birp_cli PRIVATE birp_offline birp_cli11 nlohmann_json::nlohmann_json birp_warnings)
birp_precompile_headers(birp_cli)
set_target_properties(birp_cli PROPERTIES OUTPUT_NAME birp)
