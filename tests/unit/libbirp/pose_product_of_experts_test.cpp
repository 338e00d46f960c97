#include <array>
#include <limits>
#include <vector>

#include <gtest/gtest.h>

#include <birp/pose_product_of_experts.hpp>
#include <birp/product_of_experts.hpp>

#include "../../support/random_problems.hpp"
#include "scalar_types.hpp"

namespace birp {
namespace {

constexpr int T = kPoseTangent;
constexpr int P = 4;
using Tangent = Mat<double, T, 1>;

template <typename S>
Quaternion<S> yaw(double angle) {
  return Quaternion<S>(Eigen::AngleAxis<S>(S(angle), Vec<S, 3>::UnitZ()));
}

template <typename S>
PoseState<S> random_state(testing::Rng& rng, const Quaternion<S>& near, double spread) {
  return {testing::random_matrix<S, 3, 1>(rng),
          exp_at<S>(near, testing::random_rotation_vector<S>(rng, spread)),
          testing::random_matrix<S, 3, 1>(rng), testing::random_matrix<S, 3, 1>(rng)};
}

// Experts whose orientations lie within `spread` of a common one, with full precisions (position,
// orientation and velocities correlated).
template <typename S>
std::vector<PoseExpert<S>> random_experts(testing::Rng& rng, int count, double spread) {
  const Quaternion<S> centre = testing::random_quaternion<S>(rng);
  std::vector<PoseExpert<S>> experts;
  for (int j = 0; j < count; ++j) {
    experts.push_back({random_state<S>(rng, centre, spread),
                       testing::random_spd<S, T>(rng, 0.2, 20),
                       testing::uniform<S>(rng, 0.5, 3.0)});
  }
  return experts;
}

// F(x) = 1/2 sum_j w_j |Log_{mu_j}(x)|^2_{Lambda_j}, in double: what the product minimises.
template <typename S>
double objective(const std::vector<PoseExpert<S>>& experts, const PoseState<double>& x) {
  double f = 0;
  for (const auto& e : experts) {
    const PoseState<double> mean{e.mean.position.template cast<double>(),
                                 e.mean.orientation.template cast<double>(),
                                 e.mean.linear_velocity.template cast<double>(),
                                 e.mean.angular_velocity.template cast<double>()};
    const Tangent r = pose_log<double>(mean, x);
    f += 0.5 * static_cast<double>(e.weight) * r.dot(e.precision.template cast<double>() * r);
  }
  return f;
}

template <typename S>
PoseState<double> in_double(const PoseState<S>& x) {
  return {x.position.template cast<double>(), x.orientation.template cast<double>(),
          x.linear_velocity.template cast<double>(), x.angular_velocity.template cast<double>()};
}

template <typename S>
double state_distance(const PoseState<S>& a, const PoseState<S>& b) {
  return pose_log<double>(in_double(a), in_double(b)).norm();
}

template <typename S>
class PoseProductOfExpertsTest : public ::testing::Test {};
TYPED_TEST_SUITE(PoseProductOfExpertsTest, testing::Scalars);

TYPED_TEST(PoseProductOfExpertsTest, OneExpertIsItsOwnProduct) {
  using S = TypeParam;
  testing::Rng rng(121);
  const auto experts = random_experts<S>(rng, 1, 0.0);
  PoseGaussian<S> product;
  int iterations = 0;
  ASSERT_EQ((multiply_pose_experts<S, P>(experts, {}, product, &iterations)), Status::Ok);
  EXPECT_EQ(iterations, 1);
  EXPECT_LT(state_distance<S>(product.mean, experts[0].mean), testing::eps_tolerance<S>(100));
  const Mat<double, T, T> covariance =
      (static_cast<double>(experts[0].weight) * experts[0].precision.template cast<double>())
          .inverse();
  EXPECT_LT((product.covariance.template cast<double>() - covariance).norm(),
            testing::eps_tolerance<S>(1e4, covariance.norm()));
}

// With one orientation for all and no correlation between it and the rest, nothing curves: the
// product is the Euclidean one (ProductOfExperts on the same 12 coordinates) and keeps the
// orientation.
TYPED_TEST(PoseProductOfExpertsTest, AgreeingUncorrelatedOrientationsGiveTheEuclideanProduct) {
  using S = TypeParam;
  testing::Rng rng(122);
  for (int trial = 0; trial < 10; ++trial) {
    auto experts = random_experts<S>(rng, 3, 0.0);
    std::vector<Expert<S, T>> flat;
    for (auto& e : experts) {
      e.mean.orientation = experts[0].mean.orientation;
      e.precision.template middleRows<3>(kPoseOrientation).setZero();
      e.precision.template middleCols<3>(kPoseOrientation).setZero();
      e.precision.template block<3, 3>(kPoseOrientation, kPoseOrientation) =
          testing::random_spd<S, 3>(rng, 0.5, 5);
      flat.push_back({pose_log(PoseState<S>{}, e.mean), e.precision, e.weight});
      flat.back().mean.template segment<3>(kPoseOrientation).setZero();
    }
    PoseGaussian<S> product;
    Gaussian<S, T> euclidean;
    ASSERT_EQ((multiply_pose_experts<S, P>(experts, {}, product)), Status::Ok);
    ASSERT_EQ((multiply_experts<S, T, P>(flat, euclidean)), Status::Ok);
    Vec<S, T> coordinates = pose_log(PoseState<S>{}, product.mean);
    coordinates.template segment<3>(kPoseOrientation) =
        log_at<S>(experts[0].mean.orientation, product.mean.orientation);
    EXPECT_LT((coordinates - euclidean.mean).norm(), testing::eps_tolerance<S>(1e4));
    EXPECT_LT((product.covariance - euclidean.covariance).norm(), testing::eps_tolerance<S>(1e4));
  }
}

// Rotations about one axis form a circle, where the product of isotropic experts is the
// precision-weighted mean of their angles, here across 180 degrees (where the quaternions' signs
// flip).
TYPED_TEST(PoseProductOfExpertsTest, YawsMultiplyAsAnglesThrough180Degrees) {
  using S = TypeParam;
  const std::array<double, 3> angles{2.8, 3.4, 3.2};
  const std::array<double, 3> precisions{4.0, 1.0, 2.5};
  const std::array<double, 3> weights{1.0, 2.0, 0.5};
  std::vector<PoseExpert<S>> experts;
  double weighted = 0;
  double total = 0;
  for (std::size_t j = 0; j < angles.size(); ++j) {
    PoseExpert<S> e;
    e.mean.orientation = yaw<S>(angles[j]);
    e.precision *= S(precisions[j]);
    e.weight = S(weights[j]);
    experts.push_back(e);
    weighted += weights[j] * precisions[j] * angles[j];
    total += weights[j] * precisions[j];
  }
  PoseGaussian<S> product;
  ASSERT_EQ((multiply_pose_experts<S, P>(experts, {}, product)), Status::Ok);
  EXPECT_LT(log_at<S>(yaw<S>(weighted / total), product.mean.orientation).norm(),
            testing::eps_tolerance<S>(1e3));
  EXPECT_NEAR(product.covariance(5, 5), 1.0 / total, testing::eps_tolerance<S>(1e3));
}

// For experts that disagree (orientations up to 60 degrees apart, everything correlated), the
// result is a stationary point of F and a minimum: F's finite-difference gradient along each
// tangent direction vanishes and no small step lowers it. Gauss-Newton gets there in a few
// updates.
TEST(PoseProductOfExperts, IsTheMinimumOfTheExpertsDistances) {
  testing::Rng rng(123);
  int most_iterations = 0;
  for (int trial = 0; trial < 30; ++trial) {
    const auto experts = random_experts<double>(rng, 2 + trial % 3, 0.5);
    PoseGaussian<double> product;
    int iterations = 0;
    ASSERT_EQ((multiply_pose_experts<double, P>(experts, {}, product, &iterations)), Status::Ok);
    most_iterations = std::max(most_iterations, iterations);
    const double h = 1e-6;
    const double f = objective(experts, product.mean);
    for (int i = 0; i < T; ++i) {
      const Tangent e = h * Tangent::Unit(i);
      const double slope = (objective(experts, pose_exp<double>(product.mean, e)) -
                            objective(experts, pose_exp<double>(product.mean, -e))) /
                           (2 * h);
      EXPECT_LT(std::abs(slope), 1e-6 * (1 + f)) << "trial " << trial << " direction " << i;
    }
    for (int k = 0; k < 20; ++k) {
      const Tangent step = 1e-3 * testing::random_matrix<double, T, 1>(rng);
      EXPECT_GE(objective(experts, pose_exp<double>(product.mean, step)), f);
    }
  }
  EXPECT_LE(most_iterations, 12);
}

// pbdlib's product iterates to where the experts' precisions, transported to the estimate by
// u -> R(x)^T R(mu_j) u, balance the logs Log_x(mu_j). That is not where F is least: ours is
// never worse, and the two differ once the experts disagree (docs/method-notes.md).
PoseState<double> transported_fixed_point(const std::vector<PoseExpert<double>>& experts,
                                          PoseState<double> x) {
  for (int k = 0; k < 200; ++k) {
    Mat<double, T, T> precision = Mat<double, T, T>::Zero();
    Tangent information = Tangent::Zero();
    for (const auto& e : experts) {
      Mat<double, T, T> transport = Mat<double, T, T>::Identity();
      transport.block<3, 3>(kPoseOrientation, kPoseOrientation) =
          x.orientation.toRotationMatrix().transpose() * e.mean.orientation.toRotationMatrix();
      const Mat<double, T, T> lambda = e.weight * transport * e.precision * transport.transpose();
      precision += lambda;
      information += lambda * pose_log<double>(x, e.mean);
    }
    const Tangent step = precision.ldlt().solve(information);
    x = pose_exp<double>(x, step);
    if (step.norm() < 1e-13) return x;
  }
  ADD_FAILURE() << "the transported iteration did not converge";
  return x;
}

TEST(PoseProductOfExperts, IsNeverWorseThanTheTransportedFixedPoint) {
  testing::Rng rng(128);
  double largest_difference = 0;
  for (int trial = 0; trial < 30; ++trial) {
    auto experts = random_experts<double>(rng, 3, 0.5);
    for (auto& e : experts) {  // orientation uncorrelated with the rest, as pbdlib's demos
      e.precision.middleRows<3>(kPoseOrientation).setZero();
      e.precision.middleCols<3>(kPoseOrientation).setZero();
      e.precision.block<3, 3>(kPoseOrientation, kPoseOrientation) =
          testing::random_spd<double, 3>(rng, 0.2, 20);
    }
    PoseGaussian<double> product;
    ASSERT_EQ((multiply_pose_experts<double, P>(experts, {}, product)), Status::Ok);
    const PoseState<double> other = transported_fixed_point(experts, product.mean);
    EXPECT_LE(objective(experts, product.mean), objective(experts, other) + 1e-12);
    largest_difference = std::max(
        largest_difference, log_at<double>(product.mean.orientation, other.orientation).norm());
  }
  EXPECT_GT(largest_difference, 1e-3);  // the comparison is not between equal points
}

// Moving the whole scene (a rotation, a translation and a linear velocity offset) moves the product
// with it: the experts' means by pose_to_world, their precisions by its tangent map.
TYPED_TEST(PoseProductOfExpertsTest, MovesWithTheWholeScene) {
  using S = TypeParam;
  testing::Rng rng(124);
  for (int trial = 0; trial < 20; ++trial) {
    const auto experts = random_experts<S>(rng, 3, 0.6);
    PoseState<S> scene = random_state<S>(rng, testing::random_quaternion<S>(rng), 3.1);
    scene.angular_velocity.setZero();  // a turning scene is not a symmetry (pose_state.hpp)
    std::vector<PoseExpert<S>> moved;
    for (const auto& e : experts) {
      moved.push_back(
          {pose_to_world(scene, e.mean), pose_tangent_to_world(scene, e.precision), e.weight});
    }
    PoseGaussian<S> product;
    PoseGaussian<S> moved_product;
    ASSERT_EQ((multiply_pose_experts<S, P>(experts, {}, product)), Status::Ok);
    ASSERT_EQ((multiply_pose_experts<S, P>(moved, {}, moved_product)), Status::Ok);
    const double scale = 1 + product.mean.position.norm() + product.mean.linear_velocity.norm();
    EXPECT_LT(state_distance<S>(pose_to_world(scene, product.mean), moved_product.mean),
              testing::eps_tolerance<S>(2e4, scale));
    const Mat<S, T, T> covariance = pose_tangent_to_world(scene, product.covariance);
    EXPECT_LT((moved_product.covariance - covariance).norm(),
              testing::eps_tolerance<S>(2e4, covariance.norm()));
  }
}

// q and -q are one rotation: flipping any expert's sign changes nothing, and the result's sign
// is canonical (w >= 0).
TYPED_TEST(PoseProductOfExpertsTest, IgnoresTheExpertsQuaternionSigns) {
  using S = TypeParam;
  testing::Rng rng(125);
  for (int trial = 0; trial < 20; ++trial) {
    const auto experts = random_experts<S>(rng, 3, 0.6);
    auto flipped = experts;
    for (std::size_t j = 0; j < flipped.size(); ++j) {
      if ((trial >> j) & 1) flipped[j].mean.orientation.coeffs() *= S(-1);
    }
    PoseGaussian<S> product;
    PoseGaussian<S> flipped_product;
    ASSERT_EQ((multiply_pose_experts<S, P>(experts, {}, product)), Status::Ok);
    ASSERT_EQ((multiply_pose_experts<S, P>(flipped, {}, flipped_product)), Status::Ok);
    EXPECT_GE(product.mean.orientation.w(), S(0));
    EXPECT_LT(
        (product.mean.orientation.coeffs() - flipped_product.mean.orientation.coeffs()).norm(),
        testing::eps_tolerance<S>(1e3));
    EXPECT_LT((product.covariance - flipped_product.covariance).norm(),
              testing::eps_tolerance<S>(1e3, product.covariance.norm()));
  }
}

// Started at the previous cycle's product (the scene since moved by 1 mm and 0.5 degrees), the
// iteration reaches the same product as from scratch, in no more updates.
TYPED_TEST(PoseProductOfExpertsTest, AWarmStartReachesTheSameProduct) {
  using S = TypeParam;
  testing::Rng rng(127);
  for (int trial = 0; trial < 20; ++trial) {
    const auto experts = random_experts<S>(rng, 3, 0.3);
    PoseState<S> nudge{
        S(1e-3) * testing::random_matrix<S, 3, 1>(rng).normalized(),
        quaternion_exp<S>(S(0.0087) * testing::random_matrix<S, 3, 1>(rng).normalized())};
    std::vector<PoseExpert<S>> before;
    for (const auto& e : experts)
      before.push_back(
          {pose_to_world(nudge, e.mean), pose_tangent_to_world(nudge, e.precision), e.weight});
    PoseGaussian<S> previous;
    PoseGaussian<S> cold;
    PoseGaussian<S> warm;
    int cold_updates = 0;
    int warm_updates = 0;
    ASSERT_EQ((multiply_pose_experts<S, P>(before, {}, previous)), Status::Ok);
    ASSERT_EQ((multiply_pose_experts<S, P>(experts, {}, cold, &cold_updates)), Status::Ok);
    ASSERT_EQ((multiply_pose_experts_from<S, P>(experts, previous.mean, {}, warm, &warm_updates)),
              Status::Ok);
    EXPECT_LT(state_distance<S>(cold.mean, warm.mean),
              10 * static_cast<double>(ManifoldIteration<S>{}.tolerance) +
                  testing::eps_tolerance<S>(1e4));
    EXPECT_LE(warm_updates, cold_updates);
  }
  PoseGaussian<S> out;
  PoseState<S> nan_start;
  nan_start.position.x() = std::numeric_limits<S>::quiet_NaN();
  const auto experts = random_experts<S>(rng, 2, 0.3);
  EXPECT_EQ((multiply_pose_experts_from<S, P>(experts, nan_start, {}, out)), Status::NonFinite);
}

TEST(PoseProductOfExperts, RefusesBadInputAndWritesNothing) {
  testing::Rng rng(126);
  const auto good = random_experts<double>(rng, 2, 0.3);
  PoseGaussian<double> out;
  out.mean.position = {7, 7, 7};
  const auto expect_refused = [&](const std::vector<PoseExpert<double>>& experts,
                                  const ManifoldIteration<double>& iteration, Status expected) {
    EXPECT_EQ((multiply_pose_experts<double, P>(experts, iteration, out)), expected);
    EXPECT_EQ(out.mean.position, (Vec<double, 3>(7, 7, 7)));
  };
  expect_refused({}, {}, Status::InvalidArgument);
  expect_refused(random_experts<double>(rng, P + 1, 0.3), {}, Status::CapacityExceeded);
  expect_refused(good, {0.0, 20}, Status::InvalidArgument);
  expect_refused(good, {1e-8, 0}, Status::InvalidArgument);
  auto bad = good;
  bad[1].mean.orientation.coeffs()[2] = std::numeric_limits<double>::quiet_NaN();
  expect_refused(bad, {}, Status::NonFinite);
  bad = good;
  bad[0].weight = -1;
  expect_refused(bad, {}, Status::InvalidArgument);
  bad = good;
  bad[0].precision(0, 1) += 1;
  expect_refused(bad, {}, Status::NotPositiveDefinite);
  bad = good;
  for (auto& e : bad)
    e.precision.setZero();
  expect_refused(bad, {}, Status::NotPositiveDefinite);
  // Experts 120 degrees apart need more than one update.
  std::vector<PoseExpert<double>> apart(2);
  apart[1].mean.orientation = yaw<double>(2.1);
  expect_refused(apart, {1e-8, 1}, Status::NotConverged);
}

}  // namespace
}  // namespace birp
