#include <algorithm>
#include <limits>
#include <offline/synthetic_demonstrations.hpp>

#include <gtest/gtest.h>

namespace birp::offline {
namespace {

TEST(SyntheticDemonstrations, BezierCurvesInterpolateTheirEndControlPoints) {
  for (const int d : {2, 3}) {
    const DemonstrationSet set = bezier_demonstrations(d);
    ASSERT_EQ(set.demos.size(), 3U);
    for (const Demonstration& demo : set.demos) {
      EXPECT_EQ(demo.samples(), static_cast<std::size_t>(kBezierSamples));
      EXPECT_DOUBLE_EQ(demo.duration(), kBezierDuration);
    }
    // method.md section 9: the first demonstration starts at (0, 0[, 0]) and (8, 8[, 10]) and
    // both arms end at (4, 3) / (3.5, 3, 4).
    const Demonstration& first = set.demos[0];
    EXPECT_LT(first.arm[0].position.col(0).norm(), 1e-12);
    EXPECT_DOUBLE_EQ(first.arm[1].position(0, 0), 8.0);
    const Eigen::Index last = kBezierSamples - 1;
    EXPECT_LT((first.arm[0].position.col(last) - first.arm[1].position.col(last)).norm(), 1e-12);
    EXPECT_DOUBLE_EQ(first.arm[0].position(0, last), d == 2 ? 4.0 : 3.5);
  }
  // Degree 2: the midpoint of (0, 0), (1, 2), (2, 0) is (1, 1).
  Eigen::MatrixXd control(2, 3);
  control << 0, 1, 2, 0, 2, 0;
  EXPECT_LT((bezier_curve(control, 3).col(1) - Eigen::Vector2d(1, 1)).norm(), 1e-15);
}

// The two real task types must be playable on CURI: in its comfortable workspace, hands
// 0.2-0.6 m apart, a few seconds long.
void expect_curi_workspace(const DemonstrationSet& set) {
  for (const Demonstration& demo : set.demos) {
    EXPECT_GT(demo.duration(), 2.5);
    EXPECT_LT(demo.duration(), 4.5);
    for (const BodyTrack& arm : demo.arm) {
      EXPECT_GE(arm.position.row(0).minCoeff(), 0.6);
      EXPECT_LE(arm.position.row(0).maxCoeff(), 0.95);
      EXPECT_GE(arm.position.row(1).minCoeff(), -0.4);
      EXPECT_LE(arm.position.row(1).maxCoeff(), 0.4);
      EXPECT_GE(arm.position.row(2).minCoeff(), 0.9);
      EXPECT_LE(arm.position.row(2).maxCoeff(), 1.3);
    }
    // A loop, not colwise().norm().minCoeff(): GCC 12 -O2 for aarch64 reads a possibly empty
    // dynamic vector into that reduction and fails the build with -Werror=null-dereference.
    double closest = std::numeric_limits<double>::infinity();
    double farthest = 0.0;
    for (Eigen::Index t = 0; t < demo.arm[0].position.cols(); ++t) {
      const double apart = (demo.arm[0].position.col(t) - demo.arm[1].position.col(t)).norm();
      closest = std::min(closest, apart);
      farthest = std::max(farthest, apart);
    }
    EXPECT_GE(closest, 0.2);
    EXPECT_LE(farthest, 0.6);
  }
}

TEST(SyntheticDemonstrations, PouringIsALeaderFollowerTaskInCurisWorkspace) {
  const DemonstrationSet set = pouring_demonstrations(8, 4);
  expect_curi_workspace(set);
  EXPECT_EQ(set.object_names, std::vector<std::string>{"cup"});
  for (const Demonstration& demo : set.demos) {
    // From three quarters of the way on, the bottle is at a fixed pose relative to the cup hand.
    const auto n = static_cast<Eigen::Index>(demo.samples());
    for (Eigen::Index t = n * 3 / 4 + 1; t < n; ++t) {
      const Eigen::Vector3d relative = demo.arm[1].position.col(t) - demo.arm[0].position.col(t);
      EXPECT_LT((relative - Eigen::Vector3d(0, -0.13, 0.17)).norm(), 1e-9);
    }
    EXPECT_LT((demo.objects[0].position - demo.arm[0].position).colwise().norm().maxCoeff(), 0.051);
  }
  // The task parameters vary between demonstrations (else nothing generalises).
  EXPECT_GT((set.demos[0].arm[0].position.col(0) - set.demos[1].arm[0].position.col(0)).norm(),
            1e-3);
}

TEST(SyntheticDemonstrations, BoxCarryingHoldsTheBoxWithBothHandsInTheirGrasp) {
  const DemonstrationSet set = box_carrying_demonstrations(8, 4);
  expect_curi_workspace(set);
  EXPECT_EQ(set.object_names, std::vector<std::string>{"box"});
  double largest_yaw = 0.0;
  for (const Demonstration& demo : set.demos) {
    const auto n = static_cast<Eigen::Index>(demo.samples());
    const Eigen::Index grasp = (n - 1) * 2 / 5 + 1;
    const Eigen::Index placed = (n - 1) * 4 / 5;
    for (Eigen::Index t = grasp; t <= placed; ++t) {
      // Carrying: the hands hold the box's sides, 0.30 m apart, the box between them.
      const Eigen::Vector3d l = demo.arm[0].position.col(t);
      const Eigen::Vector3d r = demo.arm[1].position.col(t);
      EXPECT_NEAR((l - r).norm(), 0.30, 1e-9);
      EXPECT_LT((0.5 * (l + r) - demo.objects[0].position.col(t)).norm(), 1e-9);
      // and keep their grasp orientation on the box as it yaws.
      const auto at = static_cast<std::size_t>(t);
      for (const BodyTrack& hand : demo.arm)
        EXPECT_LT(hand.orientation[at].angularDistance(demo.objects[0].orientation[at]), 1e-9);
    }
    const std::vector<Eigen::Quaterniond>& box = demo.objects[0].orientation;
    largest_yaw = std::max(largest_yaw, box[static_cast<std::size_t>(grasp)].angularDistance(
                                            box[static_cast<std::size_t>(placed)]));
  }
  EXPECT_GT(largest_yaw, 0.05);  // the box turns while carried (rad)
}

}  // namespace
}  // namespace birp::offline
