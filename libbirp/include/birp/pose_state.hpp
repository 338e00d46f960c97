#pragma once

#include <birp/unit_quaternion.hpp>

namespace birp {

// A hand's pose and its rate: position, orientation, and linear and angular velocity, both in
// world axes (docs/method-notes.md "Orientation"). Its tangent vectors have 12 coordinates in
// the order of kPosePosition..kPoseAngularVelocity; the orientation's is a rotation vector in the
// base point's own axes, the others are plain differences.
template <typename S>
struct PoseState {
  Vec<S, 3> position = Vec<S, 3>::Zero();
  Quaternion<S> orientation = Quaternion<S>::Identity();
  Vec<S, 3> linear_velocity = Vec<S, 3>::Zero();
  Vec<S, 3> angular_velocity = Vec<S, 3>::Zero();
};

inline constexpr int kPoseTangent = 12;
inline constexpr int kPosePosition = 0;
inline constexpr int kPoseOrientation = 3;
inline constexpr int kPoseLinearVelocity = 6;
inline constexpr int kPoseAngularVelocity = 9;

template <typename S>
using PoseTangent = Vec<S, kPoseTangent>;

template <typename S>
[[nodiscard]] bool all_finite(const PoseState<S>& x) {
  return x.position.allFinite() && x.orientation.coeffs().allFinite() &&
         x.linear_velocity.allFinite() && x.angular_velocity.allFinite();
}

// Log_base(x): x seen from base, in base's tangent space.
template <typename S>
[[nodiscard]] PoseTangent<S> pose_log(const PoseState<S>& base, const PoseState<S>& x) {
  PoseTangent<S> u;
  u.template segment<3>(kPosePosition) = x.position - base.position;
  u.template segment<3>(kPoseOrientation) = log_at<S>(base.orientation, x.orientation);
  u.template segment<3>(kPoseLinearVelocity) = x.linear_velocity - base.linear_velocity;
  u.template segment<3>(kPoseAngularVelocity) = x.angular_velocity - base.angular_velocity;
  return u;
}

// Exp_base(u): the state reached from base along the tangent vector u.
template <typename S>
[[nodiscard]] PoseState<S> pose_exp(const PoseState<S>& base, const PoseTangent<S>& u) {
  return {base.position + u.template segment<3>(kPosePosition),
          exp_at<S>(base.orientation, u.template segment<3>(kPoseOrientation)),
          base.linear_velocity + u.template segment<3>(kPoseLinearVelocity),
          base.angular_velocity + u.template segment<3>(kPoseAngularVelocity)};
}

// A frame's pose {b, q_f} (with its velocities) applied to a state given in that frame:
// p' = R p + b, q' = q_f q, v' = R v + v_f, w' = R w + w_f. The frame's own rotation rate does
// not add w_f x (R p) to v', as the position-only frames do not either.
template <typename S>
[[nodiscard]] PoseState<S> pose_to_world(const PoseState<S>& frame, const PoseState<S>& local) {
  const Mat<S, 3, 3> r = frame.orientation.toRotationMatrix();
  return {r * local.position + frame.position, (frame.orientation * local.orientation).normalized(),
          r * local.linear_velocity + frame.linear_velocity,
          r * local.angular_velocity + frame.angular_velocity};
}

// The tangent map of pose_to_world: a tangent vector at a local state turned into one at its
// world image. Position and both velocities turn with R; the orientation's does not, because
// Log_{q_f g}(q_f q) = Log_g(q) (the body-axes convention). It maps covariances and, being
// orthonormal, precisions: M' = T M T^T.
template <typename S>
[[nodiscard]] Mat<S, kPoseTangent, kPoseTangent> pose_tangent_to_world(
    const PoseState<S>& frame, const Mat<S, kPoseTangent, kPoseTangent>& local) {
  const Mat<S, 3, 3> r = frame.orientation.toRotationMatrix();
  Mat<S, kPoseTangent, kPoseTangent> t = Mat<S, kPoseTangent, kPoseTangent>::Identity();
  t.template block<3, 3>(kPosePosition, kPosePosition) = r;
  t.template block<3, 3>(kPoseLinearVelocity, kPoseLinearVelocity) = r;
  t.template block<3, 3>(kPoseAngularVelocity, kPoseAngularVelocity) = r;
  Mat<S, kPoseTangent, kPoseTangent> world = t * local * t.transpose();
  symmetrize(world);
  return world;
}

}  // namespace birp
