#pragma once

#include <span>

#include <birp/manifold_iteration.hpp>
#include <birp/unit_quaternion.hpp>

namespace birp {

// The weighted Karcher mean of unit quaternions (the M-step's mean of EM on the sphere):
//   mu <- Exp_mu( sum_n w_n Log_mu(q_n) / sum_n w_n ),
// from the most heavily weighted sample, until the update is below the tolerance. It converges
// for samples within a hemisphere of rotations that roughly agree; `iterations` is how many
// updates it took. The result has w >= 0. Nothing is written unless the status is Ok.
template <typename S>
[[nodiscard]] Status quaternion_mean(std::span<const Quaternion<S>> samples,
                                     std::span<const S> weights,
                                     const ManifoldIteration<S>& iteration, Quaternion<S>& mean,
                                     int* iterations = nullptr) {
  if (samples.empty() || samples.size() != weights.size()) return Status::InvalidArgument;
  if (!(iteration.tolerance > S(0)) || iteration.max_iterations < 1) {
    return Status::InvalidArgument;
  }
  S total = S(0);
  std::size_t heaviest = 0;
  for (std::size_t n = 0; n < samples.size(); ++n) {
    if (!std::isfinite(weights[n]) || !samples[n].coeffs().allFinite()) return Status::NonFinite;
    if (weights[n] < S(0)) return Status::InvalidArgument;
    total += weights[n];
    if (weights[n] > weights[heaviest]) heaviest = n;
  }
  if (!(total > S(0))) return Status::InvalidArgument;
  Quaternion<S> mu = samples[heaviest].normalized();
  for (int k = 1; k <= iteration.max_iterations; ++k) {
    Vec<S, 3> step = Vec<S, 3>::Zero();
    for (std::size_t n = 0; n < samples.size(); ++n)
      step += weights[n] * log_at<S>(mu, samples[n].normalized());
    step /= total;
    mu = exp_at<S>(mu, step);
    if (step.norm() <= iteration.tolerance) {
      mean = in_hemisphere_of<S>(mu, Quaternion<S>::Identity());
      if (iterations != nullptr) *iterations = k;
      return Status::Ok;
    }
  }
  return Status::NotConverged;
}

}  // namespace birp
