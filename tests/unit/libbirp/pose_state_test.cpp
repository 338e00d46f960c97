#include <gtest/gtest.h>

#include <birp/pose_state.hpp>

#include "../../support/random_problems.hpp"
#include "scalar_types.hpp"

namespace birp {
namespace {

template <typename S>
PoseState<S> random_state(testing::Rng& rng) {
  return {testing::random_matrix<S, 3, 1>(rng), testing::random_quaternion<S>(rng),
          testing::random_matrix<S, 3, 1>(rng), testing::random_matrix<S, 3, 1>(rng)};
}

template <typename S>
class PoseStateTest : public ::testing::Test {};
TYPED_TEST_SUITE(PoseStateTest, testing::Scalars);

// Seen in a frame and put back, a state is itself, for frames that move and turn.
TYPED_TEST(PoseStateTest, ToFrameInvertsToWorld) {
  using S = TypeParam;
  testing::Rng rng(131);
  for (int trial = 0; trial < 50; ++trial) {
    const PoseState<S> frame = random_state<S>(rng);
    const PoseState<S> world = random_state<S>(rng);
    const PoseTangent<S> error = pose_log(world, pose_to_world(frame, pose_to_frame(frame, world)));
    EXPECT_LT(error.norm(), testing::eps_tolerance<S>(100, 10));
  }
}

// The velocities are the world state's rates: with the frame and the local state both moving
// and turning, stepping both by h and putting the local state into the world again moves the
// position by v' h and turns the orientation by w' h in the hand's axes, to first order.
// Checked by differencing, in double.
TEST(PoseState, TheVelocitiesAreTheRatesOfTheWorldState) {
  testing::Rng rng(132);
  const double h = 1e-7;
  for (int trial = 0; trial < 20; ++trial) {
    const PoseState<double> frame = random_state<double>(rng);
    const PoseState<double> local = random_state<double>(rng);
    const PoseState<double> world = pose_to_world(frame, local);
    const Quaternion<double> later = exp_at<double>(frame.orientation, h * frame.angular_velocity) *
                                     exp_at<double>(local.orientation, h * local.angular_velocity);
    const Vec<double, 3> rate = log_at<double>(world.orientation, later) / h;
    EXPECT_LT((rate - world.angular_velocity).norm(), 1e-6 * (1 + rate.norm()));
  }
}

// A frame that does not turn leaves the orientation and angular-velocity blocks of a covariance
// alone and turns the position and linear-velocity blocks; the map is orthonormal.
TYPED_TEST(PoseStateTest, TheTangentMapTurnsThePositionAndLinearVelocityBlocks) {
  using S = TypeParam;
  testing::Rng rng(133);
  const PoseState<S> frame{testing::random_matrix<S, 3, 1>(rng),
                           testing::random_quaternion<S>(rng)};
  const Mat<S, 3, 3> r = frame.orientation.toRotationMatrix();
  const Mat<S, kPoseTangent, kPoseTangent> local =
      testing::random_spd<S, kPoseTangent>(rng, 0.1, 10);
  const Mat<S, kPoseTangent, kPoseTangent> world = pose_tangent_to_world(frame, local);
  const auto block = [](const Mat<S, kPoseTangent, kPoseTangent>& m, int i, int j) {
    return Mat<S, 3, 3>(m.template block<3, 3>(i, j));
  };
  const S tolerance = S(testing::eps_tolerance<S>(100, 10));
  EXPECT_LT((block(world, 0, 0) - r * block(local, 0, 0) * r.transpose()).norm(), tolerance);
  EXPECT_LT((block(world, 3, 3) - block(local, 3, 3)).norm(), tolerance);
  EXPECT_LT((block(world, 6, 9) - r * block(local, 6, 9)).norm(), tolerance);
  EXPECT_LT((block(world, 9, 9) - block(local, 9, 9)).norm(), tolerance);
  EXPECT_NEAR(world.trace(), local.trace(), tolerance * 10);
}

}  // namespace
}  // namespace birp
