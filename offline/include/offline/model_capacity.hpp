#pragma once

#include <birp/bimanual_model.hpp>
#include <birp/bimanual_pose_model.hpp>
#include <birp/pose_model.hpp>
#include <birp/task_parameters.hpp>

namespace birp::offline {

// The fixed capacity offline models are converted to for generation and writing. Fitting is
// dynamic; these bound what a blob written here may hold.
inline constexpr int kMaxComponents = 16;
inline constexpr int kMaxFrames = 6;
inline constexpr int kMaxObjects = 16;  // object indices 0..15 (docs/model-blob.md)

// The runtime's default instantiation for CURI (runtime/, issue 4): `birp fit` warns when a model
// exceeds it, since the robot would refuse the blob.
inline constexpr int kRuntimeComponents = 8;
inline constexpr int kRuntimeFrames = 4;

template <int D>
using OfflineModel = BimanualModel<double, D, kMaxComponents, kMaxFrames>;
template <int D>
using OfflinePhaseModel = PhaseModel<double, D, kMaxComponents, kMaxFrames>;
template <int D>
using OfflineTask = TaskParameters<double, D, kMaxObjects>;
using OfflinePoseModel = PoseModel<double, kMaxComponents, kMaxFrames>;
using OfflineBimanualPoseModel = BimanualPoseModel<double, kMaxComponents, kMaxFrames>;

}  // namespace birp::offline
