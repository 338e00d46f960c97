#include <runtime/leader_monitor.hpp>

#include <gtest/gtest.h>

namespace birp::runtime {
namespace {

constexpr double kStale = 0.05;
constexpr double kMaxSpeed = 2.0;
constexpr std::size_t kConfirm = 3;

class LeaderMonitorTest : public ::testing::Test {
 protected:
  void SetUp() override { monitor.configure(kStale, kMaxSpeed, kConfirm, 0.03); }

  // A new sample at time t (sent and received at t), then the estimate at `now`.
  LeaderEstimate<double> feed(double t, const Vec<double, 3>& p, double now) {
    pose.valid = true;
    ++pose.sequence;
    pose.stamp = t;
    pose.received = t;
    pose.position = p;
    events = {};
    return monitor.update(pose, now, events);
  }

  LeaderMonitor<double> monitor;
  LeaderPose<double> pose;
  CycleEvents events;
};

TEST_F(LeaderMonitorTest, StaleUntilTheFirstSampleAndAfterTheTimeout) {
  CycleEvents e;
  EXPECT_TRUE(monitor.update(pose, 0.0, e).stale);  // nothing yet
  EXPECT_FALSE(monitor.update(pose, 0.0, e).available);
  auto estimate = feed(1.0, {0.5, 0.1, 1.0}, 1.0);
  EXPECT_TRUE(estimate.available);
  EXPECT_FALSE(estimate.stale);
  EXPECT_TRUE(events.leader_sample_accepted);
  e = {};
  EXPECT_FALSE(monitor.update(pose, 1.0 + kStale * 0.9, e).stale);  // same sample, repeated
  EXPECT_FALSE(e.leader_sample_accepted);
  EXPECT_TRUE(monitor.update(pose, 1.0 + kStale * 1.1, e).stale);
}

// A leader moving at constant velocity: the estimate converges to that velocity and the position
// is extrapolated from the last sample to now.
TEST_F(LeaderMonitorTest, EstimatesVelocityAndExtrapolates) {
  const Vec<double, 3> v(0.2, -0.1, 0.05);
  LeaderEstimate<double> e;
  for (int i = 0; i <= 100; ++i) {
    const double t = 0.01 * i;
    e = feed(t, Vec<double, 3>(0.5, 0, 1) + v * t, t + 0.004);
  }
  EXPECT_LT((e.velocity - v).norm(), 1e-6);
  EXPECT_LT((e.position - (Vec<double, 3>(0.5, 0, 1) + v * 1.004)).norm(), 1e-6);
}

TEST_F(LeaderMonitorTest, RejectsNonFiniteAndOutOfOrderSamples) {
  feed(1.0, {0.5, 0.1, 1.0}, 1.0);
  auto e = feed(1.01, {std::numeric_limits<double>::quiet_NaN(), 0.1, 1.0}, 1.01);
  EXPECT_TRUE(events.leader_non_finite_rejected);
  EXPECT_TRUE(e.position.allFinite());
  e = feed(0.99, {0.5, 0.1, 1.0}, 1.02);  // stamped before the accepted one
  EXPECT_TRUE(events.leader_out_of_order_rejected);
  pose.stamp = std::numeric_limits<double>::infinity();
  ++pose.sequence;
  events = {};
  e = monitor.update(pose, 1.03, events);
  EXPECT_TRUE(events.leader_non_finite_rejected);
  EXPECT_EQ(e.position, (Vec<double, 3>(0.5, 0.1, 1.0)));
}

// A leader that rebooted: after a stale silence its clock starts again near zero. Before, every
// sample was rejected as out of order until the new clock passed the old one (found by the
// robot loop's soak: the follower held for good after a leader up 5000 s restarted).
TEST_F(LeaderMonitorTest, AfterAStaleSilenceTheStreamStartsAfreshWhateverItsClock) {
  for (int i = 0; i <= 10; ++i)
    feed(5000.0 + 0.01 * i, {0.5, 0.1, 1.0}, 5000.0 + 0.01 * i);
  // Stamped by the leader's restarted clock, received on ours.
  const auto send = [&](double stamp, double received) {
    pose.valid = true;
    ++pose.sequence;
    pose.stamp = stamp;
    pose.received = received;
    pose.position = {0.52, 0.1, 1.0};
    events = {};
    return monitor.update(pose, received, events);
  };
  const LeaderEstimate<double> e = send(0.001, 5000.5);
  EXPECT_TRUE(events.leader_sample_accepted);
  EXPECT_FALSE(events.leader_out_of_order_rejected);
  EXPECT_FALSE(e.stale);
  EXPECT_TRUE(e.velocity.isZero());  // no velocity across the silence
  // Within the new stream, order is enforced again.
  (void)send(0.011, 5000.51);
  EXPECT_TRUE(events.leader_sample_accepted);
  (void)send(0.005, 5000.52);
  EXPECT_TRUE(events.leader_out_of_order_rejected);
}

// A jump is ignored until kConfirm consecutive samples agree on the new place; then it is taken
// without a velocity spike. A single outlier is ignored for good.
TEST_F(LeaderMonitorTest, ConfirmsJumpsBeforeAcceptingThem) {
  feed(0.00, {0.5, 0.0, 1.0}, 0.00);
  feed(0.01, {0.5, 0.0, 1.0}, 0.01);
  feed(0.02, {0.9, 0.0, 1.0}, 0.02);  // 40 m/s: an outlier
  EXPECT_TRUE(events.leader_jump_rejected);
  auto e = feed(0.03, {0.5, 0.0, 1.0}, 0.03);  // back where it was: accepted
  EXPECT_TRUE(events.leader_sample_accepted);
  EXPECT_NEAR(e.position.x(), 0.5, 1e-12);
  for (std::size_t i = 0; i < kConfirm; ++i) {
    e = feed(0.04 + 0.01 * static_cast<double>(i), {0.9, 0.0, 1.0},
             0.04 + 0.01 * static_cast<double>(i));
    if (i + 1 < kConfirm) {
      EXPECT_TRUE(events.leader_jump_rejected) << i;
      EXPECT_NEAR(e.position.x(), 0.5, 0.02) << i;
    }
  }
  EXPECT_TRUE(events.leader_sample_accepted);
  EXPECT_NEAR(e.position.x(), 0.9, 1e-12);
  EXPECT_TRUE(e.velocity.isZero());
}

}  // namespace
}  // namespace birp::runtime
