#include <gtest/gtest.h>

#include "../../support/allocation_counter.hpp"
#include "controller_fixture.hpp"

namespace birp::runtime {
namespace {

using birp::testing::AllocationScope;

// 30 000 cycles (30 s at 1 kHz) with a moving leader, jumps, NaN samples and a stale stretch:
// not one heap allocation, and the counts show that those branches ran. A follower runs the
// model's relative-motion cost too (as fitted; without it a cycle runs a subset of the same
// code); a synergistic pair runs the relative frames.
void run_without_allocating(ControlMode mode) {
  testing::CuriControllerFixture f;
  f.config.mode = mode;
  f.config.horizon = 50;
  if (mode == ControlMode::Synergistic) f.config.coordination = OnlineCoordination::RelativeFrames;
  ASSERT_EQ(f.configure(testing::golden_blob()).status, Status::Ok);
  ASSERT_EQ(f.controller->coupled(Arm::Left), mode == ControlMode::LeaderFollower);
  ASSERT_EQ(f.controller->start(f.input), Status::Ok);
  const Vec<double, 3> base = f.task.start[index(Arm::Right)].origin.head<3>();
  const Vec<double, 3> nan(std::numeric_limits<double>::quiet_NaN(), 0, 0);
  std::size_t refreshed = 0;
  std::size_t held = 0;
  std::size_t jumps_rejected = 0;
  std::size_t non_finite_rejected = 0;
  const AllocationScope scope;
  for (int i = 1; i <= 30000; ++i) {
    const double t = 0.001 * i;
    Vec<double, 3> leader = base + Vec<double, 3>(0.05 * std::sin(t), 0.05 * std::cos(t), 0.0);
    const Vec<double, 3>* sample = &leader;
    if (i % 7919 == 0) leader.x() += 0.5;     // jumps
    if (i % 10007 == 0) sample = &nan;        // garbage
    if (i % 20000 > 19800) sample = nullptr;  // a stale stretch
    const auto out = f.step(sample);
    refreshed += out.events.quadratic_refreshed ? 1 : 0;
    held += out.status == CycleStatus::HoldingStaleLeader ? 1 : 0;
    jumps_rejected += out.events.leader_jump_rejected ? 1 : 0;
    non_finite_rejected += out.events.leader_non_finite_rejected ? 1 : 0;
  }
  EXPECT_EQ(scope.allocations(), 0U);
  EXPECT_GT(refreshed, 10U);
  if (mode == ControlMode::LeaderFollower) {  // synergistic motions do not read the leader
    EXPECT_GT(held, 100U);
    EXPECT_GT(jumps_rejected, 0U);
    EXPECT_GT(non_finite_rejected, 0U);
  }
}

TEST(ControllerAllocation, LeaderFollowerCyclesNeverAllocate) {
  run_without_allocating(ControlMode::LeaderFollower);
}

TEST(ControllerAllocation, SynergisticCyclesNeverAllocate) {
  run_without_allocating(ControlMode::Synergistic);
}

}  // namespace
}  // namespace birp::runtime
