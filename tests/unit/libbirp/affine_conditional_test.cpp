#include <random>

#include <gtest/gtest.h>

#include <birp/affine_conditional.hpp>

#include "../../support/random_problems.hpp"
#include "scalar_types.hpp"

namespace birp {
namespace {

template <int Ni, int No>
Gaussian<double, Ni + No> random_joint(testing::Rng& rng) {
  return {testing::random_matrix<double, Ni + No, 1>(rng),
          testing::random_spd<double, Ni + No>(rng, 0.2, 3.0)};
}

// Draws n samples of the joint, regresses y on [1, x] by least squares and compares the fitted
// offset, slope and residual covariance with the closed form. The tolerances are 6 standard
// errors of those estimators, so a wrong formula fails and a right one passes with overwhelming
// probability; the seed makes it repeatable.
template <int Ni, int No>
void check_against_sampling(std::uint64_t seed) {
  testing::Rng rng(seed);
  const auto joint = random_joint<Ni, No>(rng);
  AffineConditional<double, Ni, No> conditional;
  Gaussian<double, Ni> marginal;
  ASSERT_EQ((condition_on_input<double, Ni, No>(joint, conditional, &marginal)), Status::Ok);

  constexpr int kSamples = 200000;
  Cholesky<double, Ni + No> factor;
  ASSERT_EQ(factor.compute(joint.covariance), Status::Ok);
  std::normal_distribution<double> normal;
  Mat<double, Ni + 1, Ni + 1> normal_matrix = Mat<double, Ni + 1, Ni + 1>::Zero();
  Mat<double, Ni + 1, No> cross = Mat<double, Ni + 1, No>::Zero();
  std::vector<Vec<double, Ni + No>> samples(kSamples);
  for (auto& sample : samples) {
    Vec<double, Ni + No> z;
    for (int i = 0; i < Ni + No; ++i)
      z[i] = normal(rng);
    sample = joint.mean + factor.lower() * z;
    Vec<double, Ni + 1> regressor;
    regressor << 1.0, sample.template head<Ni>();
    normal_matrix += regressor * regressor.transpose();
    cross += regressor * sample.template tail<No>().transpose();
  }
  const Mat<double, Ni + 1, No> fitted = normal_matrix.ldlt().solve(cross);
  Mat<double, No, No> residual_covariance = Mat<double, No, No>::Zero();
  for (const auto& sample : samples) {
    Vec<double, Ni + 1> regressor;
    regressor << 1.0, sample.template head<Ni>();
    const Vec<double, No> r = sample.template tail<No>() - fitted.transpose() * regressor;
    residual_covariance += r * r.transpose() / kSamples;
  }
  // Least squares: Var(coefficient c of output i) = Sigma_ii (X^T X)^-1_cc; the sample
  // covariance entry (i, j) has variance (Sigma_ii Sigma_jj + Sigma_ij^2) / n.
  const Mat<double, Ni + 1, Ni + 1> coefficient_scale = normal_matrix.inverse();
  const Mat<double, No, No>& sigma = conditional.covariance;
  for (int i = 0; i < No; ++i) {
    for (int c = 0; c < Ni + 1; ++c) {
      const double truth = c == 0 ? conditional.offset[i] : conditional.slope(i, c - 1);
      EXPECT_NEAR(fitted(c, i), truth, 6 * std::sqrt(sigma(i, i) * coefficient_scale(c, c)));
    }
    for (int j = 0; j < No; ++j) {
      const double se =
          std::sqrt((sigma(i, i) * sigma(j, j) + sigma(i, j) * sigma(i, j)) / kSamples);
      EXPECT_NEAR(residual_covariance(i, j), sigma(i, j), 6 * se);
    }
  }
  EXPECT_LT((marginal.mean - joint.mean.template head<Ni>()).norm(), 1e-15);
}

TEST(AffineConditional, PhaseInputMatchesSampling) {
  check_against_sampling<1, 6>(21);
}
TEST(AffineConditional, VectorInputMatchesSampling) {
  check_against_sampling<2, 3>(22);
}

template <typename S>
class AffineConditionalTyped : public ::testing::Test {};
TYPED_TEST_SUITE(AffineConditionalTyped, testing::Scalars);

// The closed form via an explicit Schur complement, in double.
TYPED_TEST(AffineConditionalTyped, MatchesTheSchurComplement) {
  using S = TypeParam;
  testing::Rng rng(23);
  for (int trial = 0; trial < 30; ++trial) {
    const auto joint = random_joint<1, 4>(rng);
    const Gaussian<S, 5> joint_s{joint.mean.cast<S>(), joint.covariance.cast<S>()};
    AffineConditional<S, 1, 4> conditional;
    ASSERT_EQ((condition_on_input<S, 1, 4>(joint_s, conditional)), Status::Ok);
    const double sxx = joint.covariance(0, 0);
    const Vec<double, 4> syx = joint.covariance.bottomLeftCorner<4, 1>();
    const double s = testing::uniform<double>(rng, 0, 1);
    const Vec<double, 4> expected_mean = joint.mean.tail<4>() + syx / sxx * (s - joint.mean[0]);
    const Mat<double, 4, 4> expected_cov =
        joint.covariance.bottomRightCorner<4, 4>() - syx * syx.transpose() / sxx;
    EXPECT_LT(
        (conditional.mean_at(static_cast<S>(s)).template cast<double>() - expected_mean).norm(),
        testing::eps_tolerance<S>(1e3, 10));
    EXPECT_LT((conditional.covariance.template cast<double>() - expected_cov).norm(),
              testing::eps_tolerance<S>(1e3, 10));
  }
}

TEST(AffineConditional, RejectsDegenerateJoints) {
  Gaussian<double, 3> joint;
  AffineConditional<double, 1, 2> out;
  joint.covariance(0, 0) = 0.0;  // the input has no spread
  EXPECT_EQ((condition_on_input<double, 1, 2>(joint, out)), Status::NotPositiveDefinite);
  joint.covariance.setIdentity();
  joint.covariance(1, 2) = joint.covariance(2, 1) = 1.0;  // the output is singular
  EXPECT_EQ((condition_on_input<double, 1, 2>(joint, out)), Status::NotPositiveDefinite);
  joint.covariance.setIdentity();
  joint.mean[1] = std::numeric_limits<double>::infinity();
  EXPECT_EQ((condition_on_input<double, 1, 2>(joint, out)), Status::NonFinite);
}

}  // namespace
}  // namespace birp
