#pragma once

#include <offline/frame_layout.hpp>
#include <offline/model_capacity.hpp>
#include <offline/model_fitting.hpp>
#include <offline/phase_samples.hpp>
#include <offline/tp_gmm.hpp>
#include <vector>

#include <Eigen/Core>

#include <birp/pose_state.hpp>

namespace birp::offline {

// Fitting one hand's pose model (docs/method-notes.md "Orientation"): the frames' poses in each
// demonstration, the hand seen in them, EM with orientation.

// The hand's state at phase sample t of demonstration `demo` (samples with orientation).
[[nodiscard]] PoseState<double> hand_state(const PhaseSamples& samples, std::size_t demo, Arm arm,
                                           Eigen::Index t);

// The observations of `arm`'s pose in its frames of the layout (each demonstration's frames as
// task_pose_frame finds them in its demonstration_task), for fit_tp_gmm with orientation:
// per frame a (1 + kPoseTangent) x (demos T) matrix, row 0 the phase, then the hand seen in the
// frame (pose_to_frame) as [p; chart; v; w], the chart rows left for EM; and the hand's
// orientation seen in each frame. The relative frame is the other hand's state at the same step.
// InvalidArgument when the samples carry no orientation or the frames are not an arm's.
[[nodiscard]] Status pose_frame_observations(const DemonstrationSet& set,
                                             const PhaseSamples& samples, const FrameLayout& layout,
                                             Arm arm, std::vector<Eigen::MatrixXd>& data,
                                             OrientationData& orientation);

// EM with orientation for `arm`'s model of the layout, then its fixed-capacity form (the phase
// grid, EM options and progress of `options`; the progress is reported as this arm's).
[[nodiscard]] Status fit_pose_model(const DemonstrationSet& set, const FrameLayout& layout, Arm arm,
                                    const FitOptions& options, OfflinePoseModel& out,
                                    EmReport& report);

// Both hands' pose models and, when the layout has relative-motion frames, the relative-motion
// model over positions (fit_bimanual_model's), with the blob's settings: what `birp fit` writes
// for demonstrations with orientation. InvalidArgument unless they are 3-D with orientation.
[[nodiscard]] Status fit_bimanual_pose_model(const DemonstrationSet& set, const FrameLayout& layout,
                                             const FitOptions& options,
                                             OfflineBimanualPoseModel& out, FitReport& report);

}  // namespace birp::offline
