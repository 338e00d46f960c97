#include <benchmark/benchmark.h>

#include <birp/curi_arms.hpp>
#include <birp/inverse_kinematics.hpp>

#include "allocation_counter.hpp"

namespace birp {
namespace {

// One cycle's IK on CURI's left arm: from the previous cycle's answer to the pose 0.02 rad per
// joint away, position and orientation (the same case the Cortex-M footprint image times).
void InverseKinematicsNextCycle(benchmark::State& state) {
  SerialChain<double, curi::kArmJoints> arm;
  if (!is_ok(curi::make_arm_chain<double>(curi::Side::Left, {}, curi::ArmMount::V2,
                                          curi::Tool::HandTcp, arm))) {
    state.SkipWithError("chain");
  }
  Vec<double, curi::kArmJoints> previous;
  previous << 0.1, -0.6, 0.2, -2.0, 0.1, 1.6, 0.7;
  RigidTransform<double> pose;
  const Vec<double, curi::kArmJoints> moved = previous.array() + 0.02;
  if (!is_ok(forward_kinematics(arm, moved, pose))) state.SkipWithError("forward kinematics");
  const IkTarget<double> target{pose.translation, pose.rotation, true};
  const IkOptions<double, curi::kArmJoints> options;
  IkResult<double, curi::kArmJoints> result;
  const testing::AllocationScope allocations;
  for (auto _ : state) {
    benchmark::DoNotOptimize(solve_ik(arm, target, previous, options, result));
    benchmark::ClobberMemory();
  }
  state.counters["allocs"] = static_cast<double>(allocations.allocations());
  state.counters["iterations"] = result.iterations;
}

BENCHMARK(InverseKinematicsNextCycle);

}  // namespace
}  // namespace birp
