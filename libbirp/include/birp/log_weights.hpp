#pragma once

#include <cmath>
#include <limits>
#include <span>

#include <birp/status.hpp>

namespace birp {

namespace detail {
// The largest log-value and sum_i exp(l_i - largest), the two halves of log-sum-exp.
template <typename S>
[[nodiscard]] Status shifted_exp_sum(std::span<const S> log_values, S& largest, S& sum) {
  if (log_values.empty()) return Status::InvalidArgument;
  largest = -std::numeric_limits<S>::infinity();
  for (const S l : log_values) {
    if (std::isnan(l) || l == std::numeric_limits<S>::infinity()) return Status::NonFinite;
    largest = l > largest ? l : largest;
  }
  if (largest == -std::numeric_limits<S>::infinity()) return Status::InvalidArgument;
  sum = S(0);
  for (const S l : log_values)
    sum += std::exp(l - largest);
  return Status::Ok;
}
}  // namespace detail

// log(sum_i exp(l_i)) without overflow: the product over frames of densities in R^((2D+1)P)
// leaves the range of plain exp (a defect of Rofunc's EM). -inf entries are allowed (zero weight).
template <typename S>
[[nodiscard]] Status log_sum_exp(std::span<const S> log_values, S& out) {
  S largest = S(0);
  S sum = S(0);
  if (const Status s = detail::shifted_exp_sum(log_values, largest, sum); !is_ok(s)) return s;
  out = largest + std::log(sum);
  return Status::Ok;
}

// weights_i = exp(l_i - largest) / sum_j exp(l_j - largest): normalised weights from log-weights,
// without going through log-sum-exp (whose value loses the digits that matter at large |l|).
template <typename S>
[[nodiscard]] Status normalize_log_weights(std::span<const S> log_values, std::span<S> weights) {
  if (weights.size() != log_values.size()) return Status::InvalidArgument;
  S largest = S(0);
  S sum = S(0);
  if (const Status s = detail::shifted_exp_sum(log_values, largest, sum); !is_ok(s)) return s;
  for (std::size_t i = 0; i < log_values.size(); ++i) {
    weights[i] = std::exp(log_values[i] - largest) / sum;
  }
  return Status::Ok;
}

}  // namespace birp
