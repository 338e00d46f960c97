#pragma once

#include <array>
#include <span>

#include <birp/gaussian.hpp>

namespace birp {

// One Gaussian expert in the world frame, with its weight: the paper's [N(mu, Sigma)]^w. The
// weight is 1 for ordinary frames and sigma_repr for the relative frame.
template <typename S, int N>
struct Expert {
  Vec<S, N> mean = Vec<S, N>::Zero();
  Mat<S, N, N> precision = Mat<S, N, N>::Identity();
  S weight = S(1);
};

// The weighted product of up to P Gaussian experts, in information form:
//   Lambda = sum_j w_j Lambda_j,  eta = sum_j w_j Lambda_j mu_j,  mu = Lambda^-1 eta (Cholesky).
// It is split like the rest of the method: set_precisions() is the quadratic part, which depends
// only on the experts' precisions (the frames' rotations) and is kept while no frame rotates;
// mean() is the linear part, re-run whenever a frame moves.
template <typename S, int N, int P>
class ProductOfExperts {
 public:
  [[nodiscard]] Status set_precisions(std::span<const Mat<S, N, N>> precisions,
                                      std::span<const S> weights) {
    ready_ = false;
    if (precisions.size() != weights.size() || precisions.empty()) return Status::InvalidArgument;
    if (precisions.size() > static_cast<std::size_t>(P)) return Status::CapacityExceeded;
    precision_.setZero();
    for (std::size_t j = 0; j < precisions.size(); ++j) {
      if (!std::isfinite(weights[j]) || !precisions[j].allFinite()) return Status::NonFinite;
      if (weights[j] < S(0)) return Status::InvalidArgument;
      if (!is_symmetric<S, N>(precisions[j])) return Status::NotPositiveDefinite;
      weighted_[j] = weights[j] * precisions[j];
      precision_ += weighted_[j];
    }
    if (const Status s = factor_.compute(precision_); !is_ok(s)) return s;
    count_ = precisions.size();
    ready_ = true;
    return Status::Ok;
  }

  [[nodiscard]] Status mean(std::span<const Vec<S, N>> means, Vec<S, N>& out) const {
    if (!ready_ || means.size() != count_) return Status::InvalidArgument;
    Vec<S, N> information = Vec<S, N>::Zero();
    for (std::size_t j = 0; j < count_; ++j) {
      if (!means[j].allFinite()) return Status::NonFinite;
      information.noalias() += weighted_[j] * means[j];
    }
    out = factor_.solve(information);
    return Status::Ok;
  }

  [[nodiscard]] bool ready() const { return ready_; }
  [[nodiscard]] std::size_t size() const { return count_; }
  [[nodiscard]] const Mat<S, N, N>& precision() const { return precision_; }
  // w_j Lambda_j, the weighted precision of expert j as it enters the product.
  [[nodiscard]] const Mat<S, N, N>& weighted_precision(std::size_t j) const { return weighted_[j]; }
  [[nodiscard]] const Cholesky<S, N>& factor() const { return factor_; }
  [[nodiscard]] Mat<S, N, N> covariance() const { return factor_.inverse(); }

 private:
  std::array<Mat<S, N, N>, kSlots<P>> weighted_{};
  Mat<S, N, N> precision_ = Mat<S, N, N>::Zero();
  Cholesky<S, N> factor_;
  std::size_t count_ = 0;
  bool ready_ = false;
};

// The one-shot product of at most P experts, as a moment-form Gaussian.
template <typename S, int N, int P>
[[nodiscard]] Status multiply_experts(std::span<const Expert<S, N>> experts, Gaussian<S, N>& out) {
  if (experts.size() > static_cast<std::size_t>(P)) return Status::CapacityExceeded;
  std::array<Mat<S, N, N>, kSlots<P>> precisions;
  std::array<Vec<S, N>, kSlots<P>> means;
  std::array<S, kSlots<P>> weights{};
  for (std::size_t j = 0; j < experts.size(); ++j) {
    precisions[j] = experts[j].precision;
    means[j] = experts[j].mean;
    weights[j] = experts[j].weight;
  }
  ProductOfExperts<S, N, P> product;
  const std::size_t n = experts.size();
  if (const Status s = product.set_precisions({precisions.data(), n}, {weights.data(), n});
      !is_ok(s)) {
    return s;
  }
  if (const Status s = product.mean({means.data(), n}, out.mean); !is_ok(s)) return s;
  out.covariance = product.covariance();
  return Status::Ok;
}

}  // namespace birp
