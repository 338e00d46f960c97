#pragma once

// What the footprint images run: the runtime's Controller<S, K, P, N, 7> configured from the
// golden model blob compiled in, started, and run in leader-follower and synergistic mode with a
// synthetic leader. Every call is counted with InstructionCounter: the cycles where the cached
// Riccati quadratic part serves, those where the next window is swapped in, and the worst case
// that refactorises every cycle. run_all returns 0 only if every cycle tracked and some window
// refreshed in every run.

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <runtime/controller.hpp>
#include <runtime/curi_controller.hpp>
#include <span>

#include "console.hpp"
#include "golden_model_blob.hpp"
#include "instruction_counter.hpp"

namespace birp::mcu {

inline constexpr int kJoints = curi::kArmJoints;

template <typename S, int K, int P, int N>
using ImageController = runtime::Controller<S, K, P, N, kJoints>;

// Controllers are large: static storage, as the robot holds them.
template <typename S, int K, int P, int N>
inline ImageController<S, K, P, N> g_controller;

// What the robot tells the controller besides the blob: CURI's arms (as make_curi_chains builds
// them, in this scalar), the ready postures, frames in front of the robot (as the host's
// controller tests and benchmark have them).
template <typename S, int K, int P, int N>
struct Setup {
  using Controller = ImageController<S, K, P, N>;
  typename Controller::Chains chains;
  typename Controller::Config config;
  TaskParameters<S, 3> task;
  runtime::CycleInput<S, kJoints> input;

  [[nodiscard]] Status make() {
    const runtime::CuriArmSetup arms;
    for (const Arm a : {Arm::Left, Arm::Right}) {
      const curi::Side side = a == Arm::Left ? curi::Side::Left : curi::Side::Right;
      if (const Status s =
              curi::make_arm_chain<S>(side, arms.torso, arms.mount, arms.tool, chains[index(a)]);
          !is_ok(s)) {
        return s;
      }
      const Vec<S, kJoints> ready = runtime::curi_ready_posture(a).cast<S>();
      config.rest_posture[index(a)] = ready;
      RigidTransform<S> pose;
      if (const Status s = forward_kinematics(chains[index(a)], ready, pose); !is_ok(s)) return s;
      task.start[index(a)] = TaskFrame<S, 3>::at(pose.translation);
      task.end[index(a)] = TaskFrame<S, 3>::at(pose.translation + Vec<S, 3>(S(-0.1), 0, S(0.1)));
      input.joints[index(a)] = {true, ready};
    }
    task.objects[1] = TaskFrame<S, 3>::at(Vec<S, 3>(S(0.7), 0, S(1.0)));
    task.object_count = 2;
    return Status::Ok;
  }
};

template <typename S, int K, int P, int N>
inline Setup<S, K, P, N> g_setup;

struct Counts {
  std::uint64_t cycles = 0;
  std::uint64_t total = 0;
  std::uint64_t most = 0;

  void add(std::uint64_t instructions) {
    ++cycles;
    total += instructions;
    most = std::max(most, instructions);
  }
  void print_line(const char* what) const {
    print("    ");
    print(what);
    print(": ");
    print_count(cycles);
    print(" cycles, mean ");
    print_count(cycles > 0 ? total / cycles : 0);
    print(", max ");
    print_count(most);
    print("\n");
  }
};

struct Run {
  const char* name;
  runtime::ControlMode mode;
  std::size_t horizon;
  bool refactorize_every_cycle;
  int cycles;
};

// 200 cycles cross five phase-grid steps of the golden model (0.04 s, 40 cycles at 1 kHz).
inline constexpr std::array kDefaultRuns{
    Run{"leader-follower", runtime::ControlMode::LeaderFollower, 50, false, 200},
    Run{"leader-follower, refactorised every cycle", runtime::ControlMode::LeaderFollower, 50, true,
        20},
    Run{"synergistic", runtime::ControlMode::Synergistic, 50, false, 200},
    Run{"synergistic, refactorised every cycle", runtime::ControlMode::Synergistic, 50, true, 20},
};

inline void print_call(const char* what, const InstructionCounter& counter) {
  print("    ");
  print(what);
  print(": ");
  print_count(counter.qemu_instructions());
  print("\n");
}

template <typename S, int K, int P, int N>
[[nodiscard]] bool run(const Run& r) {
  using Controller = ImageController<S, K, P, N>;
  Controller& controller = g_controller<S, K, P, N>;
  const Setup<S, K, P, N>& setup = g_setup<S, K, P, N>;
  print("  ");
  print(r.name);
  print(", horizon ");
  print_count(r.horizon);
  print(":\n");
  typename Controller::Config config = setup.config;
  config.mode = r.mode;
  config.follower = Arm::Left;
  config.coordination = runtime::OnlineCoordination::RelativeFrames;  // no relative-motion cost
  config.horizon = r.horizon;
  config.refactorize_every_cycle = r.refactorize_every_cycle;
  runtime::CycleInput<S, kJoints> input = setup.input;

  InstructionCounter counter;
  const BlobReport report =
      controller.configure(kGoldenModelBlob, setup.task, config, setup.chains);
  print_call("configure (validates the blob, binds the models)", counter);
  if (!is_ok(report.status)) {
    print("    configure failed: ");
    print(to_string(report.status));
    print("\n");
    return false;
  }
  counter.restart();
  const Status started = controller.start(input);
  print_call("start (factorises the first window)", counter);
  if (!is_ok(started)) {
    print("    start failed\n");
    return false;
  }

  // The leader (the right arm) circles slowly around its start, a fresh sample every cycle.
  const Vec<S, 3> centre = setup.task.start[index(Arm::Right)].origin.template head<3>();
  Counts cached;
  Counts refreshed;
  bool tracking = true;
  for (int i = 1; i <= r.cycles; ++i) {
    const S now = static_cast<S>(i) * config.control_period;
    input.now = now;
    input.leader = {true, static_cast<std::uint32_t>(i), now, now,
                    centre + S(0.05) * Vec<S, 3>(std::sin(now), std::cos(now) - S(1), 0)};
    counter.restart();
    const runtime::CycleOutput<S, 3, kJoints> out = controller.cycle(input);
    const std::uint64_t instructions = counter.qemu_instructions();
    (out.events.quadratic_refreshed ? refreshed : cached).add(instructions);
    if (out.status != runtime::CycleStatus::Tracking) {
      print("    cycle ");
      print_count(static_cast<std::uint64_t>(i));
      print(": ");
      print(to_string(out.status));
      print("  <-- FAILED\n");
      tracking = false;
    }
  }
  cached.print_line("cycles on the cached quadratic part");
  refreshed.print_line("cycles where the window refreshes");
  return tracking && refreshed.cycles > 0;
}

// Prints what runs (the configuration's name, its capacities and size), then every run's counts.
template <typename S, int K, int P, int N>
[[nodiscard]] int run_all(const char* configuration, std::span<const Run> runs) {
  print(configuration);
  print(sizeof(S) == sizeof(double) ? " in double" : " in float");
  print(" (Controller<K = ");
  print_count(K);
  print(", P = ");
  print_count(P);
  print(", N = ");
  print_count(N);
  print(", 7 joints>, ");
  print_count(sizeof(ImageController<S, K, P, N>));
  print(" bytes), QEMU instructions per call:\n");
  InstructionCounter counter;
  std::uint32_t loops = 100000;
  asm volatile("1: subs %0, %0, #1\n bne 1b" : "+r"(loops) : : "cc");
  print_call("calibration, a loop of 200000 instructions", counter);
  if (!is_ok(g_setup<S, K, P, N>.make())) {
    print("  building the chains and the task failed\n");
    return 1;
  }
  bool all_ok = true;
  for (const Run& r : runs)
    all_ok = run<S, K, P, N>(r) && all_ok;
  return all_ok ? 0 : 1;
}

}  // namespace birp::mcu
