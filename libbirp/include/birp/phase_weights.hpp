#pragma once

#include <array>
#include <cmath>
#include <numbers>
#include <span>

#include <birp/log_weights.hpp>

namespace birp {

// One component's weight over the phase: its prior and its Gaussian marginal N(s; mean, var),
// kept as log pi - log sqrt(2 pi var) so that the responsibilities are taken in the log domain.
template <typename S>
struct PhasePrior {
  S mean = S(0);
  S variance = S(1);
  S log_normalizer = S(0);

  [[nodiscard]] static Status make(S prior, S mean, S variance, PhasePrior& out) {
    if (!std::isfinite(prior) || prior < S(0) || !std::isfinite(mean) || !(variance > S(0)) ||
        !std::isfinite(variance)) {
      return Status::InvalidArgument;
    }
    out = {mean, variance,
           std::log(prior) - S(0.5) * std::log(S(2) * std::numbers::pi_v<S> * variance)};
    return Status::Ok;
  }
};

// The responsibilities h_k(s) of a model's components at one phase (s clamped to [0, 1]).
template <typename S, int K>
struct PhaseWeights {
  S phase = S(0);
  std::array<S, kSlots<K>> h{};
};

template <typename S, int K>
[[nodiscard]] Status phase_weights(std::span<const PhasePrior<S>> priors, S phase,
                                   PhaseWeights<S, K>& out) {
  if (priors.empty() || priors.size() > kSlots<K>) return Status::InvalidArgument;
  if (!std::isfinite(phase)) return Status::NonFinite;
  out.phase = phase < S(0) ? S(0) : (phase > S(1) ? S(1) : phase);
  std::array<S, kSlots<K>> log_weights{};
  for (std::size_t k = 0; k < priors.size(); ++k) {
    const S d = out.phase - priors[k].mean;
    log_weights[k] = priors[k].log_normalizer - S(0.5) * d * d / priors[k].variance;
  }
  return normalize_log_weights<S>({log_weights.data(), priors.size()},
                                  {out.h.data(), priors.size()});
}

}  // namespace birp
