// The robot loop over an in-memory bus: the simulated CURI arm's drives, a leader streaming
// poses, and the controller on the golden model, cycled in lock step (robot_loop_rig.hpp).
#include <drivers/leader_pose.hpp>
#include <memory>
#include <runtime/robot_loop.hpp>
#include <runtime/run_outcome.hpp>

#include "../../support/allocation_counter.hpp"
#include "robot_loop_rig.hpp"

namespace birp::runtime {
namespace {

using drivers::ArmPhase;
using testing::g_now;
using testing::LoopRig;

TEST(RobotLoop, BringsUpControlsAndShutsDownWithoutAllocatingInTheCycle) {
  auto rig = std::make_unique<LoopRig>();
  ASSERT_EQ(rig->loop.start(rig->setup(), g_now), drivers::Status::Ok);
  ASSERT_TRUE(rig->run_until(LoopState::Controlling, 2000, false))
      << to_string(rig->loop.arm(Arm::Left).phase());
  constexpr int kCycles = 5000;
  const birp::testing::AllocationScope scope;
  for (int k = 0; k < kCycles; ++k)
    rig->cycle(true);
  EXPECT_EQ(scope.allocations(), 0U);
  ASSERT_EQ(rig->loop.state(), LoopState::Controlling) << to_string(rig->loop.failure());
  const LoopStatistics& st = rig->loop.statistics();
  EXPECT_EQ(st.samples(), static_cast<std::uint64_t>(kCycles));
  EXPECT_GT(st.count(CycleStatus::Tracking) + st.count(CycleStatus::Finished), kCycles / 2U);
  EXPECT_GT(rig->loop.leader().counters().poses, kCycles / 10U);
  // The drives followed: the last targets sent are where the joints are, to the per-cycle step.
  const ArmRecord& last = rig->log[rig->loop.logged() - 1].arm[index(Arm::Left)];
  for (std::size_t j = 0; j < 7; ++j)
    EXPECT_NEAR(last.measured[j], last.targets[j], 0.01) << "joint " << j + 1;
  rig->loop.request_shutdown();
  ASSERT_TRUE(rig->run_until(LoopState::Done, 500, true));
  EXPECT_EQ(rig->loop.failure(), LoopFailure::None);
  EXPECT_EQ(rig->loop.arm(Arm::Left).phase(), ArmPhase::Off);
  EXPECT_EQ(rig->loop.logged(), rig->loop.cycles());
}

TEST(RobotLoop, ADriveFaultIsReportedAndTheArmLeftInOrder) {
  drivers::SimulatedArmConfig sim = LoopRig::arm_at_ready();
  sim.faults[3] = {drivers::InjectedFault::Emergency, 300};
  auto rig = std::make_unique<LoopRig>(sim);
  ASSERT_EQ(rig->loop.start(rig->setup(), g_now), drivers::Status::Ok);
  ASSERT_TRUE(rig->run_until(LoopState::Done, 5000, true)) << to_string(rig->loop.state());
  EXPECT_EQ(rig->loop.failure(), LoopFailure::DriveFault);
  EXPECT_EQ(rig->loop.arm(Arm::Left).fault().joint, 3);
  EXPECT_EQ(rig->loop.arm(Arm::Left).phase(), ArmPhase::Off);
  EXPECT_GT(rig->loop.statistics().samples(), 0U);  // it was controlling when the drive failed
  const RunAssessment failed = assess_run(rig->loop, StopCause::None);
  EXPECT_EQ(failed.outcome, RunOutcome::Failed);
  EXPECT_STREQ(failed.reason, to_string(LoopFailure::DriveFault));
}

TEST(RobotLoop, TheLogStopsAtItsCapacityAndCountsTheRest) {
  auto rig = std::make_unique<LoopRig>();
  LoopSetup setup = rig->setup();
  setup.log = std::span(rig->log).first(10);
  ASSERT_EQ(rig->loop.start(setup, g_now), drivers::Status::Ok);
  for (int k = 0; k < 25; ++k)
    rig->cycle(false);
  EXPECT_EQ(rig->loop.logged(), 10U);
  EXPECT_EQ(rig->loop.unlogged(), 15U);
}

TEST(RobotLoop, RefusesALeaderBaseThatIsNotAFourIdentifierBlock) {
  auto rig = std::make_unique<LoopRig>();
  EXPECT_EQ(rig->loop.start(rig->setup(0x681), g_now), drivers::Status::InvalidArgument);
  EXPECT_EQ(rig->loop.state(), LoopState::Done);
}

// Success is a finished motion, whatever stopped the run; without one the outcome says why.
TEST(RobotLoop, ARunWithoutItsLeaderIsNotFinished) {
  auto rig = std::make_unique<LoopRig>();
  ASSERT_TRUE(rig->start_controlling());
  for (int k = 0; k < 100; ++k)
    rig->cycle(false);
  rig->loop.request_shutdown();
  ASSERT_TRUE(rig->run_until(LoopState::Done, 500, false));
  EXPECT_EQ(rig->loop.statistics().last_status(), CycleStatus::WaitingForLeader);
  const RunAssessment silent = assess_run(rig->loop, StopCause::Duration);
  EXPECT_EQ(silent.outcome, RunOutcome::NotFinished);
  EXPECT_STREQ(silent.reason, "no pose ever arrived from the leader");
  // Stopped before the controller ever ran: the bring-up, not the leader, is what it says.
  auto early = std::make_unique<LoopRig>();
  ASSERT_EQ(early->loop.start(early->setup(), g_now), drivers::Status::Ok);
  early->cycle(false);
  EXPECT_STREQ(assess_run(early->loop, StopCause::Signal).reason,
               "a signal stopped it before the arm was under control");
}

TEST(RobotLoop, ARunEndingOnAStaleLeaderOrStoppedEarlyIsNotFinishedAFinishedOneIs) {
  auto rig = std::make_unique<LoopRig>();
  ASSERT_TRUE(rig->start_controlling());
  for (int k = 0; k < 100; ++k)
    rig->cycle(true);
  ASSERT_EQ(rig->loop.statistics().last_status(), CycleStatus::Tracking);
  EXPECT_STREQ(assess_run(rig->loop, StopCause::Signal).reason,
               "a signal stopped it before the motion was finished");
  EXPECT_STREQ(assess_run(rig->loop, StopCause::Duration).reason,
               "the duration ended before the motion was finished");
  for (int k = 0; k < 50; ++k)  // 200 ms of silence, four times the stale timeout
    rig->cycle(false);
  ASSERT_EQ(rig->loop.statistics().last_status(), CycleStatus::HoldingStaleLeader);
  const RunAssessment stale = assess_run(rig->loop, StopCause::Duration);
  EXPECT_EQ(stale.outcome, RunOutcome::NotFinished);
  EXPECT_STREQ(stale.reason, "it ended holding: the leader's stream had gone stale");
  // The leader back, still, until the motion is finished (the follower settles at its end);
  // its later silence no longer matters.
  rig->leader_moves = false;
  for (int k = 0; k < 20'000 && rig->loop.statistics().count(CycleStatus::Finished) == 0; ++k)
    rig->cycle(true);
  ASSERT_GT(rig->loop.statistics().count(CycleStatus::Finished), 0U);
  for (int k = 0; k < 50; ++k)
    rig->cycle(false);
  EXPECT_EQ(assess_run(rig->loop, StopCause::Signal).outcome, RunOutcome::Finished);
  EXPECT_EQ(assess_run(rig->loop, StopCause::BringUpTimeout).outcome, RunOutcome::Failed);
}

TEST(LoopStatistics, MedianAndMaximumOfComputeTimes) {
  auto st = std::make_unique<LoopStatistics>();
  EXPECT_EQ(st->median_ns(), 0U);
  for (const std::uint64_t ns : {1'500U, 2'500U, 9'000U, 2'200U, 50'000'000U})
    st->add_compute(ns);
  EXPECT_EQ(st->median_ns(), 3'000U);  // 2.5 us, in the bin [2, 3) us
  EXPECT_EQ(st->max_ns(), 50'000'000U);
  EXPECT_EQ(st->samples(), 5U);
}

}  // namespace
}  // namespace birp::runtime
