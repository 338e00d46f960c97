#pragma once

#include <array>
#include <cstdint>
#include <span>

#include <birp/rigid_transform.hpp>

namespace birp {

enum class JointType : std::uint8_t { Fixed, Revolute };

// One joint as a robot description writes it (URDF-like): the origin of the child frame in the
// parent frame (xyz, rpy), the axis in the child frame, and the limits. Constexpr data.
struct JointDescription {
  const char* name;
  JointType type;
  std::array<double, 3> xyz;
  std::array<double, 3> rpy;
  std::array<double, 3> axis;  // unit; zero for fixed joints
  double lower;                // rad
  double upper;                // rad
  double velocity;             // rad/s
};

// NJ revolute joints in series, fixed joints folded into the origins. Everything the kinematics
// needs, nothing it does not.
template <typename S, int NJ>
struct SerialChain {
  RigidTransform<S> base;                                // root -> parent frame of joint 0
  std::array<RigidTransform<S>, kSlots<NJ>> origins{};   // parent -> joint frame at q = 0
  std::array<Vec<S, 3>, kSlots<NJ>> axes{};              // in the joint frame
  Vec<S, NJ> lower = Vec<S, NJ>::Constant(S(-1));        // rad
  Vec<S, NJ> upper = Vec<S, NJ>::Constant(S(1));         // rad
  Vec<S, NJ> max_velocity = Vec<S, NJ>::Constant(S(1));  // rad/s
  RigidTransform<S> tool;                                // last joint frame -> tool point
};

namespace detail {
template <typename S>
[[nodiscard]] Vec<S, 3> to_vec(const std::array<double, 3>& v) {
  return Vec<S, 3>(static_cast<S>(v[0]), static_cast<S>(v[1]), static_cast<S>(v[2]));
}
}  // namespace detail

// The transform through a list of joints, each revolute joint at the next of the given angles
// (used for the parts of a robot that a task holds still, e.g. CURI's torso).
template <typename S>
[[nodiscard]] Status fold_joints(std::span<const JointDescription> joints,
                                 std::span<const S> revolute_angles, RigidTransform<S>& out) {
  out = RigidTransform<S>{};
  std::size_t used = 0;
  for (const JointDescription& joint : joints) {
    out = out * transform_from_xyz_rpy<S>(joint.xyz, joint.rpy);
    if (joint.type != JointType::Revolute) continue;
    if (used == revolute_angles.size()) return Status::InvalidArgument;
    const S angle = revolute_angles[used++];
    if (!std::isfinite(angle)) return Status::NonFinite;
    if (angle < static_cast<S>(joint.lower) || angle > static_cast<S>(joint.upper)) {
      return Status::InvalidArgument;
    }
    out.rotation = out.rotation * rotation_about(detail::to_vec<S>(joint.axis), angle);
  }
  return used == revolute_angles.size() ? Status::Ok : Status::InvalidArgument;
}

// A chain from a joint list holding exactly NJ revolute joints; fixed joints before a revolute
// one fold into its origin, fixed joints after the last one into the tool (before `tool`).
template <typename S, int NJ>
[[nodiscard]] Status build_serial_chain(const RigidTransform<S>& base,
                                        std::span<const JointDescription> joints,
                                        const RigidTransform<S>& tool, SerialChain<S, NJ>& out) {
  out.base = base;
  RigidTransform<S> pending;
  int index = 0;
  for (const JointDescription& joint : joints) {
    pending = pending * transform_from_xyz_rpy<S>(joint.xyz, joint.rpy);
    if (joint.type != JointType::Revolute) continue;
    if (index == NJ) return Status::CapacityExceeded;
    const Vec<S, 3> axis = detail::to_vec<S>(joint.axis);
    if (!(axis.norm() > S(0.5)) || !(joint.lower < joint.upper)) return Status::InvalidArgument;
    out.origins[static_cast<std::size_t>(index)] = pending;
    out.axes[static_cast<std::size_t>(index)] = axis.normalized();
    out.lower[index] = static_cast<S>(joint.lower);
    out.upper[index] = static_cast<S>(joint.upper);
    out.max_velocity[index] = static_cast<S>(joint.velocity);
    pending = RigidTransform<S>{};
    ++index;
  }
  if (index != NJ) return Status::InvalidArgument;
  out.tool = pending * tool;
  return Status::Ok;
}

// Pose of the tool in the root frame and, optionally, the geometric Jacobian: rows 0-2 map joint
// rates to the tool point's linear velocity, rows 3-5 to the angular velocity, both in the root.
template <typename S, int NJ>
[[nodiscard]] Status forward_kinematics(const SerialChain<S, NJ>& chain, const Vec<S, NJ>& q,
                                        RigidTransform<S>& tool_pose,
                                        Mat<S, 6, NJ>* jacobian = nullptr) {
  if (!q.allFinite()) return Status::NonFinite;
  std::array<Vec<S, 3>, kSlots<NJ>> joint_positions;
  std::array<Vec<S, 3>, kSlots<NJ>> joint_axes;
  RigidTransform<S> frame = chain.base;
  for (std::size_t i = 0; i < static_cast<std::size_t>(NJ); ++i) {
    frame = frame * chain.origins[i];
    joint_positions[i] = frame.translation;
    joint_axes[i] = frame.rotation * chain.axes[i];
    frame.rotation = frame.rotation * rotation_about(chain.axes[i], q[static_cast<int>(i)]);
  }
  tool_pose = frame * chain.tool;
  if (jacobian != nullptr) {
    for (std::size_t i = 0; i < static_cast<std::size_t>(NJ); ++i) {
      const int c = static_cast<int>(i);
      jacobian->template block<3, 1>(0, c) =
          joint_axes[i].cross(tool_pose.translation - joint_positions[i]);
      jacobian->template block<3, 1>(3, c) = joint_axes[i];
    }
  }
  return Status::Ok;
}

template <typename S, int NJ>
[[nodiscard]] bool within_limits(const SerialChain<S, NJ>& chain, const Vec<S, NJ>& q) {
  return (q.array() >= chain.lower.array()).all() && (q.array() <= chain.upper.array()).all();
}

}  // namespace birp
