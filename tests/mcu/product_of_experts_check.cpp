#include <array>
#include <limits>

#include <birp/product_of_experts.hpp>

#include "checks.hpp"
#include "random_problems.hpp"

namespace birp::mcu {
namespace {

constexpr int N = 6;  // a 3-D position-velocity state
constexpr int P = 4;  // frames
using Experts = std::array<Expert<double, N>, P>;

template <typename S>
[[nodiscard]] double tolerance() {
  return 1e3 * static_cast<double>(std::numeric_limits<S>::epsilon());
}

// The product as libbirp computes it in S, through the cached-precision API the runtime uses.
template <typename S>
[[nodiscard]] Status product_in(const Experts& experts, Gaussian<double, N>& out) {
  std::array<Mat<S, N, N>, P> precisions;
  std::array<Vec<S, N>, P> means;
  std::array<S, P> weights{};
  for (std::size_t j = 0; j < P; ++j) {
    precisions[j] = experts[j].precision.cast<S>();
    means[j] = experts[j].mean.cast<S>();
    weights[j] = static_cast<S>(experts[j].weight);
  }
  ProductOfExperts<S, N, P> product;
  if (const Status s = product.set_precisions(precisions, weights); !is_ok(s)) return s;
  Vec<S, N> mean;
  if (const Status s = product.mean(means, mean); !is_ok(s)) return s;
  out.mean = mean.template cast<double>();
  out.covariance = product.covariance().template cast<double>();
  return Status::Ok;
}

[[nodiscard]] double max_abs(const auto& m) {
  return m.cwiseAbs().maxCoeff();
}

// Experts whose precisions share one random eigenbasis E: the product is closed-form without any
// inversion, per eigen-direction k a precision-weighted average:
//   Lambda_j = E diag(1/l_jk) E^T,  Sigma = E diag(1/c_k) E^T with c_k = sum_j w_j / l_jk,
//   mu = E z with z_k = sum_j (w_j / l_jk) (E^T mu_j)_k / c_k.
template <typename S>
void check_commuting_closed_form(Checker& checker, testing::Rng& rng) {
  const Mat<double, N, N> basis = testing::random_orthonormal<N>(rng);
  Experts experts;
  Vec<double, N> total = Vec<double, N>::Zero();
  Vec<double, N> weighted_means = Vec<double, N>::Zero();
  for (auto& expert : experts) {
    Vec<double, N> variances;
    for (int k = 0; k < N; ++k)
      variances[k] = testing::uniform<double>(rng, 0.1, 10.0);
    expert.weight = testing::uniform<double>(rng, 0.5, 3.0);
    expert.mean = testing::random_matrix<double, N, 1>(rng);
    expert.precision = basis * variances.cwiseInverse().asDiagonal() * basis.transpose();
    const Vec<double, N> gain = expert.weight * variances.cwiseInverse();
    total += gain;
    weighted_means += gain.cwiseProduct(basis.transpose() * expert.mean);
  }
  const Mat<double, N, N> covariance =
      basis * total.cwiseInverse().asDiagonal() * basis.transpose();
  const Vec<double, N> mean = basis * weighted_means.cwiseQuotient(total);

  Gaussian<double, N> product;
  if (!checker.status("shared eigenbasis: product", product_in<S>(experts, product), Status::Ok)) {
    return;
  }
  checker.at_most("shared eigenbasis: mean error", max_abs(product.mean - mean) / max_abs(mean),
                  tolerance<S>());
  checker.at_most("shared eigenbasis: covariance error",
                  max_abs(product.covariance - covariance) / max_abs(covariance), tolerance<S>());
}

// General experts: the defining equations of the information form hold for the result,
//   (sum_j w_j Lambda_j) mu = sum_j w_j Lambda_j mu_j  and  Sigma (sum_j w_j Lambda_j) = I.
template <typename S>
void check_information_form_residuals(Checker& checker, testing::Rng& rng) {
  Experts experts;
  Mat<double, N, N> precision = Mat<double, N, N>::Zero();
  Vec<double, N> information = Vec<double, N>::Zero();
  for (auto& expert : experts) {
    expert = {testing::random_matrix<double, N, 1>(rng),
              testing::random_spd<double, N>(rng, 0.1, 10),
              testing::uniform<double>(rng, 0.5, 3.0)};
    // The product sees the precisions rounded to S; the residuals must use the same ones.
    const Mat<double, N, N> rounded = expert.precision.cast<S>().template cast<double>();
    precision += expert.weight * rounded;
    information += expert.weight * rounded * expert.mean.cast<S>().template cast<double>();
  }
  Gaussian<double, N> product;
  if (!checker.status("general: product", product_in<S>(experts, product), Status::Ok)) return;
  checker.at_most("general: mean residual",
                  max_abs(precision * product.mean - information) / max_abs(information),
                  tolerance<S>());
  checker.at_most("general: covariance residual",
                  max_abs(product.covariance * precision - Mat<double, N, N>::Identity()),
                  tolerance<S>());
}

}  // namespace

template <typename S>
void check_product_of_experts(Checker& checker) {
  testing::Rng rng(101);
  for (int trial = 0; trial < 3; ++trial) {
    check_commuting_closed_form<S>(checker, rng);
    check_information_form_residuals<S>(checker, rng);
  }
}

template void check_product_of_experts<float>(Checker&);
template void check_product_of_experts<double>(Checker&);

}  // namespace birp::mcu
