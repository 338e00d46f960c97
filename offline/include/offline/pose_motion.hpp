#pragma once

#include <offline/model_capacity.hpp>
#include <vector>

#include <birp/bimanual_model.hpp>
#include <birp/pose_product_of_experts.hpp>

namespace birp::offline {

// A hand's pose motion from its references (docs/method-notes.md "Orientation"): LQT on a
// double integrator over the 6-D pose in one chart, the tangent space at the start orientation,
// [p; Log_start(q)] and its rate. Each reference enters the chart to first order (its
// orientation rows and the angular velocity through the inverse right Jacobian at its chart
// point), its precision bounded as the position model's (TrackingParameters). The chart covers
// motions that turn less than 180 degrees from the start. `references` holds T >= 2 Gaussians
// on the phase grid of step `time_step`; `out` gets T states, the first the start.
// InvalidArgument for fewer references, a bad time step or an orientation beyond the chart;
// the failing libbirp call's status otherwise.
[[nodiscard]] Status track_pose_references(const std::vector<PoseGaussian<double>>& references,
                                           const PoseState<double>& start,
                                           const TrackingParameters<double>& tracking,
                                           double time_step, std::vector<PoseState<double>>& out);

// A follower's pose motion behind a given leader: its model bound to `frames` (one per model
// frame, the relative one unused), the reference at each phase sample with the leader's state
// there as the relative frame, tracked from `start`. `leader` holds the T states of the model's
// phase grid (timing.phase_samples). The statuses of PoseReference and of the tracking.
[[nodiscard]] Status generate_pose_follower(const OfflinePoseModel& model,
                                            const std::vector<PoseState<double>>& frames,
                                            const std::vector<PoseState<double>>& leader,
                                            const PoseState<double>& start,
                                            const TrackingParameters<double>& tracking,
                                            double time_step, std::vector<PoseState<double>>& out);

}  // namespace birp::offline
