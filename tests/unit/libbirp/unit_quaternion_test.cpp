#include <cmath>
#include <numbers>

#include <gtest/gtest.h>

#include <birp/unit_quaternion.hpp>

#include "../../support/random_problems.hpp"
#include "scalar_types.hpp"

namespace birp {
namespace {

template <typename S>
Quaternion<S> negated(const Quaternion<S>& q) {
  return Quaternion<S>(-q.w(), -q.x(), -q.y(), -q.z());
}

// The angle between two rotations, whatever the quaternions' signs.
template <typename S>
double rotation_distance(const Quaternion<S>& a, const Quaternion<S>& b) {
  return static_cast<double>(quaternion_log<S>(a.conjugate() * b).norm());
}

template <typename S>
class UnitQuaternionTest : public ::testing::Test {};
TYPED_TEST_SUITE(UnitQuaternionTest, testing::Scalars);

// Eigen's AngleAxis is the independent reference for the rotation vector.
TYPED_TEST(UnitQuaternionTest, LogIsTheAngleAxisOfEitherSign) {
  using S = TypeParam;
  testing::Rng rng(101);
  for (int trial = 0; trial < 200; ++trial) {
    const Quaternion<S> q = testing::random_quaternion<S>(rng);
    const Eigen::AngleAxis<double> aa(q.template cast<double>());
    const double angle =
        aa.angle() > std::numbers::pi ? 2 * std::numbers::pi - aa.angle() : aa.angle();
    const Eigen::Vector3d axis = aa.angle() > std::numbers::pi ? -aa.axis() : aa.axis();
    const Vec<S, 3> u = quaternion_log<S>(q);
    EXPECT_LT((u.template cast<double>() - angle * axis).norm(), testing::eps_tolerance<S>(20));
    EXPECT_LT((quaternion_log<S>(negated(q)) - u).norm(), testing::eps_tolerance<S>(20));
  }
}

// Exp then Log returns the rotation vector for every angle below pi, through the series branches
// near zero and close to pi; Log then Exp returns the rotation.
TYPED_TEST(UnitQuaternionTest, ExpAndLogAreInverse) {
  using S = TypeParam;
  testing::Rng rng(102);
  const Vec<S, 3> axis = Vec<S, 3>(S(1), S(-2), S(0.5)).normalized();
  for (const double angle : {0.0, 1e-9, 1e-5, 9.9e-3, 1.01e-2, 0.5, 2.0, 3.14, 3.1415}) {
    const Vec<S, 3> u = S(angle) * axis;
    EXPECT_LT((quaternion_log<S>(quaternion_exp<S>(u)) - u).norm(),
              testing::eps_tolerance<S>(200, 1.0 + angle))
        << angle;
  }
  for (int trial = 0; trial < 200; ++trial) {
    const Quaternion<S> g = testing::random_quaternion<S>(rng);
    const Quaternion<S> q = testing::random_quaternion<S>(rng);
    EXPECT_LT(rotation_distance<S>(exp_at<S>(g, log_at<S>(g, q)), q),
              testing::eps_tolerance<S>(100));
    const Vec<S, 3> u = testing::random_rotation_vector<S>(rng, 3.1);
    EXPECT_LT((log_at<S>(g, exp_at<S>(g, u)) - u).norm(), testing::eps_tolerance<S>(500));
  }
}

// Log_g(q) is in g's own axes: turning both by the same rotation from the left leaves it alone,
// and the sign of either quaternion does not matter.
TYPED_TEST(UnitQuaternionTest, LogAtIsLeftInvariantAndSignFree) {
  using S = TypeParam;
  testing::Rng rng(103);
  for (int trial = 0; trial < 100; ++trial) {
    const Quaternion<S> g = testing::random_quaternion<S>(rng);
    const Quaternion<S> q = testing::random_quaternion<S>(rng);
    const Quaternion<S> turn = testing::random_quaternion<S>(rng);
    const Vec<S, 3> u = log_at<S>(g, q);
    EXPECT_LT((log_at<S>(turn * g, turn * q) - u).norm(), testing::eps_tolerance<S>(100));
    EXPECT_LT((log_at<S>(negated(g), q) - u).norm(), testing::eps_tolerance<S>(100));
    EXPECT_LT((log_at<S>(g, negated(q)) - u).norm(), testing::eps_tolerance<S>(100));
  }
}

TYPED_TEST(UnitQuaternionTest, HemisphereKeepsTheRotationAndFacesTheReference) {
  using S = TypeParam;
  testing::Rng rng(104);
  for (int trial = 0; trial < 100; ++trial) {
    const Quaternion<S> q = testing::random_quaternion<S>(rng);
    const Quaternion<S> reference = testing::random_quaternion<S>(rng);
    const Quaternion<S> h = in_hemisphere_of<S>(q, reference);
    EXPECT_GE(h.dot(reference), S(0));
    EXPECT_LT(rotation_distance<S>(h, q), testing::eps_tolerance<S>(10));
    EXPECT_EQ(std::abs(h.dot(q)), std::abs(q.dot(q)));
  }
}

// d/de log(exp(phi) exp(e)) by central differences in double, against the closed form on both
// sides of its series branch (0.1) and up to nearly pi.
TEST(RightJacobianInverse, MatchesFiniteDifferences) {
  testing::Rng rng(105);
  const double h = 1e-6;
  for (const double angle : {0.0, 0.05, 0.0999, 0.1001, 0.7, 1.5, 2.5, 3.0, 3.1}) {
    for (int trial = 0; trial < 5; ++trial) {
      const Eigen::Vector3d phi = angle * testing::random_matrix<double, 3, 1>(rng).normalized();
      const Quaternion<double> base = quaternion_exp<double>(phi);
      Mat<double, 3, 3> numeric;
      for (int i = 0; i < 3; ++i) {
        const Eigen::Vector3d e = h * Eigen::Vector3d::Unit(i);
        numeric.col(i) = (quaternion_log<double>(base * quaternion_exp<double>(e)) -
                          quaternion_log<double>(base * quaternion_exp<double>(-e))) /
                         (2 * h);
      }
      EXPECT_LT((right_jacobian_inverse<double>(phi) - numeric).norm(), 1e-7) << angle;
    }
  }
}

// The float instantiation agrees with the double one (the series branch and the closed form).
TEST(RightJacobianInverse, FloatAgreesWithDouble) {
  testing::Rng rng(106);
  for (int trial = 0; trial < 100; ++trial) {
    const Eigen::Vector3d phi = testing::random_rotation_vector<double>(rng, 3.1);
    const Mat<double, 3, 3> expected = right_jacobian_inverse<double>(phi);
    const Mat<float, 3, 3> actual = right_jacobian_inverse<float>(phi.cast<float>());
    EXPECT_LT((actual.cast<double>() - expected).norm(), 2e-5 * (1 + expected.norm()));
  }
}

}  // namespace
}  // namespace birp
