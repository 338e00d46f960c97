#pragma once

#include <array>
#include <cmath>

#include <Eigen/Geometry>

#include <birp/linear_algebra.hpp>

namespace birp {

// A rotation and a translation: p_parent = rotation * p_child + translation.
template <typename S>
struct RigidTransform {
  Mat<S, 3, 3> rotation = Mat<S, 3, 3>::Identity();
  Vec<S, 3> translation = Vec<S, 3>::Zero();

  [[nodiscard]] RigidTransform operator*(const RigidTransform& child) const {
    return {rotation * child.rotation, rotation * child.translation + translation};
  }
  [[nodiscard]] Vec<S, 3> apply(const Vec<S, 3>& point) const {
    return rotation * point + translation;
  }
  [[nodiscard]] RigidTransform inverse() const {
    const Mat<S, 3, 3> rt = rotation.transpose();
    return {rt, -(rt * translation)};
  }
};

// URDF convention: fixed-axis roll-pitch-yaw, R = Rz(yaw) Ry(pitch) Rx(roll).
template <typename S>
[[nodiscard]] Mat<S, 3, 3> rotation_from_rpy(S roll, S pitch, S yaw) {
  using Axis = Eigen::AngleAxis<S>;
  return (Axis(yaw, Vec<S, 3>::UnitZ()) * Axis(pitch, Vec<S, 3>::UnitY()) *
          Axis(roll, Vec<S, 3>::UnitX()))
      .toRotationMatrix();
}

// Rotation by angle about a unit axis (Rodrigues).
template <typename S>
[[nodiscard]] Mat<S, 3, 3> rotation_about(const Vec<S, 3>& unit_axis, S angle) {
  return Eigen::AngleAxis<S>(angle, unit_axis).toRotationMatrix();
}

template <typename S>
[[nodiscard]] RigidTransform<S> transform_from_xyz_rpy(const std::array<double, 3>& xyz,
                                                       const std::array<double, 3>& rpy) {
  return {rotation_from_rpy(static_cast<S>(rpy[0]), static_cast<S>(rpy[1]), static_cast<S>(rpy[2])),
          Vec<S, 3>(static_cast<S>(xyz[0]), static_cast<S>(xyz[1]), static_cast<S>(xyz[2]))};
}

// The rotation vector (axis * angle) of R, in [0, pi]: the orientation error of IK.
template <typename S>
[[nodiscard]] Vec<S, 3> rotation_vector(const Mat<S, 3, 3>& rotation) {
  const Eigen::AngleAxis<S> aa(rotation);
  return aa.axis() * aa.angle();
}

}  // namespace birp
