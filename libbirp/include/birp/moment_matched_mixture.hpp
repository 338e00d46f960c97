#pragma once

#include <span>

#include <birp/gaussian.hpp>

namespace birp {

// The single Gaussian with the mean and covariance of a mixture sum_k h_k N(mu_k, Sigma_k):
//   mu = sum_k h_k mu_k,  Sigma = sum_k h_k Sigma_k  +  sum_k h_k (mu_k - mu)(mu_k - mu)^T.
// The first covariance term (within the components) is returned separately when asked for: it
// depends only on the components' covariances, not on their means (see docs/method-notes.md).
template <typename S, int N>
[[nodiscard]] Status moment_matched_mixture(std::span<const S> weights,
                                            std::span<const Gaussian<S, N>> components,
                                            Gaussian<S, N>& out,
                                            Mat<S, N, N>* within_components = nullptr) {
  if (weights.size() != components.size() || weights.empty()) return Status::InvalidArgument;
  S total = S(0);
  for (const S h : weights) {
    if (!std::isfinite(h)) return Status::NonFinite;
    if (h < S(0)) return Status::InvalidArgument;
    total += h;
  }
  if (!(total > S(0))) return Status::InvalidArgument;
  Vec<S, N> mean = Vec<S, N>::Zero();
  Mat<S, N, N> within = Mat<S, N, N>::Zero();
  for (std::size_t k = 0; k < components.size(); ++k) {
    if (!components[k].mean.allFinite() || !components[k].covariance.allFinite()) {
      return Status::NonFinite;
    }
    const S h = weights[k] / total;
    mean += h * components[k].mean;
    within += h * components[k].covariance;
  }
  Mat<S, N, N> spread = Mat<S, N, N>::Zero();
  for (std::size_t k = 0; k < components.size(); ++k) {
    const Vec<S, N> d = components[k].mean - mean;
    spread.noalias() += (weights[k] / total) * d * d.transpose();
  }
  symmetrize(within);
  out.mean = mean;
  out.covariance = within + spread;
  symmetrize(out.covariance);
  if (within_components != nullptr) *within_components = within;
  return Status::Ok;
}

}  // namespace birp
