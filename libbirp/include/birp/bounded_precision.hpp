#pragma once

#include <birp/linear_algebra.hpp>

namespace birp {

// The tracking precision of a reference with covariance Sigma, bounded on both sides:
//   Q = (Sigma + I / max_precision)^-1 + min_precision I,
// whose eigenvalues 1 / (sigma_i + 1 / max_precision) + min_precision lie in
// (min_precision, max_precision + min_precision). The floor keeps every direction tracked a
// little where demonstrations disagree; the ceiling keeps Riccati well conditioned where they
// agree to the regulariser. Smooth in Sigma (a reference changing with the phase gives a Q that
// changes smoothly) and one inversion, no eigen-decomposition: it runs once per horizon step on
// the robot.
//
// bounded_symmetric_precision is the computation alone, for a caller that has made Sigma
// symmetric itself and checked the bounds once (a phase reference, every step); a
// non-finite or non-positive-definite Sigma is still reported by the inversion.
template <typename S, int N>
[[nodiscard]] Status bounded_symmetric_precision(const Mat<S, N, N>& covariance, S min_precision,
                                                 S max_precision, Mat<S, N, N>& out) {
  Mat<S, N, N> padded = covariance;
  padded.diagonal().array() += S(1) / max_precision;
  if (const Status s = invert_positive_definite<S, N>(padded, out); !is_ok(s)) return s;
  out.diagonal().array() += min_precision;
  return Status::Ok;
}

template <typename S, int N>
[[nodiscard]] Status bounded_precision(const Mat<S, N, N>& covariance, S min_precision,
                                       S max_precision, Mat<S, N, N>& out) {
  if (!covariance.allFinite() || !std::isfinite(min_precision) || !std::isfinite(max_precision)) {
    return Status::NonFinite;
  }
  if (!(min_precision > S(0)) || !(max_precision >= min_precision)) return Status::InvalidArgument;
  if (!is_symmetric<S, N>(covariance)) return Status::NotPositiveDefinite;
  return bounded_symmetric_precision<S, N>(covariance, min_precision, max_precision, out);
}

}  // namespace birp
