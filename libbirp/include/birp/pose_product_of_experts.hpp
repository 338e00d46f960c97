#pragma once

#include <array>
#include <span>

#include <birp/manifold_iteration.hpp>
#include <birp/pose_state.hpp>

namespace birp {

// A Gaussian on the pose manifold: a mean state and a covariance in the tangent space at it.
template <typename S>
struct PoseGaussian {
  PoseState<S> mean;
  Mat<S, kPoseTangent, kPoseTangent> covariance = Mat<S, kPoseTangent, kPoseTangent>::Identity();
};

// One frame's expert in the world, as the Euclidean Expert: a mean, a precision in the tangent
// space at that mean, and the weight of its frame.
template <typename S>
struct PoseExpert {
  PoseState<S> mean;
  Mat<S, kPoseTangent, kPoseTangent> precision = Mat<S, kPoseTangent, kPoseTangent>::Identity();
  S weight = S(1);
};

namespace detail {

// The expert on which the iteration starts: the one most sure of the orientation.
template <typename S>
[[nodiscard]] std::size_t most_precise_orientation(std::span<const PoseExpert<S>> experts) {
  std::size_t best = 0;
  S best_precision = S(-1);
  for (std::size_t j = 0; j < experts.size(); ++j) {
    const S precision =
        experts[j].weight *
        experts[j].precision.template block<3, 3>(kPoseOrientation, kPoseOrientation).trace();
    if (precision > best_precision) {
      best = j;
      best_precision = precision;
    }
  }
  return best;
}

}  // namespace detail

// The product of at most P pose experts (docs/method-notes.md "Orientation"): the state x that
// minimises  F(x) = 1/2 sum_j w_j r_j^T Lambda_j r_j,  r_j = Log_{mu_j}(x),  each expert's
// distance measured in its own tangent space. Gauss-Newton from the expert most sure of the
// orientation: with J_j = dr_j/de (the identity but for the orientation's inverse right Jacobian),
//   H = sum_j w_j J_j^T Lambda_j J_j,  e = -H^-1 sum_j w_j J_j^T Lambda_j r_j,  x <- Exp_x(e),
// until |e| (metres, radians and their rates alike) is at most the tolerance. The covariance is
// H^-1 in the tangent space at the result: exact for the Euclidean blocks, the Laplace
// approximation of the product for the orientation. `iterations` is the number of updates.
// Nothing is written unless the status is Ok; NotConverged when experts disagree too much for
// the iteration bound (a rotation near 180 degrees between them has no unique product).
//
// multiply_pose_experts_from starts at a given state instead: the previous cycle's product, which
// is one or two updates away when the frames moved little.
template <typename S, int P>
[[nodiscard]] Status multiply_pose_experts_from(std::span<const PoseExpert<S>> experts,
                                                const PoseState<S>& start,
                                                const ManifoldIteration<S>& iteration,
                                                PoseGaussian<S>& out, int* iterations = nullptr) {
  constexpr int T = kPoseTangent;
  constexpr int O = kPoseOrientation;
  if (experts.empty()) return Status::InvalidArgument;
  if (experts.size() > static_cast<std::size_t>(P)) return Status::CapacityExceeded;
  if (!(iteration.tolerance > S(0)) || iteration.max_iterations < 1) {
    return Status::InvalidArgument;
  }
  std::array<Mat<S, T, T>, kSlots<P>> weighted;
  for (std::size_t j = 0; j < experts.size(); ++j) {
    const PoseExpert<S>& e = experts[j];
    if (!all_finite(e.mean) || !e.precision.allFinite() || !std::isfinite(e.weight)) {
      return Status::NonFinite;
    }
    if (e.weight < S(0)) return Status::InvalidArgument;
    if (!is_symmetric<S, T>(e.precision)) return Status::NotPositiveDefinite;
    weighted[j] = e.weight * e.precision;
  }

  if (!all_finite(start)) return Status::NonFinite;
  PoseState<S> x = start;
  x.orientation.normalize();
  for (int k = 1; k <= iteration.max_iterations; ++k) {
    Mat<S, T, T> hessian = Mat<S, T, T>::Zero();
    PoseTangent<S> gradient = PoseTangent<S>::Zero();
    for (std::size_t j = 0; j < experts.size(); ++j) {
      const PoseTangent<S> r = pose_log(experts[j].mean, x);
      const Mat<S, 3, 3> jacobian = right_jacobian_inverse<S>(r.template segment<3>(O));
      // J^T W J and J^T W r with J the identity outside its orientation block: only the
      // orientation's rows and columns change, so no dense 12 x 12 product is formed.
      Mat<S, T, T> wj = weighted[j];
      wj.template middleCols<3>(O) = weighted[j].template middleCols<3>(O) * jacobian;
      Mat<S, T, T> jwj = wj;
      jwj.template middleRows<3>(O) = jacobian.transpose() * wj.template middleRows<3>(O);
      hessian += jwj;
      PoseTangent<S> wr = weighted[j] * r;
      wr.template segment<3>(O) = jacobian.transpose() * wr.template segment<3>(O);
      gradient += wr;
    }
    symmetrize(hessian);
    Cholesky<S, T> factor;
    if (const Status s = factor.compute(hessian); !is_ok(s)) return s;
    const PoseTangent<S> step = -factor.solve(gradient);
    if (!step.allFinite()) return Status::NonFinite;
    x = pose_exp(x, step);
    if (step.norm() <= iteration.tolerance) {
      x.orientation = in_hemisphere_of<S>(x.orientation, Quaternion<S>::Identity());
      out = {x, factor.inverse()};
      if (iterations != nullptr) *iterations = k;
      return Status::Ok;
    }
  }
  return Status::NotConverged;
}

template <typename S, int P>
[[nodiscard]] Status multiply_pose_experts(std::span<const PoseExpert<S>> experts,
                                           const ManifoldIteration<S>& iteration,
                                           PoseGaussian<S>& out, int* iterations = nullptr) {
  if (experts.empty()) return Status::InvalidArgument;
  return multiply_pose_experts_from<S, P>(
      experts, experts[detail::most_precise_orientation(experts)].mean, iteration, out, iterations);
}

}  // namespace birp
