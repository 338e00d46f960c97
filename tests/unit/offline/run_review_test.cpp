// birp review's arithmetic on a run log made here: the arm held at its ready posture while the
// plan moves away from it along x, so the distance at phase s is known (1 cm times s).
#include <fstream>
#include <offline/run_review.hpp>
#include <sstream>
#include <stdexcept>
#include <temp_dir.hpp>

#include <gtest/gtest.h>

namespace birp::offline {
namespace {

constexpr int kJoints = curi::kArmJoints;

std::string header() {
  std::string h = "time_s,phase,status,arm_phase,leader_x,leader_y,leader_z,ref_x,ref_y,ref_z";
  for (int j = 1; j <= kJoints; ++j)
    h += ",measured_q" + std::to_string(j);
  return h + "\n";
}

std::string row(double time, double phase, const std::string& status, const Vec<double, kJoints>& q,
                const Eigen::Vector3d& reference = {0, 0, 0}) {
  std::ostringstream line;
  line.precision(17);
  line << time << "," << phase << "," << status << ",operation enabled,0.6,0.2,1.0";
  for (const double x : reference)
    line << "," << x;
  for (int j = 0; j < kJoints; ++j)
    line << "," << q[j];
  return line.str() + "\n";
}

class RunReviewTest : public ::testing::Test {
 protected:
  void SetUp() override {
    ASSERT_EQ(curi::make_arm_chain<double>(curi::Side::Right, {}, curi::ArmMount::V2,
                                           curi::Tool::HandTcp, chain_),
              Status::Ok);
    q_ = curi::ready_posture<double>(curi::Side::Right);
    RigidTransform<double> tool;
    ASSERT_EQ(forward_kinematics(chain_, q_, tool), Status::Ok);
    tool_ = tool.translation;
    planned_.resize(3, 5);  // at the ready tool point at phase 0, 1 cm along x at phase 1
    for (Eigen::Index k = 0; k < planned_.cols(); ++k)
      planned_.col(k) = tool.translation + Eigen::Vector3d(0.01 * static_cast<double>(k) / 4, 0, 0);
  }

  std::string write(const std::string& text) const {
    const std::string path = (dir_ / "run.csv").string();
    std::ofstream(path) << text;
    return path;
  }

  testing::TempDir dir_;
  SerialChain<double, kJoints> chain_;
  Vec<double, kJoints> q_;
  Eigen::Vector3d tool_;
  Eigen::MatrixXd planned_;
};

TEST_F(RunReviewTest, TheDistanceIsTheToolsFromThePlanAtTheSamePhase) {
  std::string log = header() + row(0.0, 0.0, "not started", Vec<double, kJoints>::Zero()) +
                    row(0.004, 0.0, "waiting for the leader", q_);
  const std::vector<double> phases{0.0, 0.1, 0.35, 0.5, 0.9, 1.0, 1.0};
  for (std::size_t i = 0; i < phases.size(); ++i)
    log += row(0.008 + 0.004 * static_cast<double>(i), phases[i],
               i + 1 == phases.size() ? "finished" : "tracking", q_,
               tool_ + Eigen::Vector3d(0, 0, 0.002 * static_cast<double>(i)));
  const RunReview review = review_run(write(log), planned_, chain_);
  EXPECT_EQ(review.logged_cycles, 2 + phases.size());
  ASSERT_EQ(review.distance.size(), static_cast<Eigen::Index>(phases.size()));
  for (std::size_t i = 0; i < phases.size(); ++i) {
    const auto k = static_cast<Eigen::Index>(i);
    EXPECT_NEAR(review.distance[k], 0.01 * phases[i], 1e-12) << "phase " << phases[i];
    EXPECT_NEAR(review.time[k], 0.004 * static_cast<double>(i), 1e-12);
    EXPECT_NEAR(review.tracking_error[k], 0.002 * static_cast<double>(i), 1e-12);
  }
  EXPECT_EQ(review.leader.col(0), Eigen::Vector3d(0.6, 0.2, 1.0));
  const Figure figure = review_figure(review, planned_, "run");
  ASSERT_EQ(figure.panels.size(), 2U);
  EXPECT_NEAR(figure.panels[1].curves[0].points(1, 3), 5.0, 1e-9);  // mm at phase 0.5
}

TEST_F(RunReviewTest, ALogItCannotReviewIsAnErrorNamingWhy) {
  const auto message = [&](const std::string& text) {
    try {
      (void)review_run(write(text), planned_, chain_);
    } catch (const std::invalid_argument& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  EXPECT_NE(message("time_s,phase\n0,0\n").find("no column 'status'"), std::string::npos);
  EXPECT_NE(message(header() + row(0, 0, "not started", q_)).find("no cycle was commanded"),
            std::string::npos);
  std::string no_joint = header();
  no_joint.replace(no_joint.find(",measured_q7"), 12, ",other");
  EXPECT_NE(message(no_joint + row(0, 0, "tracking", q_)).find("no column 'measured_q7'"),
            std::string::npos);
}

}  // namespace
}  // namespace birp::offline
