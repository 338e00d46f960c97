#pragma once

#include <string>

#include <birp/curi_arms.hpp>
#include <birp/rigid_transform.hpp>

namespace birp::offline {

// How far a typed quaternion (a command line, a task file, a Python call) may be from unit length
// before it is a mistake, not round-off.
inline constexpr double kQuaternionNormTolerance = 1e-3;

// The IK iteration budgets `birp ik` and the Python module accept.
inline constexpr int kMaxIkIterations = 100000;

// "1.46 m", or "1.46 m, 0.02 rad" when the orientation counts: what is left of an IK error.
[[nodiscard]] std::string describe_ik_error(double position_error, double orientation_error,
                                            bool with_orientation);

// The quaternion (x, y, z, w) of a rotation, with w >= 0 (one of its two signs, always the same).
[[nodiscard]] Eigen::Quaterniond canonical_quaternion(const Mat<double, 3, 3>& rotation);

// "" when every joint is within the chain's limits, else "joint 3 at 2.9 rad is outside its
// range [-2.8973, 2.8973]" for the first that is not.
[[nodiscard]] std::string joint_range_problem(const SerialChain<double, curi::kArmJoints>& chain,
                                              const Vec<double, curi::kArmJoints>& q);

// "" when CURI's actuated torso joints are within their ranges, else "1.6 rad is outside
// torso_actuated_joint1's range [-1.57, 1.57]".
[[nodiscard]] std::string torso_range_problem(const curi::TorsoAngles& torso);

}  // namespace birp::offline
