#pragma once

#include <birp/linear_algebra.hpp>

namespace birp {

// One step of the coordinated controller's cost on the stacked state X = [xi_left; xi_right]
// (method.md section 6, the paper's section II-C):
//   |mu_l - xi_l|^2_Ql + |mu_r - xi_r|^2_Qr + sigma_ctrl |mu_c - E X|^2_Qc,  E = [I, -I],
// written as the tracking cost of X in information form:
//   Q_X = blockdiag(Q_l, Q_r) + sigma E^T Q_c E,   q_X = [q_l; q_r] + sigma E^T q_c,
// with q_h = Q_h mu_h. No inverse is needed; Riccati on the stacked system does the rest.
// q_X alone (a new target sequence on a cached quadratic part):
template <typename S, int N>
[[nodiscard]] Status coordinated_tracking_information(const Vec<S, N>& info_left,
                                                      const Vec<S, N>& info_right,
                                                      const Vec<S, N>& info_relative, S sigma_ctrl,
                                                      Vec<S, 2 * N>& stacked_information) {
  if (!std::isfinite(sigma_ctrl)) return Status::NonFinite;
  if (sigma_ctrl < S(0)) return Status::InvalidArgument;
  stacked_information.template head<N>() = info_left + sigma_ctrl * info_relative;
  stacked_information.template tail<N>() = info_right - sigma_ctrl * info_relative;
  return stacked_information.allFinite() ? Status::Ok : Status::NonFinite;
}

// Q_X alone (the quadratic part, which does not depend on the means).
template <typename S, int N>
[[nodiscard]] Status coordinated_tracking_precision(const Mat<S, N, N>& q_left,
                                                    const Mat<S, N, N>& q_right,
                                                    const Mat<S, N, N>& q_relative, S sigma_ctrl,
                                                    Mat<S, 2 * N, 2 * N>& stacked_precision) {
  if (!std::isfinite(sigma_ctrl)) return Status::NonFinite;
  if (sigma_ctrl < S(0)) return Status::InvalidArgument;
  const Mat<S, N, N> coupling = sigma_ctrl * q_relative;
  stacked_precision.template topLeftCorner<N, N>() = q_left + coupling;
  stacked_precision.template bottomRightCorner<N, N>() = q_right + coupling;
  stacked_precision.template topRightCorner<N, N>() = -coupling;
  stacked_precision.template bottomLeftCorner<N, N>() = -coupling;
  return stacked_precision.allFinite() ? Status::Ok : Status::NonFinite;
}

// Q_X and q_X together.
template <typename S, int N>
[[nodiscard]] Status coordinated_tracking_target(
    const Mat<S, N, N>& q_left, const Vec<S, N>& info_left, const Mat<S, N, N>& q_right,
    const Vec<S, N>& info_right, const Mat<S, N, N>& q_relative, const Vec<S, N>& info_relative,
    S sigma_ctrl, Mat<S, 2 * N, 2 * N>& stacked_precision, Vec<S, 2 * N>& stacked_information) {
  if (const Status s = coordinated_tracking_information<S, N>(info_left, info_right, info_relative,
                                                              sigma_ctrl, stacked_information);
      !is_ok(s)) {
    return s;
  }
  return coordinated_tracking_precision<S, N>(q_left, q_right, q_relative, sigma_ctrl,
                                              stacked_precision);
}

}  // namespace birp
