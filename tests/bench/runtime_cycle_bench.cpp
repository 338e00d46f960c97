#include <chrono>
#include <memory>
#include <runtime/curi_controller.hpp>
#include <vector>

#include <benchmark/benchmark.h>

#include "allocation_counter.hpp"
#include "file_bytes.hpp"

namespace birp::runtime {
namespace {

// One controller cycle of the CURI default instantiation (K <= 8, P <= 4, double), with the
// golden model (left arm: 2 components, 3 frames; right arm: 3 components, 2 frames), horizon N
// from the argument. "Full" recomputes the Riccati quadratic part every cycle (the worst case,
// and what rotating frames would need); "Cached" is the normal cycle, where it is recomputed
// in slices in the background and swapped in when the phase crosses a grid step, so every cycle
// costs about the same. "Coupled" runs the model's relative-motion cost too (as fitted: the
// follower coupled to the leader); the others leave it out.
void RuntimeCycle(benchmark::State& state, ControlMode mode, bool full, bool coupled) {
  auto controller = std::make_unique<CuriController>();
  CuriChains chains;
  if (!is_ok(make_curi_chains({}, chains))) state.SkipWithError("chains");
  auto config = curi_default_config();
  config.mode = mode;
  config.follower = Arm::Left;
  config.coordination = coupled ? OnlineCoordination::AsFitted : OnlineCoordination::RelativeFrames;
  config.horizon = static_cast<std::size_t>(state.range(0));
  config.refactorize_every_cycle = full;
  TaskParameters<double, 3> task;
  CycleInput<double, 7> input;
  for (const Arm a : {Arm::Left, Arm::Right}) {
    RigidTransform<double> pose;
    (void)forward_kinematics(chains[index(a)], curi_ready_posture(a), pose);
    task.start[index(a)] = TaskFrame<double, 3>::at(pose.translation);
    task.end[index(a)] = TaskFrame<double, 3>::at(pose.translation + Vec<double, 3>(-0.1, 0, 0.1));
    input.joints[index(a)] = {true, curi_ready_posture(a)};
  }
  task.objects[1] = TaskFrame<double, 3>::at({0.7, 0.0, 1.0});
  task.object_count = 2;
  const auto blob = birp::testing::golden_model_blob();
  if (!is_ok(controller->configure(blob, task, config, chains).status) ||
      !is_ok(controller->start(input))) {
    state.SkipWithError("configure/start failed");
    return;
  }
  const Vec<double, 3> leader = task.start[index(Arm::Right)].origin.head<3>();
  double now = 0;
  std::uint32_t sequence = 0;
  const birp::testing::AllocationScope allocations;
  for (auto _ : state) {
    now += config.control_period;
    input.now = now;
    input.leader = {true, ++sequence, now, now,
                    leader + Vec<double, 3>(0.05 * std::sin(now), 0, 0)};
    benchmark::DoNotOptimize(controller->cycle(input));
    if (now > 0.9 * controller->model().timing.duration) {  // stay inside the task
      state.PauseTiming();
      (void)controller->start(input);
      now = 0;
      state.ResumeTiming();
    }
  }
  state.counters["allocs"] = static_cast<double>(allocations.allocations());
}

void args(benchmark::internal::Benchmark* b) {
  b->Arg(25)->Arg(50)->Arg(100);
}

BENCHMARK_CAPTURE(RuntimeCycle, LeaderFollowerCached, ControlMode::LeaderFollower, false, false)
    ->Apply(args);
BENCHMARK_CAPTURE(RuntimeCycle, LeaderFollowerFull, ControlMode::LeaderFollower, true, false)
    ->Apply(args);
BENCHMARK_CAPTURE(RuntimeCycle, SynergisticCached, ControlMode::Synergistic, false, false)
    ->Apply(args);
BENCHMARK_CAPTURE(RuntimeCycle, SynergisticFull, ControlMode::Synergistic, true, false)
    ->Apply(args);
BENCHMARK_CAPTURE(RuntimeCycle, LeaderFollowerCoupledCached, ControlMode::LeaderFollower, false,
                  true)
    ->Apply(args);
BENCHMARK_CAPTURE(RuntimeCycle, LeaderFollowerCoupledFull, ControlMode::LeaderFollower, true, true)
    ->Apply(args);

}  // namespace
}  // namespace birp::runtime
