#include <cmath>
#include <numbers>
#include <offline/phase_samples.hpp>
#include <offline/synthetic_demonstrations.hpp>

#include <gtest/gtest.h>

#include <birp/unit_quaternion.hpp>

namespace birp::offline {
namespace {

using Eigen::Quaterniond;
using Eigen::Vector3d;

Quaterniond about(const Vector3d& axis, double angle) {
  return Quaterniond(Eigen::AngleAxisd(angle, axis.normalized()));
}

// A hand spinning in place at a constant rate, recorded every 10 ms with every other sample's
// sign flipped: slerp puts the resampled orientations on the rotation itself, with continuous
// signs, through several half turns; the angular velocity is the rate, in the hand's axes (the
// spin's axis seen from the tilted hand, the same throughout).
TEST(PhaseSamples, OrientationsOfASpinningHandAreContinuousAndKeepTheRate) {
  const Vector3d axis = Vector3d(1, -1, 2).normalized();
  const Quaterniond tilt = about(Vector3d::UnitX(), 0.4);  // the spin is about a world axis
  const double rate = 4.0;                                 // rad/s: 2.5 turns in 4 s
  std::vector<double> time;
  std::vector<Quaterniond> recorded;
  for (int i = 0; i <= 400; ++i) {
    time.push_back(0.01 * i);
    recorded.push_back(about(axis, rate * time.back()) * tilt);
    if (i % 2 == 1) recorded.back().coeffs() *= -1;
  }
  std::vector<double> query;
  for (int t = 0; t < 97; ++t)
    query.push_back(4.0 * t / 96);
  const std::vector<Quaterniond> resampled = interpolate_orientations(time, recorded, query);
  ASSERT_EQ(resampled.size(), query.size());
  for (std::size_t t = 0; t < query.size(); ++t) {
    EXPECT_LT(log_at<double>(about(axis, rate * query[t]) * tilt, resampled[t]).norm(), 1e-12);
    if (t > 0) {
      EXPECT_GT(resampled[t].dot(resampled[t - 1]), 0.9);  // no sign jump
    }
  }
  const Eigen::MatrixXd omega = angular_velocities(resampled, 4.0 / 96);
  for (Eigen::Index t = 0; t < omega.cols(); ++t)
    EXPECT_LT((omega.col(t) - rate * (tilt.conjugate() * axis)).norm(), 1e-9) << t;
}

// Between two samples slerp is the constant-rate rotation from one to the other; outside the
// recording the orientation is held.
TEST(PhaseSamples, OrientationsInterpolateBySlerpAndHoldOutside) {
  const std::vector<double> time{0.0, 1.0};
  const std::vector<Quaterniond> recorded{Quaterniond::Identity(), about(Vector3d::UnitZ(), 2.0)};
  const std::vector<Quaterniond> out =
      interpolate_orientations(time, recorded, {-1.0, 0.25, 0.5, 2.0});
  EXPECT_LT(log_at<double>(Quaterniond::Identity(), out[0]).norm(), 1e-15);
  EXPECT_LT(log_at<double>(about(Vector3d::UnitZ(), 0.5), out[1]).norm(), 1e-15);
  EXPECT_LT(log_at<double>(about(Vector3d::UnitZ(), 1.0), out[2]).norm(), 1e-15);
  EXPECT_LT(log_at<double>(recorded[1], out[3]).norm(), 1e-15);
}

// The synthetic pouring demonstrations carry the bottle's tilt; resampling keeps one orientation
// and one angular velocity per hand and phase sample, and none for a position-only set.
TEST(PhaseSamples, ResamplingKeepsTheHandsOrientation) {
  const DemonstrationSet pouring = pouring_demonstrations(3, 1);
  ASSERT_TRUE(pouring.has_orientation);
  const PhaseSamples samples = resample_demonstrations(pouring, 50);
  ASSERT_TRUE(samples.has_orientation());
  ASSERT_EQ(samples.orientations.size(), 3U);
  for (std::size_t d = 0; d < 3; ++d) {
    for (std::size_t h = 0; h < 2; ++h) {
      ASSERT_EQ(samples.orientations[d][h].size(), 50U);
      ASSERT_EQ(samples.angular_velocities[d][h].cols(), 50);
      const auto& track = pouring.demos[d].arm[h].orientation;
      EXPECT_LT(log_at<double>(track.front(), samples.orientations[d][h].front()).norm(), 1e-12);
      EXPECT_LT(log_at<double>(track.back(), samples.orientations[d][h].back()).norm(), 1e-12);
    }
  }
  // The bottle (right hand) tilts: its angular velocity is not zero throughout.
  EXPECT_GT(samples.angular_velocities[0][1].colwise().norm().maxCoeff(), 0.1);
  EXPECT_FALSE(resample_demonstrations(bezier_demonstrations(3), 50).has_orientation());
}

}  // namespace
}  // namespace birp::offline
