#include <gtest/gtest.h>

#include <birp/task_frame.hpp>

#include "../../support/random_problems.hpp"

namespace birp {
namespace {

TEST(TaskFrame, ObservationAndWorldMapsAreInverse) {
  testing::Rng rng(3);
  for (int trial = 0; trial < 50; ++trial) {
    const auto frame = TaskFrame<double, 3>::moving(testing::random_rotation<double>(rng),
                                                    testing::random_matrix<double, 6, 1>(rng));
    ASSERT_EQ(validate(frame), Status::Ok);
    const Vec<double, 6> world = testing::random_matrix<double, 6, 1>(rng);
    EXPECT_LT((mean_to_world(frame, to_frame(frame, world)) - world).norm(), 1e-12);
  }
}

// The relative frame carries the other arm's velocity, so it observes relative velocity.
TEST(TaskFrame, RelativeFrameObservesRelativeVelocity) {
  const Vec<double, 4> other = (Vec<double, 4>() << 1, 2, 0.5, -0.25).finished();
  const auto frame = TaskFrame<double, 2>::moving(Mat<double, 2, 2>::Identity(), other);
  const Vec<double, 4> self = (Vec<double, 4>() << 3, 3, 0.5, 0.75).finished();
  const Vec<double, 4> seen = to_frame(frame, self);
  EXPECT_DOUBLE_EQ(seen[2], 0.0);
  EXPECT_DOUBLE_EQ(seen[3], 1.0);
}

// Moving a Gaussian to the world keeps densities: p_world(x) = p_local(to_frame(x)).
TEST(TaskFrame, GaussianToWorldPreservesDensity) {
  testing::Rng rng(4);
  const auto frame = TaskFrame<double, 3>::moving(testing::random_rotation<double>(rng),
                                                  testing::random_matrix<double, 6, 1>(rng));
  const Gaussian<double, 6> local{testing::random_matrix<double, 6, 1>(rng),
                                  testing::random_spd<double, 6>(rng, 0.1, 2)};
  const Gaussian<double, 6> world = to_world(frame, local);
  for (int trial = 0; trial < 20; ++trial) {
    const Vec<double, 6> x = testing::random_matrix<double, 6, 1>(rng);
    double in_world = 0;
    double in_frame = 0;
    ASSERT_EQ((log_density<double, 6>(world, x, in_world)), Status::Ok);
    ASSERT_EQ((log_density<double, 6>(local, to_frame(frame, x), in_frame)), Status::Ok);
    EXPECT_NEAR(in_world, in_frame, 1e-9);
  }
}

TEST(TaskFrame, RejectsNonOrthonormalAndNonFiniteFrames) {
  auto frame = TaskFrame<double, 3>::at(Vec<double, 3>(1, 2, 3));
  EXPECT_EQ(validate(frame), Status::Ok);
  frame.rotation(0, 0) = 2.0;
  EXPECT_EQ(validate(frame), Status::InvalidArgument);
  frame = TaskFrame<double, 3>::at(Vec<double, 3>(1, std::numeric_limits<double>::infinity(), 3));
  EXPECT_EQ(validate(frame), Status::NonFinite);
}

}  // namespace
}  // namespace birp
