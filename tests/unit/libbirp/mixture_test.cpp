#include <array>
#include <limits>
#include <random>
#include <vector>

#include <gtest/gtest.h>

#include <birp/bounded_precision.hpp>
#include <birp/log_weights.hpp>
#include <birp/moment_matched_mixture.hpp>

#include "../../support/random_problems.hpp"
#include "scalar_types.hpp"

namespace birp {
namespace {

// The moment-matched Gaussian has the sample mean and covariance of draws from the mixture
// (within 6 standard errors of the sample estimates).
TEST(MomentMatchedMixture, MatchesSampleMoments) {
  testing::Rng rng(31);
  std::vector<Gaussian<double, 3>> components;
  const std::vector<double> weights{0.2, 0.5, 0.3};
  for (int k = 0; k < 3; ++k) {
    components.push_back({testing::random_matrix<double, 3, 1>(rng, 2.0),
                          testing::random_spd<double, 3>(rng, 0.1, 1.0)});
  }
  Gaussian<double, 3> matched;
  Mat<double, 3, 3> within;
  ASSERT_EQ((moment_matched_mixture<double, 3>(weights, components, matched, &within)), Status::Ok);

  constexpr int kSamples = 400000;
  std::discrete_distribution<int> pick(weights.begin(), weights.end());
  std::normal_distribution<double> normal;
  std::array<Cholesky<double, 3>, 3> factors;
  for (std::size_t k = 0; k < 3; ++k) {
    ASSERT_EQ(factors[k].compute(components[k].covariance), Status::Ok);
  }
  std::vector<Vec<double, 3>> draws(kSamples);
  Vec<double, 3> mean = Vec<double, 3>::Zero();
  for (auto& x : draws) {
    const int k = pick(rng);
    const Vec<double, 3> z(normal(rng), normal(rng), normal(rng));
    x = components[static_cast<std::size_t>(k)].mean +
        factors[static_cast<std::size_t>(k)].lower() * z;
    mean += x / kSamples;
  }
  // Standard errors from the draws themselves (the mixture is not Gaussian, so its fourth
  // moments are estimated rather than assumed).
  Mat<double, 3, 3> covariance = Mat<double, 3, 3>::Zero();
  Mat<double, 3, 3> second_moment = Mat<double, 3, 3>::Zero();
  for (const auto& x : draws) {
    const Mat<double, 3, 3> outer = (x - mean) * (x - mean).transpose();
    covariance += outer / kSamples;
    second_moment += outer.cwiseProduct(outer) / kSamples;
  }
  for (int i = 0; i < 3; ++i) {
    EXPECT_NEAR(mean[i], matched.mean[i], 6 * std::sqrt(covariance(i, i) / kSamples));
    for (int j = 0; j < 3; ++j) {
      const double variance = second_moment(i, j) - covariance(i, j) * covariance(i, j);
      EXPECT_NEAR(covariance(i, j), matched.covariance(i, j), 6 * std::sqrt(variance / kSamples));
    }
  }
  // The within-component part is the weighted covariance average alone.
  Mat<double, 3, 3> expected_within = Mat<double, 3, 3>::Zero();
  for (std::size_t k = 0; k < 3; ++k)
    expected_within += weights[k] * components[k].covariance;
  EXPECT_LT((within - expected_within).norm(), 1e-14);
}

TEST(MomentMatchedMixture, NormalisesWeightsAndRejectsBadOnes) {
  const std::vector<Gaussian<double, 2>> components(2);
  Gaussian<double, 2> out;
  const std::vector<double> unnormalised{2.0, 2.0};
  ASSERT_EQ((moment_matched_mixture<double, 2>(unnormalised, components, out)), Status::Ok);
  EXPECT_LT((out.covariance - Mat<double, 2, 2>::Identity()).norm(), 1e-15);
  const std::vector<double> negative{1.0, -0.5};
  EXPECT_EQ((moment_matched_mixture<double, 2>(negative, components, out)),
            Status::InvalidArgument);
  const std::vector<double> zero{0.0, 0.0};
  EXPECT_EQ((moment_matched_mixture<double, 2>(zero, components, out)), Status::InvalidArgument);
  const std::vector<double> nan{std::numeric_limits<double>::quiet_NaN(), 1.0};
  EXPECT_EQ((moment_matched_mixture<double, 2>(nan, components, out)), Status::NonFinite);
}

template <typename S>
class LogWeights : public ::testing::Test {};
TYPED_TEST_SUITE(LogWeights, testing::Scalars);

// Log-weights far below exp's range still normalise (plain exp would give 0/0).
TYPED_TEST(LogWeights, NormaliseFarOutsideExpRange) {
  using S = TypeParam;
  const std::array<S, 3> logs{S(-20000), S(-20001), S(-std::numeric_limits<S>::infinity())};
  std::array<S, 3> weights{};
  ASSERT_EQ((normalize_log_weights<S>(logs, weights)), Status::Ok);
  const double e = std::exp(-1.0);
  EXPECT_NEAR(static_cast<double>(weights[0]), 1 / (1 + e), testing::eps_tolerance<S>(8));
  EXPECT_NEAR(static_cast<double>(weights[1]), e / (1 + e), testing::eps_tolerance<S>(8));
  EXPECT_EQ(weights[2], S(0));
}

TYPED_TEST(LogWeights, RejectNaNAndAllZero) {
  using S = TypeParam;
  std::array<S, 2> weights{};
  const std::array<S, 2> nan{S(0), std::numeric_limits<S>::quiet_NaN()};
  EXPECT_EQ((normalize_log_weights<S>(nan, weights)), Status::NonFinite);
  const std::array<S, 2> none{-std::numeric_limits<S>::infinity(),
                              -std::numeric_limits<S>::infinity()};
  EXPECT_EQ((normalize_log_weights<S>(none, weights)), Status::InvalidArgument);
}

// Eigenvalues 1 / (sigma + 1 / max) + min, with the eigenvectors of Sigma: both bounds hold
// whatever Sigma's spread, including a singular Sigma (padded) and a huge one (floored).
TEST(BoundedPrecision, BoundsTheEigenvaluesOfTheInverse) {
  testing::Rng rng(32);
  const Mat<double, 3, 3> basis = testing::random_orthonormal<3>(rng);
  const Vec<double, 3> sigma(1e-9, 0.5, 1e6);
  const Mat<double, 3, 3> covariance = basis * sigma.asDiagonal() * basis.transpose();
  constexpr double lo = 1e-2;
  constexpr double hi = 1e4;
  Mat<double, 3, 3> q = Mat<double, 3, 3>::Zero();
  ASSERT_EQ((bounded_precision<double, 3>(covariance, lo, hi, q)), Status::Ok);
  Vec<double, 3> expected;
  for (int i = 0; i < 3; ++i)
    expected[i] = 1 / (sigma[i] + 1 / hi) + lo;
  const Mat<double, 3, 3> expected_q = basis * expected.asDiagonal() * basis.transpose();
  // The covariance's entries carry round-off of eps |Sigma| (forming it from the basis), and the
  // precision at its ceiling amplifies a covariance error by hi^2: that is the attainable accuracy
  // (x86 lands far inside it, 32-bit ARM's VFP at a few 1e-4).
  const double attainable = hi * hi * sigma.maxCoeff() * std::numeric_limits<double>::epsilon();
  EXPECT_LT((q - expected_q).norm(), attainable);
  for (int i = 0; i < 3; ++i) {
    const double rayleigh = basis.col(i).dot(q * basis.col(i));
    EXPECT_GT(rayleigh, lo);
    EXPECT_LT(rayleigh, hi + lo);
  }
}

TEST(BoundedPrecision, RejectsBadInput) {
  Mat<double, 2, 2> q;
  EXPECT_EQ((bounded_precision<double, 2>(Mat<double, 2, 2>::Identity(), 0.0, 1.0, q)),
            Status::InvalidArgument);
  EXPECT_EQ((bounded_precision<double, 2>(-10 * Mat<double, 2, 2>::Identity(), 0.1, 1.0, q)),
            Status::NotPositiveDefinite);
  Mat<double, 2, 2> nan = Mat<double, 2, 2>::Identity();
  nan(0, 0) = std::numeric_limits<double>::quiet_NaN();
  EXPECT_EQ((bounded_precision<double, 2>(nan, 0.1, 1.0, q)), Status::NonFinite);
}

}  // namespace
}  // namespace birp
