#include <gtest/gtest.h>

#include "../../support/blob_edits.hpp"
#include "controller_fixture.hpp"

namespace birp::runtime {
namespace {

using testing::CuriControllerFixture;

class ControllerTest : public ::testing::Test, public CuriControllerFixture {
 protected:
  void SetUp() override {
    ASSERT_EQ(configure(testing::golden_blob()).status, Status::Ok);
    ASSERT_EQ(controller->start(input), Status::Ok);
  }
  const Vec<double, 3> leader_start = task.start[index(Arm::Right)].origin.head<3>();
};

// Per-cycle steps never exceed the joints' velocity limits (scaled) times the period.
void expect_within_step_limits(const CuriChains& chains, const ControllerConfig<double, 7>& config,
                               const Vec<double, 7>& before, const Vec<double, 7>& after) {
  const Vec<double, 7> limit =
      config.joint_velocity_scale * config.control_period * chains[0].max_velocity;
  EXPECT_TRUE(((after - before).cwiseAbs().array() <= limit.array() * (1 + 1e-12)).all())
      << (after - before).transpose();
}

TEST(Controller, RefusesACorruptBlobAndNeverStarts) {
  CuriControllerFixture f;
  auto blob = testing::golden_blob();
  blob[300] ^= std::byte{0x10};
  const BlobReport report = f.configure(blob);
  EXPECT_EQ(report.status, Status::BadChecksum);
  EXPECT_EQ(f.controller->start(f.input), Status::InvalidArgument);
  const Vec<double, 3> leader = f.task.start[0].origin.head<3>();
  EXPECT_EQ(f.step(&leader).status, CycleStatus::NotStarted);
}

TEST(Controller, RefusesTasksMissingAFrameTheModelNeeds) {
  CuriControllerFixture f;
  f.config.mode = ControlMode::Synergistic;  // the right arm's model needs object 1
  f.config.coordination = OnlineCoordination::RelativeFrames;
  f.task.object_count = 1;
  EXPECT_EQ(f.configure(testing::golden_blob()).status, Status::InvalidArgument);
}

// The golden model is an `all` model: its left arm has a relative frame, its right arm none, and
// it has a relative-motion cost. As fitted, both followers run (the right one by the cost alone)
// and a synergistic pair is refused (the cost runs between a follower and its leader only);
// without the cost, the right follower would ignore its leader and is refused; each refusal
// names why, and independent arms are always taken.
TEST(Controller, RefusesCoordinationItCannotRun) {
  struct Case {
    ControlMode mode;
    Arm follower;
    OnlineCoordination coordination;
    const char* refusal;  // nullptr: accepted
  };
  const std::vector<Case> cases{
      {ControlMode::LeaderFollower, Arm::Left, OnlineCoordination::AsFitted, nullptr},
      {ControlMode::LeaderFollower, Arm::Right, OnlineCoordination::AsFitted, nullptr},
      {ControlMode::Synergistic, Arm::Left, OnlineCoordination::AsFitted,
       "runs online in leader-follower mode only"},
      {ControlMode::LeaderFollower, Arm::Left, OnlineCoordination::RelativeFrames, nullptr},
      {ControlMode::LeaderFollower, Arm::Right, OnlineCoordination::RelativeFrames,
       "the follower's model has neither a relative frame nor"},
      {ControlMode::Synergistic, Arm::Left, OnlineCoordination::RelativeFrames, nullptr},
      {ControlMode::LeaderFollower, Arm::Right, OnlineCoordination::Independent, nullptr},
      {ControlMode::Synergistic, Arm::Left, OnlineCoordination::Independent, nullptr},
  };
  for (const Case& c : cases) {
    CuriControllerFixture f;
    f.config.mode = c.mode;
    f.config.follower = c.follower;
    f.config.coordination = c.coordination;
    const BlobReport report = f.configure(testing::golden_blob());
    const std::string field = report.field;
    if (c.refusal == nullptr) {
      EXPECT_EQ(report.status, Status::Ok) << field;
      EXPECT_EQ(f.controller->start(f.input), Status::Ok);
    } else {
      EXPECT_EQ(report.status, Status::InvalidArgument);
      EXPECT_NE(field.find(c.refusal), std::string::npos) << field;
      EXPECT_EQ(f.controller->start(f.input), Status::InvalidArgument);
    }
  }
  EXPECT_STREQ(coordination_name(CuriControllerFixture().controller->model()), "none");
  CuriControllerFixture f;  // as fitted
  ASSERT_EQ(f.configure(testing::golden_blob()).status, Status::Ok);
  EXPECT_STREQ(coordination_name(f.controller->model()), "all");
}

// With the left arm's relative frame turned into a second end frame the model is `ctrl`: no arm
// observes the other, so synergistic mode without the relative-motion cost would run two
// independent arms: only Independent takes it (AsFitted: the cost does not run between two
// commanded arms).
TEST(Controller, RefusesSynergisticArmsThatWouldNotCoordinate) {
  auto blob = testing::golden_blob();
  const std::size_t left_relative =
      blob::kHeaderSize + blob::kSectionHeaderSize + 2 * blob::kFrameRecordSize;
  ASSERT_EQ(blob[left_relative], std::byte{3});  // the relative frame, the left arm's third
  blob[left_relative] = std::byte{1};
  birp::testing::fix_checksum(blob);
  CuriControllerFixture f;
  f.config.mode = ControlMode::Synergistic;
  f.config.coordination = OnlineCoordination::RelativeFrames;
  const BlobReport report = f.configure(blob);
  EXPECT_EQ(report.status, Status::InvalidArgument);
  EXPECT_NE(std::string(report.field).find("neither arm's model has a relative frame"),
            std::string::npos)
      << report.field;
  EXPECT_STREQ(coordination_name(f.controller->model()), "ctrl");
  f.config.coordination = OnlineCoordination::Independent;
  EXPECT_EQ(f.configure(blob).status, Status::Ok);
  f.config.coordination = OnlineCoordination::AsFitted;
  EXPECT_EQ(f.configure(blob).status, Status::InvalidArgument);
}

// Control-level coordination in leader-follower mode: the golden model's right arm has no
// relative frame, so as fitted only the relative-motion cost couples it to the leader. Moved by
// 5 cm, the leader moves the coupled follower the same way after 0.6 s (by 29 %, its own frames
// pulling it back); the independent follower does not move at all.
TEST(Controller, ACtrlFollowerIsCoupledToTheMeasuredLeader) {
  const auto follower_end = [](OnlineCoordination coordination, const Vec<double, 3>& shift) {
    CuriControllerFixture f;
    f.config.follower = Arm::Right;
    f.config.coordination = coordination;
    EXPECT_EQ(f.configure(testing::golden_blob()).status, Status::Ok);
    EXPECT_EQ(f.controller->coupled(Arm::Right), coordination == OnlineCoordination::AsFitted);
    EXPECT_EQ(f.controller->start(f.input), Status::Ok);
    Vec<double, 3> leader = f.task.start[index(Arm::Left)].origin.head<3>() + shift;
    CycleOutput<double, 3, 7> out;
    for (int i = 0; i < 600; ++i) {
      out = f.step(&leader);
      EXPECT_NE(out.status, CycleStatus::HoldingNonFinite);
    }
    EXPECT_EQ(out.status, CycleStatus::Tracking);
    return Vec<double, 3>(out.arm[index(Arm::Right)].commanded.head<3>());
  };
  const Vec<double, 3> shift(0.0, 0.05, 0.0);
  for (const OnlineCoordination coordination :
       {OnlineCoordination::AsFitted, OnlineCoordination::Independent}) {
    const bool coupled = coordination == OnlineCoordination::AsFitted;
    SCOPED_TRACE(coupled ? "as fitted" : "independent");
    const Vec<double, 3> moved =
        follower_end(coordination, shift) - follower_end(coordination, Vec<double, 3>::Zero());
    if (coupled) {
      EXPECT_GT(moved.dot(shift) / shift.squaredNorm(), 0.15) << moved.transpose();
      std::printf("coupled follower moved %.1f mm with the leader's 50 mm\n",
                  1e3 * moved.dot(shift) / shift.norm());
    } else {
      EXPECT_EQ(moved, (Vec<double, 3>::Zero()));
    }
  }
}

TEST_F(ControllerTest, WaitsForTheLeaderThenTracks) {
  const Vec<double, 7> start = curi_ready_posture(Arm::Left);
  for (int i = 0; i < 10; ++i) {
    const auto out = step(nullptr);
    EXPECT_EQ(out.status, CycleStatus::WaitingForLeader);
    EXPECT_EQ(out.arm[index(Arm::Left)].joint_targets,
              start);  // the ready posture is within limits
    EXPECT_FALSE(out.arm[index(Arm::Right)].active);
    EXPECT_EQ(out.phase, 0.0);
  }
  const auto out = step(&leader_start);
  EXPECT_EQ(out.status, CycleStatus::Tracking);
  EXPECT_TRUE(out.events.leader_sample_accepted);
  EXPECT_FALSE(out.events.quadratic_refreshed);  // the first window was factorised by start()
  EXPECT_GT(out.phase, 0.0);
}

// The stream stops: after the timeout the follower decelerates at the configured rate to a
// standstill and holds, with the phase frozen; when samples return, tracking resumes.
TEST_F(ControllerTest, StaleLeaderDeceleratesAndHolds) {
  Vec<double, 3> leader = leader_start;
  CycleOutput<double, 3, 7> out;
  for (int i = 0; i < 400; ++i) {
    leader.y() -= 0.0002;  // 0.2 m/s sideways
    out = step(&leader);
  }
  ASSERT_EQ(out.status, CycleStatus::Tracking);
  double speed = 0.0;
  double frozen_phase = -1.0;
  bool reached_standstill = false;
  int stale_cycles = 0;
  for (int i = 0; i < 2000; ++i) {
    out = step(nullptr);
    const double v = out.arm[0].commanded.tail<3>().norm();
    if (out.status != CycleStatus::HoldingStaleLeader) {
      EXPECT_LE(now - input.leader.received, config.stale_timeout + 1e-9);
      speed = v;
      continue;
    }
    if (frozen_phase < 0) frozen_phase = out.phase;
    EXPECT_EQ(out.phase, frozen_phase);
    ++stale_cycles;
    EXPECT_LE(v, speed + 1e-12);
    EXPECT_GE(v, speed - config.hold_deceleration * config.control_period - 1e-9);
    speed = v;
    reached_standstill = reached_standstill || v == 0.0;
  }
  EXPECT_GT(stale_cycles, 1900);
  EXPECT_TRUE(reached_standstill);
  const auto held = out;
  out = step(nullptr);
  EXPECT_EQ(out.arm[0].joint_targets, held.arm[0].joint_targets);  // holding still
  EXPECT_EQ(out.phase, held.phase);
  out = step(&leader);
  EXPECT_EQ(out.status, CycleStatus::Tracking);
  EXPECT_GT(out.phase, held.phase);
}

TEST_F(ControllerTest, NonFiniteLeaderSamplesAreRejectedAndReported) {
  for (int i = 0; i < 50; ++i)
    step(&leader_start);
  const Vec<double, 3> nan(std::numeric_limits<double>::quiet_NaN(), 0, 0);
  const auto out = step(&nan);
  EXPECT_TRUE(out.events.leader_non_finite_rejected);
  EXPECT_EQ(out.status, CycleStatus::Tracking);  // the last good sample is still fresh
  EXPECT_TRUE(out.arm[0].joint_targets.allFinite());
  CycleOutput<double, 3, 7> later;
  for (int i = 0; i < 100; ++i)
    later = step(&nan);
  EXPECT_EQ(later.status, CycleStatus::HoldingStaleLeader);
  EXPECT_TRUE(later.arm[0].joint_targets.allFinite());
}

TEST_F(ControllerTest, NonFiniteFeedbackHoldsTheLastSafeTargets) {
  CycleOutput<double, 3, 7> out;
  for (int i = 0; i < 50; ++i)
    out = step(&leader_start);
  const Vec<double, 7> last = out.arm[0].joint_targets;
  input.joints[0].position[3] = std::numeric_limits<double>::infinity();
  out = step(&leader_start);
  EXPECT_EQ(out.status, CycleStatus::HoldingNonFinite);
  EXPECT_TRUE(out.events.feedback_non_finite);
  EXPECT_EQ(out.arm[0].joint_targets, last);
  input.joints[0].position = last;
  out = step(&leader_start);
  EXPECT_EQ(out.status, CycleStatus::Tracking);
}

// A leader that jumps, and one that goes out of reach: the reactions are reported, the targets
// stay finite, within limits, and within the per-cycle step limits throughout.
TEST_F(ControllerTest, JumpsAndUnreachableLeadersStayWithinLimits) {
  CycleOutput<double, 3, 7> out = step(&leader_start);
  bool jump_reported = false;
  bool unreachable_reported = false;
  bool limited = false;
  for (int i = 0; i < 3000; ++i) {
    Vec<double, 3> leader = leader_start;
    if (i % 500 == 100) leader += Vec<double, 3>(0.3, 0.3, 0.0);  // a one-sample jump
    if (i > 1500) leader = Vec<double, 3>(3.0, -2.0, 0.5);        // far out of reach
    const Vec<double, 7> before = out.arm[0].joint_targets;
    out = step(&leader);
    jump_reported = jump_reported || out.events.leader_jump_rejected;
    unreachable_reported = unreachable_reported || out.events.ik_unreachable;
    limited = limited || out.events.joint_limited;
    ASSERT_TRUE(out.arm[0].joint_targets.allFinite()) << i;
    EXPECT_TRUE(within_limits(chains[0], out.arm[0].joint_targets));
    expect_within_step_limits(chains, config, before, out.arm[0].joint_targets);
  }
  EXPECT_TRUE(jump_reported);
  EXPECT_TRUE(unreachable_reported || limited);
}

// The quadratic part is recomputed once per phase-grid step, not every cycle.
TEST_F(ControllerTest, RefreshesTheQuadraticPartOncePerGridStep) {
  const double duration = controller->model().timing.duration;
  const double grid = controller->model().timing.time_step;
  const int cycles = static_cast<int>(duration / config.control_period);
  int refreshes = 0;
  for (int i = 0; i < cycles; ++i)
    refreshes += step(&leader_start).events.quadratic_refreshed ? 1 : 0;
  const int grid_steps = static_cast<int>(std::lround(duration / grid));
  EXPECT_NEAR(refreshes, grid_steps, 2);
  EXPECT_LT(refreshes * 20, cycles);
}

TEST(ControllerModes, SynergisticCommandsBothArms) {
  CuriControllerFixture f;
  f.config.mode = ControlMode::Synergistic;
  f.config.coordination = OnlineCoordination::RelativeFrames;
  ASSERT_EQ(f.configure(testing::golden_blob()).status, Status::Ok);
  ASSERT_EQ(f.controller->start(f.input), Status::Ok);
  CycleOutput<double, 3, 7> out;
  for (int i = 0; i < 500; ++i)
    out = f.step(nullptr);
  EXPECT_EQ(out.status, CycleStatus::Tracking);
  EXPECT_TRUE(out.arm[0].active);
  EXPECT_TRUE(out.arm[1].active);
  EXPECT_NE(out.arm[0].joint_targets, curi_ready_posture(Arm::Left));
  EXPECT_NE(out.arm[1].joint_targets, curi_ready_posture(Arm::Right));
}

// Tracking mode follows a reachable straight-line motion: the hand ends at its end.
TEST(ControllerModes, TrackingFollowsAPreGeneratedMotion) {
  CuriControllerFixture f;
  f.config.mode = ControlMode::Tracking;
  std::array<std::vector<Vec<double, 6>>, 2> motions;
  for (const Arm a : {Arm::Left, Arm::Right}) {
    const Vec<double, 3> from = f.task.start[index(a)].origin.head<3>();
    const Vec<double, 3> to = from + Vec<double, 3>(-0.15, 0.0, 0.1);
    for (int i = 0; i <= 100; ++i) {
      Vec<double, 6> x;
      x << from + (to - from) * (i / 100.0), (to - from) / 2.0;
      motions[index(a)].push_back(x);
    }
  }
  ASSERT_EQ(
      f.controller->configure_tracking({motions[0], motions[1]}, 0.02, 1e-2, f.config, f.chains),
      Status::Ok);
  ASSERT_EQ(f.controller->start(f.input), Status::Ok);
  CycleOutput<double, 3, 7> out;
  for (int i = 0; i < 3000; ++i)
    out = f.step(nullptr);
  for (const Arm a : {Arm::Left, Arm::Right}) {
    RigidTransform<double> hand;
    ASSERT_EQ(forward_kinematics(f.chains[index(a)], out.arm[index(a)].joint_targets, hand),
              Status::Ok);
    EXPECT_LT((hand.translation - motions[index(a)].back().head<3>()).norm(), 2e-3);
  }
  EXPECT_EQ(out.status, CycleStatus::Finished);
}

}  // namespace
}  // namespace birp::runtime
