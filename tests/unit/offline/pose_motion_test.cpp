#include <numbers>
#include <offline/defaults.hpp>
#include <offline/pose_motion.hpp>

#include <gtest/gtest.h>

namespace birp::offline {
namespace {

using Eigen::Quaterniond;
using Eigen::Vector3d;

TrackingParameters<double> default_tracking() {
  return {kDefaultControlCost, 0.0, kDefaultMinPrecision, kDefaultMaxPrecision};
}

// A reference that stays at one pose (1 cm and 0.01 rad sure of it, 1 m/s and 1 rad/s of the
// rates), turned 100 degrees from the start: the motion gets there and stays, at rest.
TEST(PoseMotion, SettlesOnAStillReference) {
  PoseGaussian<double> still;
  still.mean = {Vector3d(0.3, -0.2, 1.0),
                Quaterniond(Eigen::AngleAxisd(1.75, Vector3d(1, 2, -1).normalized()))};
  still.covariance.topLeftCorner<6, 6>() *= 1e-4;
  const std::vector<PoseGaussian<double>> references(200, still);
  const PoseState<double> start{Vector3d(0.5, 0.1, 0.9), Quaterniond::Identity()};
  std::vector<PoseState<double>> motion;
  ASSERT_EQ(track_pose_references(references, start, default_tracking(), 0.01, motion), Status::Ok);
  ASSERT_EQ(motion.size(), 200U);
  EXPECT_LT((motion[0].position - start.position).norm(), 1e-12);
  for (std::size_t t = 150; t < 200; ++t) {
    EXPECT_LT((motion[t].position - still.mean.position).norm(), 1e-3) << t;
    EXPECT_LT(log_at<double>(still.mean.orientation, motion[t].orientation).norm(), 1e-3) << t;
    EXPECT_LT(motion[t].angular_velocity.norm(), 1e-2) << t;
  }
}

}  // namespace
}  // namespace birp::offline
