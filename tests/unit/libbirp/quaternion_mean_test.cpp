#include <limits>
#include <vector>

#include <gtest/gtest.h>

#include <birp/quaternion_mean.hpp>

#include "../../support/random_problems.hpp"
#include "scalar_types.hpp"

namespace birp {
namespace {

template <typename S>
double rotation_distance(const Quaternion<S>& a, const Quaternion<S>& b) {
  return static_cast<double>(log_at<S>(a, b).norm());
}

template <typename S>
Quaternion<S> yaw(double angle) {
  return Quaternion<S>(Eigen::AngleAxis<S>(S(angle), Vec<S, 3>::UnitZ()));
}

// The iteration stops once an update is below its tolerance, so the mean is that accurate.
template <typename S>
double converged_within() {
  return 10.0 * static_cast<double>(ManifoldIteration<S>{}.tolerance);
}

template <typename S>
class QuaternionMeanTest : public ::testing::Test {};
TYPED_TEST_SUITE(QuaternionMeanTest, testing::Scalars);

// Samples placed in pairs centre * exp(+-u) average to the centre, whatever their signs.
TYPED_TEST(QuaternionMeanTest, SymmetricPairsAverageToTheirCentre) {
  using S = TypeParam;
  testing::Rng rng(111);
  for (int trial = 0; trial < 20; ++trial) {
    const Quaternion<S> centre = testing::random_quaternion<S>(rng);
    std::vector<Quaternion<S>> samples;
    std::vector<S> weights;
    for (int k = 0; k < 4; ++k) {
      const Vec<S, 3> u = testing::random_rotation_vector<S>(rng, 0.8);
      const S w = testing::uniform<S>(rng, 0.5, 2.0);
      samples.push_back(exp_at<S>(centre, u));
      samples.push_back(exp_at<S>(centre, -u));
      if (k % 2 == 1) samples.back().coeffs() *= S(-1);
      weights.insert(weights.end(), {w, w});
    }
    Quaternion<S> mean;
    int iterations = 0;
    ASSERT_EQ(quaternion_mean<S>(samples, weights, {}, mean, &iterations), Status::Ok);
    EXPECT_LT(rotation_distance<S>(mean, centre), converged_within<S>());
    EXPECT_GE(mean.w(), S(0));
    EXPECT_LE(iterations, 8);
  }
}

// Rotations about one axis are a circle: their mean is the weighted mean of the angles.
TYPED_TEST(QuaternionMeanTest, YawsAverageAsAngles) {
  using S = TypeParam;
  const std::vector<double> angles{2.9, 3.3, 3.0, 3.5};  // across pi, where the sign flips
  const std::vector<S> weights{S(1), S(2), S(0.5), S(1.5)};
  std::vector<Quaternion<S>> samples;
  double weighted = 0;
  double total = 0;
  for (std::size_t n = 0; n < angles.size(); ++n) {
    samples.push_back(yaw<S>(angles[n]));
    weighted += static_cast<double>(weights[n]) * angles[n];
    total += static_cast<double>(weights[n]);
  }
  Quaternion<S> mean;
  ASSERT_EQ(quaternion_mean<S>(samples, weights, {}, mean), Status::Ok);
  EXPECT_LT(rotation_distance<S>(mean, yaw<S>(weighted / total)), converged_within<S>());
}

// Turning every sample by the same rotation turns the mean with them (the body-axes maps make
// the mean left-invariant), and at the mean the weighted logs sum to zero.
TYPED_TEST(QuaternionMeanTest, IsLeftInvariantAndAStationaryPoint) {
  using S = TypeParam;
  testing::Rng rng(112);
  for (int trial = 0; trial < 20; ++trial) {
    const Quaternion<S> centre = testing::random_quaternion<S>(rng);
    const Quaternion<S> turn = testing::random_quaternion<S>(rng);
    std::vector<Quaternion<S>> samples;
    std::vector<Quaternion<S>> turned;
    std::vector<S> weights;
    for (int k = 0; k < 6; ++k) {
      samples.push_back(exp_at<S>(centre, testing::random_rotation_vector<S>(rng, 1.0)));
      turned.push_back(turn * samples.back());
      weights.push_back(testing::uniform<S>(rng, 0.1, 3.0));
    }
    Quaternion<S> mean;
    Quaternion<S> turned_mean;
    ASSERT_EQ(quaternion_mean<S>(samples, weights, {}, mean), Status::Ok);
    ASSERT_EQ(quaternion_mean<S>(turned, weights, {}, turned_mean), Status::Ok);
    EXPECT_LT(rotation_distance<S>(turn * mean, turned_mean), converged_within<S>());
    Vec<S, 3> residual = Vec<S, 3>::Zero();
    S total = S(0);
    for (std::size_t n = 0; n < samples.size(); ++n) {
      residual += weights[n] * log_at<S>(mean, samples[n]);
      total += weights[n];
    }
    EXPECT_LT(static_cast<double>(residual.norm() / total), converged_within<S>());
  }
}

TEST(QuaternionMean, RefusesBadInputAndReportsNonConvergence) {
  const std::vector<Quaternion<double>> two{yaw<double>(0.0), yaw<double>(1.0)};
  const std::vector<double> weights{1.0, 1.0};
  const Quaternion<double> untouched = yaw<double>(0.3);
  Quaternion<double> mean = untouched;
  EXPECT_EQ(quaternion_mean<double>({}, {}, {}, mean), Status::InvalidArgument);
  EXPECT_EQ(quaternion_mean<double>(two, std::vector<double>{1.0}, {}, mean),
            Status::InvalidArgument);
  EXPECT_EQ(quaternion_mean<double>(two, std::vector<double>{1.0, -1.0}, {}, mean),
            Status::InvalidArgument);
  EXPECT_EQ(quaternion_mean<double>(two, std::vector<double>{0.0, 0.0}, {}, mean),
            Status::InvalidArgument);
  EXPECT_EQ(quaternion_mean<double>(
                two, std::vector<double>{1.0, std::numeric_limits<double>::quiet_NaN()}, {}, mean),
            Status::NonFinite);
  EXPECT_EQ(quaternion_mean<double>(two, weights, {1e-12, 1}, mean), Status::NotConverged);
  EXPECT_EQ(quaternion_mean<double>(two, weights, {0.0, 20}, mean), Status::InvalidArgument);
  EXPECT_EQ(mean.coeffs(), untouched.coeffs());
}

}  // namespace
}  // namespace birp
