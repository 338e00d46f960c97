#include <cstdio>
#include <offline/arm_pose.hpp>
#include <offline/text_fields.hpp>

namespace birp::offline {

namespace {

std::string outside(double value, const char* name, double lower, double upper) {
  return format_number(value) + " rad is outside " + name + "'s range [" + format_number(lower) +
         ", " + format_number(upper) + "]";
}

}  // namespace

std::string describe_ik_error(double position_error, double orientation_error,
                              bool with_orientation) {
  char text[64];
  std::snprintf(text, sizeof text, with_orientation ? "%.3g m, %.3g rad" : "%.3g m", position_error,
                orientation_error);
  return text;
}

Eigen::Quaterniond canonical_quaternion(const Mat<double, 3, 3>& rotation) {
  Eigen::Quaterniond q(rotation);
  q.normalize();
  if (q.w() < 0.0) q.coeffs() = -q.coeffs();
  return q;
}

std::string joint_range_problem(const SerialChain<double, curi::kArmJoints>& chain,
                                const Vec<double, curi::kArmJoints>& q) {
  for (int i = 0; i < curi::kArmJoints; ++i) {
    if (!(q[i] >= chain.lower[i] && q[i] <= chain.upper[i])) {
      return "joint " + std::to_string(i + 1) + " at " + format_number(q[i]) +
             " rad is outside its range [" + format_number(chain.lower[i]) + ", " +
             format_number(chain.upper[i]) + "]";
    }
  }
  return "";
}

std::string torso_range_problem(const curi::TorsoAngles& torso) {
  // The three actuated torso joints in kTorso (yaw, pitch1, pitch2).
  constexpr std::array<std::size_t, 3> kTorsoJointIndex{2, 3, 5};
  const std::array<double, 3> angles{torso.yaw, torso.pitch1, torso.pitch2};
  for (std::size_t i = 0; i < angles.size(); ++i) {
    const JointDescription& joint = curi::kTorso[kTorsoJointIndex[i]];
    if (!(angles[i] >= joint.lower && angles[i] <= joint.upper)) {
      return outside(angles[i], joint.name, joint.lower, joint.upper);
    }
  }
  return "";
}

}  // namespace birp::offline
