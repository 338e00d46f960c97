#include <gtest/gtest.h>

#include "../../support/allocation_counter.hpp"
#include "controller_fixture.hpp"

namespace birp::runtime {
namespace {

using birp::testing::AllocationScope;

// 100 000 cycles (100 s at 1 kHz) with a moving leader, jumps, NaN samples and stale periods,
// so that every branch of the cycle runs: not one heap allocation.
void run_without_allocating(ControlMode mode) {
  testing::CuriControllerFixture f;
  f.config.mode = mode;
  f.config.horizon = 50;
  ASSERT_EQ(f.configure(testing::golden_blob()).status, Status::Ok);
  ASSERT_EQ(f.controller->start(f.input), Status::Ok);
  const Vec<double, 3> base = f.task.start[index(Arm::Right)].origin.head<3>();
  const Vec<double, 3> nan(std::numeric_limits<double>::quiet_NaN(), 0, 0);
  std::size_t refreshed = 0;
  std::size_t held = 0;
  const AllocationScope scope;
  for (int i = 0; i < 100000; ++i) {
    const double t = 0.001 * i;
    Vec<double, 3> leader = base + Vec<double, 3>(0.05 * std::sin(t), 0.05 * std::cos(t), 0.0);
    const Vec<double, 3>* sample = &leader;
    if (i % 7919 == 0) leader.x() += 0.5;     // jumps
    if (i % 10007 == 0) sample = &nan;        // garbage
    if (i % 20000 > 19800) sample = nullptr;  // stale stretches
    const auto out = f.step(sample);
    refreshed += out.events.quadratic_refreshed ? 1 : 0;
    held += out.status == CycleStatus::HoldingStaleLeader ? 1 : 0;
  }
  EXPECT_EQ(scope.allocations(), 0U);
  EXPECT_GT(refreshed, 10U);
  if (mode == ControlMode::LeaderFollower) {
    EXPECT_GT(held, 100U);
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
