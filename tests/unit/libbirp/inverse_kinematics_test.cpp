#include <gtest/gtest.h>

#include <birp/curi_arms.hpp>
#include <birp/inverse_kinematics.hpp>

#include "../../support/random_problems.hpp"
#include "scalar_types.hpp"

namespace birp {
namespace {

template <typename S>
using Joints = Vec<S, curi::kArmJoints>;

template <typename S>
SerialChain<S, curi::kArmJoints> left_arm() {
  SerialChain<S, curi::kArmJoints> chain;
  EXPECT_EQ(
      curi::make_arm_chain<S>(curi::Side::Left, {}, curi::ArmMount::V2, curi::Tool::HandTcp, chain),
      Status::Ok);
  return chain;
}

// A random configuration kept 0.05 rad inside the limits, and a start up to `spread` rad away
// from it (clamped to the limits): a tracking controller's IK starts at the previous cycle's
// answer. DLS is a local method; from far away it can end in a limit-bound local minimum, which
// it reports as Unreachable (about 7 % of starts anywhere within 3 rad, seed 52).
template <typename S>
std::pair<Joints<S>, Joints<S>> random_case(testing::Rng& rng,
                                            const SerialChain<S, curi::kArmJoints>& chain,
                                            double spread) {
  Joints<S> truth;
  Joints<S> start;
  for (int i = 0; i < curi::kArmJoints; ++i) {
    const double lo = static_cast<double>(chain.lower[i]) + 0.05;
    const double hi = static_cast<double>(chain.upper[i]) - 0.05;
    truth[i] = testing::uniform<S>(rng, lo, hi);
    start[i] = static_cast<S>(
        std::clamp(static_cast<double>(truth[i]) + testing::uniform<double>(rng, -spread, spread),
                   static_cast<double>(chain.lower[i]), static_cast<double>(chain.upper[i])));
  }
  return {truth, start};
}

TEST(InverseKinematics, ReachesRandomReachablePositionsWithinLimits) {
  testing::Rng rng(51);
  const auto chain = left_arm<double>();
  IkOptions<double, 7> options;
  options.position_tolerance = 1e-7;
  int reached = 0;
  constexpr int kTargets = 500;
  for (int trial = 0; trial < kTargets; ++trial) {
    const auto [truth, start] = random_case(rng, chain, 0.5);
    RigidTransform<double> pose;
    ASSERT_EQ(forward_kinematics(chain, truth, pose), Status::Ok);
    IkResult<double, 7> result;
    const Status status =
        solve_ik(chain, IkTarget<double>::at(pose.translation), start, options, result);
    EXPECT_EQ(status, Status::Ok) << "trial " << trial << " error " << result.position_error;
    EXPECT_TRUE(within_limits(chain, result.q));
    RigidTransform<double> reached_pose;
    ASSERT_EQ(forward_kinematics(chain, result.q, reached_pose), Status::Ok);
    EXPECT_LT((reached_pose.translation - pose.translation).norm(), 1e-6);
    reached += status == Status::Ok ? 1 : 0;
  }
  ::testing::Test::RecordProperty("reached",
                                  std::to_string(reached) + "/" + std::to_string(kTargets));
}

TEST(InverseKinematics, ReachesRandomReachablePosesWithOrientation) {
  testing::Rng rng(52);
  const auto chain = left_arm<double>();
  IkOptions<double, 7> options;
  for (int trial = 0; trial < 200; ++trial) {
    const auto [truth, start] = random_case(rng, chain, 0.2);
    RigidTransform<double> pose;
    ASSERT_EQ(forward_kinematics(chain, truth, pose), Status::Ok);
    IkResult<double, 7> result;
    ASSERT_EQ(solve_ik(chain, IkTarget<double>::posed(pose.translation, pose.rotation), start,
                       options, result),
              Status::Ok)
        << "trial " << trial << " errors " << result.position_error << " m, "
        << result.orientation_error << " rad";
    EXPECT_LT(result.position_error, 1e-6);
    EXPECT_LT(result.orientation_error, 1e-5);
    EXPECT_TRUE(within_limits(chain, result.q));
  }
}

TEST(InverseKinematics, FloatReachesWithinSinglePrecision) {
  testing::Rng rng(53);
  const auto chain = left_arm<float>();
  IkOptions<float, 7> options;
  options.position_tolerance = 2e-6F;  // a few float ULPs of a 1 m reach
  for (int trial = 0; trial < 100; ++trial) {
    const auto [truth, start] = random_case(rng, chain, 0.3);
    RigidTransform<float> pose;
    ASSERT_EQ(forward_kinematics(chain, truth, pose), Status::Ok);
    IkResult<float, 7> result;
    EXPECT_EQ(solve_ik(chain, IkTarget<float>::at(pose.translation), start, options, result),
              Status::Ok)
        << "trial " << trial << " error " << result.position_error;
    EXPECT_TRUE(within_limits(chain, result.q));
  }
}

// Out of reach: a status, the closest configuration found, finite and within limits.
TEST(InverseKinematics, ReportsUnreachableTargetsWithoutNaN) {
  const auto chain = left_arm<double>();
  IkOptions<double, 7> options;
  const Joints<double> start = (chain.lower + chain.upper) / 2;
  for (const Vec<double, 3>& far : {Vec<double, 3>(3.0, 2.0, 1.0), Vec<double, 3>(0.2, 0.0, -2.0),
                                    Vec<double, 3>(-4.0, -4.0, 4.0)}) {
    IkResult<double, 7> result;
    EXPECT_EQ(solve_ik(chain, IkTarget<double>::at(far), start, options, result),
              Status::Unreachable);
    EXPECT_TRUE(result.q.allFinite());
    EXPECT_TRUE(within_limits(chain, result.q));
    RigidTransform<double> pose;
    ASSERT_EQ(forward_kinematics(chain, result.q, pose), Status::Ok);
    EXPECT_NEAR(result.position_error, (pose.translation - far).norm(), 1e-12);
    // Closest: the arm reaches out towards the target, so the error is below the start's.
    RigidTransform<double> start_pose;
    ASSERT_EQ(forward_kinematics(chain, start, start_pose), Status::Ok);
    EXPECT_LT(result.position_error, (start_pose.translation - far).norm());
  }
}

TEST(InverseKinematics, RefusesNonFiniteInput) {
  const auto chain = left_arm<double>();
  IkResult<double, 7> result;
  result.q.setConstant(0.123);
  const Vec<double, 3> nan(std::numeric_limits<double>::quiet_NaN(), 0, 0);
  EXPECT_EQ(solve_ik(chain, IkTarget<double>::at(nan), Joints<double>::Zero().eval(), {}, result),
            Status::NonFinite);
  EXPECT_TRUE(result.q.isConstant(0.123));  // untouched
  Joints<double> bad_start = Joints<double>::Zero();
  bad_start[2] = std::numeric_limits<double>::infinity();
  EXPECT_EQ(
      solve_ik(chain, IkTarget<double>::at(Vec<double, 3>(0.5, 0.3, 1.0)), bad_start, {}, result),
      Status::NonFinite);
}

// The targets' constructors define every member: a position target's orientation is free and
// the identity (`IkTarget<S>{position, {}, false}` left it uninitialised, and the runtime's IK
// refused such targets as non-finite now and then).
TEST(InverseKinematics, TargetConstructorsDefineTheOrientation) {
  const Vec<double, 3> p(0.5, 0.3, 1.0);
  const IkTarget<double> at = IkTarget<double>::at(p);
  EXPECT_TRUE(at.orientation.isIdentity(0.0));
  EXPECT_FALSE(at.constrain_orientation);
  EXPECT_EQ(at.position, p);
  const Mat<double, 3, 3> turned = Eigen::AngleAxisd(0.3, Vec<double, 3>::UnitZ()).matrix();
  const IkTarget<double> posed = IkTarget<double>::posed(p, turned);
  EXPECT_TRUE(posed.constrain_orientation);
  EXPECT_EQ(posed.orientation, turned);
}

// The posture term works in the task's null space: the target is still reached, and the
// solution ends nearer the posture than without it.
TEST(InverseKinematics, PostureActsInTheNullSpace) {
  testing::Rng rng(54);
  const auto chain = left_arm<double>();
  int closer = 0;
  for (int trial = 0; trial < 50; ++trial) {
    const auto [truth, start] = random_case(rng, chain, 0.3);
    RigidTransform<double> pose;
    ASSERT_EQ(forward_kinematics(chain, truth, pose), Status::Ok);
    IkOptions<double, 7> plain;
    IkOptions<double, 7> with_posture;
    with_posture.use_posture = true;
    with_posture.posture = truth + Joints<double>::Constant(0.05);
    with_posture.posture = with_posture.posture.cwiseMin(chain.upper).cwiseMax(chain.lower);
    IkResult<double, 7> a;
    IkResult<double, 7> b;
    ASSERT_EQ(solve_ik(chain, IkTarget<double>::at(pose.translation), start, plain, a), Status::Ok);
    ASSERT_EQ(solve_ik(chain, IkTarget<double>::at(pose.translation), start, with_posture, b),
              Status::Ok);
    closer += (b.q - with_posture.posture).norm() < (a.q - with_posture.posture).norm() ? 1 : 0;
  }
  EXPECT_GE(closer, 45);
}

}  // namespace
}  // namespace birp
