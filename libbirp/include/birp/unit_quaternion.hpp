#pragma once

// Orientations as unit quaternions and their tangent spaces (docs/method-notes.md
// "Orientation"). A tangent vector at g is a rotation vector in g's own (body) axes:
// Log_g(q) = log(g^-1 q), Exp_g(u) = g exp(u). Every map here gives the same answer for q and -q,
// so no result depends on the sign of a quaternion that came from outside.

#include <cmath>

#include <Eigen/Geometry>

#include <birp/linear_algebra.hpp>

namespace birp {

template <typename S>
using Quaternion = Eigen::Quaternion<S>;

// q or -q, whichever lies in reference's hemisphere: the same rotation, with no sign jump from
// the reference (a commanded orientation kept continuous from one cycle to the next).
template <typename S>
[[nodiscard]] Quaternion<S> in_hemisphere_of(const Quaternion<S>& q,
                                             const Quaternion<S>& reference) {
  if (q.dot(reference) >= S(0)) return q;
  return Quaternion<S>(-q.w(), -q.x(), -q.y(), -q.z());
}

// The rotation vector (axis * angle, angle in [0, pi]) of a unit quaternion, of either sign.
template <typename S>
[[nodiscard]] Vec<S, 3> quaternion_log(const Quaternion<S>& q) {
  const S sign = q.w() < S(0) ? S(-1) : S(1);
  const Vec<S, 3> v = sign * q.vec();
  const S w = sign * q.w();
  const S s = v.norm();  // sin(angle / 2)
  // angle / sin(angle / 2) = 2 atan2(s, w) / s, whose series near s = 0 is 2 / w (1 - s^2/3w^2).
  if (s < std::sqrt(Eigen::NumTraits<S>::epsilon())) return (S(2) / w) * v;
  return (S(2) * std::atan2(s, w) / s) * v;
}

// The unit quaternion of a rotation vector; w >= 0 for angles up to pi.
template <typename S>
[[nodiscard]] Quaternion<S> quaternion_exp(const Vec<S, 3>& u) {
  const S angle = u.norm();
  // sin(angle / 2) / angle, whose series near 0 is 1/2 - angle^2/48 + angle^4/3840.
  const S a2 = angle * angle;
  const S scale =
      angle < S(1e-2) ? S(0.5) - a2 / S(48) + a2 * a2 / S(3840) : std::sin(angle / S(2)) / angle;
  const Vec<S, 3> v = scale * u;
  return Quaternion<S>(std::cos(angle / S(2)), v.x(), v.y(), v.z());
}

// Log_g(q): q seen from g, as a rotation vector in g's axes.
template <typename S>
[[nodiscard]] Vec<S, 3> log_at(const Quaternion<S>& g, const Quaternion<S>& q) {
  return quaternion_log<S>(g.conjugate() * q);
}

// Exp_g(u): the orientation reached by rotating g by u about g's own axes.
template <typename S>
[[nodiscard]] Quaternion<S> exp_at(const Quaternion<S>& g, const Vec<S, 3>& u) {
  return (g * quaternion_exp<S>(u)).normalized();
}

// [u]x, the matrix of u x (.).
template <typename S>
[[nodiscard]] Mat<S, 3, 3> skew(const Vec<S, 3>& u) {
  Mat<S, 3, 3> m;
  m << S(0), -u.z(), u.y(), u.z(), S(0), -u.x(), -u.y(), u.x(), S(0);
  return m;
}

// The inverse right Jacobian of SO(3) at the rotation vector phi (angle up to pi):
//   d/de log(exp(phi) exp(e)) at e = 0  =  I + [phi]x / 2 + c(angle) [phi]x^2,
//   c = 1/angle^2 - cot(angle/2) / (2 angle),
// how Log_g(q) moves when q turns about its own axes. It is what makes the manifold product a
// Gauss-Newton iteration rather than a fixed-point guess.
template <typename S>
[[nodiscard]] Mat<S, 3, 3> right_jacobian_inverse(const Vec<S, 3>& phi) {
  const S angle = phi.norm();
  const S a2 = angle * angle;
  // c's series near 0, where the closed form cancels: 1/12 + a^2/720 + a^4/30240 + a^6/1209600.
  const S c = angle < S(0.1)
                  ? S(1) / S(12) + a2 * (S(1) / S(720) + a2 * (S(1) / S(30240) + a2 / S(1209600)))
                  : S(1) / a2 - std::cos(angle / S(2)) / (S(2) * angle * std::sin(angle / S(2)));
  const Mat<S, 3, 3> k = skew<S>(phi);
  return Mat<S, 3, 3>::Identity() + S(0.5) * k + c * (k * k);
}

}  // namespace birp
