#pragma once

#include <birp/unit_quaternion.hpp>

namespace birp {

// A hand's pose and its rate (docs/method-notes.md "Orientation"): position, orientation, the
// linear velocity in world axes and the angular velocity in the hand's own axes, so that
// q(t + dt) = q(t) exp(w dt). Its tangent vectors have 12 coordinates in the order of
// kPosePosition..kPoseAngularVelocity; the orientation's is a rotation vector in the base
// point's own axes, the others are plain differences. The first six are the pose x = [p; u],
// the last six its rate, which near the base is du/dt: the layout [x; xdot] of a 6-D state.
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
// p' = R p + b, q' = q_f q, v' = R (v + w_f x p) + v_f, w' = w + R(q)^T w_f: a point fixed in
// a turning frame moves with it, a hand's own angular velocity does not change when its frame
// is turned, and a turning frame adds its rate, seen in the hand's axes.
template <typename S>
[[nodiscard]] PoseState<S> pose_to_world(const PoseState<S>& frame, const PoseState<S>& local) {
  const Mat<S, 3, 3> r = frame.orientation.toRotationMatrix();
  return {r * local.position + frame.position, (frame.orientation * local.orientation).normalized(),
          r * (local.linear_velocity + frame.angular_velocity.cross(local.position)) +
              frame.linear_velocity,
          local.angular_velocity + local.orientation.conjugate() * frame.angular_velocity};
}

// The inverse: a world state seen in the frame.
template <typename S>
[[nodiscard]] PoseState<S> pose_to_frame(const PoseState<S>& frame, const PoseState<S>& world) {
  const Mat<S, 3, 3> rt = frame.orientation.toRotationMatrix().transpose();
  const Quaternion<S> local = (frame.orientation.conjugate() * world.orientation).normalized();
  const Vec<S, 3> position = rt * (world.position - frame.position);
  return {
      position, local,
      rt * (world.linear_velocity - frame.linear_velocity) - frame.angular_velocity.cross(position),
      world.angular_velocity - local.conjugate() * frame.angular_velocity};
}

// The tangent map of pose_to_world for a frame that does not turn (w_f = 0): a tangent vector at
// a local state turned into one at its world image. Position and linear velocity turn with R;
// the orientation's and the angular velocity's do not, because Log_{q_f g}(q_f q) = Log_g(q)
// (the body-axes convention). It maps covariances and, being orthonormal, precisions:
// M' = T M T^T. A turning frame adds R [w_f]x to the linear velocity's row (from the position)
// and [R(q)^T w_f]x to the angular velocity's (from the orientation), which this leaves out: the
// first-order effect of the frame's rate on the spread.
template <typename S>
[[nodiscard]] Mat<S, kPoseTangent, kPoseTangent> pose_tangent_to_world(
    const PoseState<S>& frame, const Mat<S, kPoseTangent, kPoseTangent>& local) {
  const Mat<S, 3, 3> r = frame.orientation.toRotationMatrix();
  Mat<S, kPoseTangent, kPoseTangent> t = Mat<S, kPoseTangent, kPoseTangent>::Identity();
  t.template block<3, 3>(kPosePosition, kPosePosition) = r;
  t.template block<3, 3>(kPoseLinearVelocity, kPoseLinearVelocity) = r;
  Mat<S, kPoseTangent, kPoseTangent> world = t * local * t.transpose();
  symmetrize(world);
  return world;
}

}  // namespace birp
