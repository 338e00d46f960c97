#pragma once

#include <array>
#include <offline/model_capacity.hpp>
#include <offline/motion_generation.hpp>
#include <offline/task.hpp>
#include <offline/trajectory_file.hpp>
#include <vector>

#include <birp/pose_state.hpp>

namespace birp::offline {

// Both hands' pose motions for a task from a pose model, as `birp generate` makes them
// (docs/method-notes.md "Orientation").

// The world pose of a fixed frame of `arm` in `task`, at rest: start and end are the hand's pose
// there (the task's hand orientations), an object frame is the object's pose. InvalidArgument for
// the relative frames and objects the task does not have.
[[nodiscard]] Status task_pose_frame(const Task& task, Arm arm, const ModelFrame<double>& frame,
                                     PoseState<double>& out);

// One pose per frame of `model` (the relative frame's slot the identity: it moves, and
// PoseReference does not read it).
[[nodiscard]] Status task_pose_frames(const Task& task, Arm arm, const OfflinePoseModel& model,
                                      std::vector<PoseState<double>>& out);

// The model without its relative frame: the hand from its fixed frames only (independent mode).
[[nodiscard]] OfflinePoseModel without_relative_frame(const OfflinePoseModel& model);

struct GeneratedPoseMotion {
  std::array<std::vector<PoseState<double>>, 2> states;  // [arm][t], T states
  double time_step = 0.0;
  int iterations = 1;     // the sweeps run (synergistic); 1 otherwise
  double residual = 0.0;  // the last sweep's largest position change, m
  bool converged = true;  // false: stopped by max_iterations
};

// The mode generate_pose_motion takes by default: synergistic when a hand's model has a
// relative frame, independent otherwise.
[[nodiscard]] GenerationMode default_mode(const OfflineBimanualPoseModel& model);

// Why a pose model cannot generate in `mode` (coordinated and all: coordination in control is
// positional), with the remedy; nullptr for the modes it has.
[[nodiscard]] const char* pose_mode_refusal(GenerationMode mode);

// What else a pose model's generation refuses, as the CLI and the Python module say it after the
// option's or the argument's name.
inline constexpr const char* kPoseSweepsNotAccelerated =
    "a pose model's synergistic sweeps are not accelerated";
inline constexpr const char* kPoseTaskNeedsOrientations =
    "no start_orientation and end_orientation: a pose model needs the hands' orientations (the "
    "task of a fit with orientation has them)";
inline constexpr const char* kPoseLeaderNeedsOrientations =
    "no orientations: a pose model's leader needs them";

// The modes of motion_generation.hpp for a pose model, each hand from rest at its start pose:
//   independent     each hand from its fixed frames;
//   leader-follower the leader's motion is `leader` (resampled on the model's grid, its
//                   orientation required) or generated independently; the follower's relative
//                   frame follows it;
//   synergistic     from the independent motions, Gauss-Seidel leader-follower sweeps (new left
//                   from old right, new right from new left) until the largest position change
//                   is below options.tolerance (no acceleration: options.acceleration is not
//                   used).
// Coordination in control (coordinated, all) is positional only and refused here, as are a task
// without the hands' orientations, options valid_generation_options refuses and, never an
// output, a motion beyond kMaxPlausiblePosition (InvalidArgument) or a non-finite one
// (NonFinite). The libbirp calls' statuses otherwise.
[[nodiscard]] Status generate_pose_motion(const OfflineBimanualPoseModel& model, const Task& task,
                                          const GenerationOptions& options,
                                          const Trajectory* leader, GeneratedPoseMotion& out);

// The motions as one canonical demonstration with orientations (id 0, t dt, no objects).
[[nodiscard]] DemonstrationSet as_demonstrations(const GeneratedPoseMotion& motion);

}  // namespace birp::offline
