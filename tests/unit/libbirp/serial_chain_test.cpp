#include <gtest/gtest.h>

#include <birp/curi_arms.hpp>

#include "../../support/random_problems.hpp"
#include "scalar_types.hpp"

namespace birp {
namespace {

using Chain = SerialChain<double, curi::kArmJoints>;
using Joints = Vec<double, curi::kArmJoints>;

Joints random_joints(testing::Rng& rng, const Chain& chain) {
  Joints q;
  for (int i = 0; i < curi::kArmJoints; ++i) {
    q[i] = testing::uniform<double>(rng, chain.lower[i], chain.upper[i]);
  }
  return q;
}

template <typename S>
class BarePanda : public ::testing::Test {};
TYPED_TEST_SUITE(BarePanda, testing::Scalars);

// The vendor's sanity check: all joints at 0, the flange is at (0.088, 0, 0.926) m in link0.
TYPED_TEST(BarePanda, FlangeAtZeroConfiguration) {
  using S = TypeParam;
  SerialChain<S, curi::kArmJoints> chain;
  ASSERT_EQ(curi::make_bare_panda_chain<S>(curi::Tool::Flange, chain), Status::Ok);
  RigidTransform<S> flange;
  ASSERT_EQ(forward_kinematics(chain, Vec<S, 7>::Zero().eval(), flange), Status::Ok);
  EXPECT_NEAR(static_cast<double>(flange.translation.x()), 0.088, testing::eps_tolerance<S>(16));
  EXPECT_NEAR(static_cast<double>(flange.translation.y()), 0.0, testing::eps_tolerance<S>(16));
  EXPECT_NEAR(static_cast<double>(flange.translation.z()), 0.926, testing::eps_tolerance<S>(16));
  // The flange points down at q = 0 (z of link8 along -z of link0).
  EXPECT_NEAR(static_cast<double>(flange.rotation(2, 2)), -1.0, testing::eps_tolerance<S>(16));
}

TEST(SerialChain, ToolOffsetsFollowTheHandFrame) {
  Chain flange_chain;
  Chain tcp_chain;
  ASSERT_EQ(curi::make_bare_panda_chain<double>(curi::Tool::Flange, flange_chain), Status::Ok);
  ASSERT_EQ(curi::make_bare_panda_chain<double>(curi::Tool::HandTcp, tcp_chain), Status::Ok);
  RigidTransform<double> flange;
  RigidTransform<double> tcp;
  ASSERT_EQ(forward_kinematics(flange_chain, Joints::Zero().eval(), flange), Status::Ok);
  ASSERT_EQ(forward_kinematics(tcp_chain, Joints::Zero().eval(), tcp), Status::Ok);
  EXPECT_NEAR((tcp.translation - flange.translation).norm(), curi::kHandTcpOffset, 1e-15);
  EXPECT_NEAR(tcp.translation.z(), 0.926 - curi::kHandTcpOffset, 1e-12);
}

// The geometric Jacobian against central finite differences of the forward kinematics: linear
// rows against the position, angular rows against the rotation's change (R' R^T ~ [w]x).
TEST(SerialChain, JacobianMatchesFiniteDifferences) {
  testing::Rng rng(41);
  Chain chain;
  ASSERT_EQ(curi::make_arm_chain<double>(curi::Side::Left, {}, curi::ArmMount::V2,
                                         curi::Tool::HandTcp, chain),
            Status::Ok);
  constexpr double h = 1e-6;
  for (int trial = 0; trial < 50; ++trial) {
    const Joints q = random_joints(rng, chain);
    RigidTransform<double> pose;
    Mat<double, 6, 7> jacobian;
    ASSERT_EQ(forward_kinematics(chain, q, pose, &jacobian), Status::Ok);
    for (int i = 0; i < 7; ++i) {
      RigidTransform<double> plus;
      RigidTransform<double> minus;
      Joints qp = q;
      Joints qm = q;
      qp[i] += h;
      qm[i] -= h;
      ASSERT_EQ(forward_kinematics(chain, qp, plus), Status::Ok);
      ASSERT_EQ(forward_kinematics(chain, qm, minus), Status::Ok);
      const Vec<double, 3> linear = (plus.translation - minus.translation) / (2 * h);
      const Vec<double, 3> angular =
          rotation_vector<double>(plus.rotation * minus.rotation.transpose()) / (2 * h);
      EXPECT_LT((linear - jacobian.block<3, 1>(0, i)).norm(), 1e-8) << "joint " << i;
      EXPECT_LT((angular - jacobian.block<3, 1>(3, i)).norm(), 1e-8) << "joint " << i;
    }
  }
}

// curi.md: left and right are mirror images across the x-z plane, and
// q_right = [-q1, q2, -q3, q4, -q5, q6, q7] mirrors the left arm's wrist position.
TEST(CuriArms, RightArmMirrorsTheLeft) {
  testing::Rng rng(42);
  Chain left;
  Chain right;
  ASSERT_EQ(curi::make_arm_chain<double>(curi::Side::Left, {}, curi::ArmMount::V2,
                                         curi::Tool::Flange, left),
            Status::Ok);
  ASSERT_EQ(curi::make_arm_chain<double>(curi::Side::Right, {}, curi::ArmMount::V2,
                                         curi::Tool::Flange, right),
            Status::Ok);
  const Vec<double, 7> sign = (Vec<double, 7>() << -1, 1, -1, 1, -1, 1, 1).finished();
  for (int trial = 0; trial < 20; ++trial) {
    const Joints q = random_joints(rng, left);
    RigidTransform<double> l;
    RigidTransform<double> r;
    ASSERT_EQ(forward_kinematics(left, q, l), Status::Ok);
    ASSERT_EQ(forward_kinematics(right, q.cwiseProduct(sign).eval(), r), Status::Ok);
    EXPECT_NEAR(l.translation.x(), r.translation.x(), 1e-9);
    EXPECT_NEAR(l.translation.y(), -r.translation.y(), 1e-9);
    EXPECT_NEAR(l.translation.z(), r.translation.z(), 1e-9);
  }
}

// The two mount revisions differ by about 30 degrees at link0.
TEST(CuriArms, MountRevisionsDifferByAboutThirtyDegrees) {
  const auto v2 =
      transform_from_xyz_rpy<double>(curi::arm_mount(curi::Side::Left, curi::ArmMount::V2).xyz,
                                     curi::arm_mount(curi::Side::Left, curi::ArmMount::V2).rpy);
  const auto v1 =
      transform_from_xyz_rpy<double>(curi::arm_mount(curi::Side::Left, curi::ArmMount::V1).xyz,
                                     curi::arm_mount(curi::Side::Left, curi::ArmMount::V1).rpy);
  const double angle = rotation_vector<double>(v2.rotation * v1.rotation.transpose()).norm();
  EXPECT_NEAR(angle * 180 / std::numbers::pi, 30.0, 5.0);
}

TEST(CuriArms, TorsoAnglesMoveTheBaseAndAreChecked) {
  Chain still;
  Chain turned;
  ASSERT_EQ(curi::make_arm_chain<double>(curi::Side::Left, {}, curi::ArmMount::V2,
                                         curi::Tool::Flange, still),
            Status::Ok);
  ASSERT_EQ(curi::make_arm_chain<double>(curi::Side::Left, {0.5, 0.0, 0.0}, curi::ArmMount::V2,
                                         curi::Tool::Flange, turned),
            Status::Ok);
  // Waist yaw turns the arm's base about the vertical axis through the torso.
  const Mat<double, 3, 3> yaw = rotation_about<double>(Vec<double, 3>::UnitZ(), 0.5);
  EXPECT_LT((turned.base.rotation - yaw * still.base.rotation).norm(), 1e-12);
  EXPECT_EQ(curi::make_arm_chain<double>(curi::Side::Left, {2.0, 0.0, 0.0}, curi::ArmMount::V2,
                                         curi::Tool::Flange, turned),
            Status::InvalidArgument);
  EXPECT_EQ(curi::make_arm_chain<double>(curi::Side::Left,
                                         {std::numeric_limits<double>::quiet_NaN(), 0.0, 0.0},
                                         curi::ArmMount::V2, curi::Tool::Flange, turned),
            Status::NonFinite);
}

TEST(SerialChain, RefusesWrongJointCountsAndNonFiniteJoints) {
  SerialChain<double, 6> six;
  EXPECT_EQ((build_serial_chain<double, 6>({}, curi::kLeftArm, {}, six)), Status::CapacityExceeded);
  SerialChain<double, 8> eight;
  EXPECT_EQ((build_serial_chain<double, 8>({}, curi::kLeftArm, {}, eight)),
            Status::InvalidArgument);
  Chain chain;
  ASSERT_EQ(curi::make_bare_panda_chain<double>(curi::Tool::Flange, chain), Status::Ok);
  Joints q = Joints::Zero();
  q[3] = std::numeric_limits<double>::infinity();
  RigidTransform<double> pose;
  EXPECT_EQ(forward_kinematics(chain, q, pose), Status::NonFinite);
}

}  // namespace
}  // namespace birp
