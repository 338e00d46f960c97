#include <numbers>

#include <gtest/gtest.h>

#include <birp/gaussian.hpp>

#include "../../support/random_problems.hpp"
#include "scalar_types.hpp"

namespace birp {
namespace {

template <typename S>
class GaussianForms : public ::testing::Test {};
TYPED_TEST_SUITE(GaussianForms, testing::Scalars);

TYPED_TEST(GaussianForms, InformationFormRoundTrips) {
  using S = TypeParam;
  testing::Rng rng(1);
  for (int trial = 0; trial < 50; ++trial) {
    const Gaussian<S, 4> g{testing::random_matrix<S, 4, 1>(rng),
                           testing::random_spd<S, 4>(rng, 0.1, 10)};
    InformationGaussian<S, 4> info;
    ASSERT_EQ((to_information_form<S, 4>(g, info)), Status::Ok);
    EXPECT_LT((info.precision * g.covariance - Mat<S, 4, 4>::Identity()).norm(),
              testing::eps_tolerance<S>(2000));
    Gaussian<S, 4> back;
    ASSERT_EQ((to_moment_form<S, 4>(info, back)), Status::Ok);
    EXPECT_LT((back.mean - g.mean).norm(), testing::eps_tolerance<S>(2000));
    EXPECT_LT((back.covariance - g.covariance).norm(), testing::eps_tolerance<S>(2000, 10));
  }
}

TYPED_TEST(GaussianForms, LogDensityMatchesTheClosedForm) {
  using S = TypeParam;
  testing::Rng rng(2);
  for (int trial = 0; trial < 50; ++trial) {
    const Mat<double, 3, 3> cov = testing::random_spd<double, 3>(rng, 0.05, 5);
    const Vec<double, 3> mean = testing::random_matrix<double, 3, 1>(rng);
    const Vec<double, 3> x = testing::random_matrix<double, 3, 1>(rng);
    const double expected = -0.5 * (x - mean).dot(cov.inverse() * (x - mean)) -
                            0.5 * std::log(cov.determinant()) -
                            1.5 * std::log(2 * std::numbers::pi);
    S value = S(0);
    const Gaussian<S, 3> g{mean.cast<S>(), cov.cast<S>()};
    ASSERT_EQ((log_density<S, 3>(g, x.cast<S>(), value)), Status::Ok);
    EXPECT_NEAR(static_cast<double>(value), expected,
                testing::eps_tolerance<S>(2000, 1 + std::abs(expected)));
  }
}

}  // namespace
}  // namespace birp
