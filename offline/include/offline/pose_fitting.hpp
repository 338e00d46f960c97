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

// The world pose of a fixed frame of `arm` in demonstration `demo`, at rest: start and end are
// the hand's own pose at the first and last phase sample, an object frame is the object's pose as
// its ObjectSpec (of `objects`) says. InvalidArgument for the relative frames and objects that
// are not there.
[[nodiscard]] Status fixed_pose_frame(const DemonstrationSet& set, const PhaseSamples& samples,
                                      std::size_t demo, Arm arm, const ModelFrame<double>& frame,
                                      const std::vector<ObjectSpec>& objects,
                                      PoseState<double>& out);

// The observations of `arm`'s pose in its frames of the layout, for fit_tp_gmm with orientation:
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

}  // namespace birp::offline
