#pragma once

#include <Eigen/Eigenvalues>

#include <birp/linear_algebra.hpp>

namespace birp {

// Q = Sigma^-1 with its eigenvalues clamped to [min_precision, max_precision]: the tracking
// precision of a reference. The floor keeps every direction tracked a little where the
// demonstrations disagree (Sigma large); the ceiling keeps Riccati well conditioned where they
// agree to the regulariser.
template <typename S, int N>
[[nodiscard]] Status bounded_precision(const Mat<S, N, N>& covariance, S min_precision,
                                       S max_precision, Mat<S, N, N>& out) {
  if (!covariance.allFinite() || !std::isfinite(min_precision) || !std::isfinite(max_precision)) {
    return Status::NonFinite;
  }
  if (!(min_precision > S(0)) || !(max_precision >= min_precision)) return Status::InvalidArgument;
  if (!is_symmetric<S, N>(covariance)) return Status::NotPositiveDefinite;
  const Eigen::SelfAdjointEigenSolver<Mat<S, N, N>> eigen(covariance);
  if (eigen.info() != Eigen::Success) return Status::NotPositiveDefinite;
  if (!(eigen.eigenvalues().minCoeff() > S(0))) return Status::NotPositiveDefinite;
  const Vec<S, N> precisions =
      eigen.eigenvalues().cwiseInverse().cwiseMax(min_precision).cwiseMin(max_precision);
  out = eigen.eigenvectors() * precisions.asDiagonal() * eigen.eigenvectors().transpose();
  symmetrize(out);
  return Status::Ok;
}

}  // namespace birp
