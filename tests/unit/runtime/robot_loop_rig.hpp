#pragma once

// The robot loop over an in-memory bus: the simulated CURI arm's drives, a leader streaming
// poses, and the controller on the golden model, cycled in lock step. Shared by the robot loop's
// tests (robot_loop_test.cpp) and its soak (robot_loop_soak_test.cpp).
#include <array>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <drivers/arm_config.hpp>
#include <drivers/can_frame.hpp>
#include <drivers/leader_pose.hpp>
#include <drivers/simulated_arm.hpp>
#include <runtime/cycle_record.hpp>
#include <runtime/robot_loop.hpp>
#include <vector>

#include <gtest/gtest.h>

#include "../../support/curi_simulated_arm.hpp"
#include "../../support/memory_can_bus.hpp"
#include "controller_fixture.hpp"

namespace birp::runtime::testing {

// The rigs' clock (ns): every rig of a test binary runs on it, and it only moves forward.
inline std::int64_t g_now = 1'000'000'000;
inline std::int64_t test_clock() {
  return g_now;
}

struct LoopRig {
  explicit LoopRig(const drivers::SimulatedArmConfig& sim_config = arm_at_ready())
      : LoopRig(sim_config, test_clock) {}

  // `loop_clock` times the loop's whole cycle (CycleRecord::loop_ns); the cycles themselves run
  // on g_now whatever it is.
  LoopRig(const drivers::SimulatedArmConfig& sim_config, RobotLoop::Clock loop_clock)
      : loop{*fixture.controller, arm_bus, leader_bus, loop_clock} {
    fixture.config.control_period = 0.004;  // CURI's 250 Hz: what a 1 Mbit/s bus carries
    EXPECT_EQ(fixture.configure(fixture_blob()).status, Status::Ok);
    EXPECT_EQ(sim.power_on(sim_config, g_now), drivers::Status::Ok);
    config.cycle_period_ns = 4'000'000;
  }

  static std::vector<std::byte> fixture_blob() { return golden_blob(); }

  // The left arm (the fixture's follower) starting at the ready posture, inside its limits.
  static drivers::SimulatedArmConfig arm_at_ready() {
    drivers::SimulatedArmConfig sim = birp::testing::curi_simulated_arm();
    const Vec<double, 7> ready = curi_ready_posture(Arm::Left);
    for (std::size_t j = 0; j < 7; ++j)
      sim.joints[j].initial_position = ready(static_cast<Eigen::Index>(j));
    return sim;
  }

  // The leader's pose, a slow circle in front of the robot (stopped where it is once
  // leader_moves is false), three classic frames.
  void send_leader_pose() {
    drivers::LeaderPoseMessage message;
    if (leader_moves) leader_time = 1e-9 * static_cast<double>(g_now);
    const double t = leader_time;
    message.pose.position = {0.6 + 0.05 * std::cos(t), 0.05 * std::sin(t), 1.0};
    message.sequence = sequence++;
    message.timestamp_us = static_cast<std::uint64_t>(g_now / 1000);
    std::array<drivers::CanFrame, 3> frames{};
    ASSERT_EQ(drivers::encode_leader_pose(message, drivers::kLeaderPoseDefaultBaseId, frames),
              drivers::Status::Ok);
    for (const drivers::CanFrame& frame : frames)
      ASSERT_EQ(leader_sender.send(frame), drivers::Status::Ok);
  }

  // One period: the loop's cycle, then the drives answer what it sent.
  void cycle(bool with_leader) {
    advance();
    if (with_leader && (g_now / config.cycle_period_ns) % 5 == 0) send_leader_pose();
    run_cycle();
  }

  // cycle() in two halves, for a test that sends its own leader frames in between: the clock
  // one period on, then the loop's cycle at g_now and the drives' answers. `on_drive_frame` sees
  // every frame the drives receive (the master's RPDOs and SYNC, the leader's frames) before they
  // do.
  void advance() { g_now += config.cycle_period_ns; }
  template <typename OnDriveFrame>
  void run_cycle(OnDriveFrame&& on_drive_frame) {
    loop.cycle(g_now);
    drivers::CanFrame frame;
    while (is_ok(sim_bus.receive(frame, 0))) {
      on_drive_frame(frame);
      sim.on_frame(frame, g_now);
    }
    sim.poll(g_now);
  }
  void run_cycle() {
    run_cycle([](const drivers::CanFrame&) {});
  }

  // Started on the default leader set and brought up until it controls (no leader yet).
  [[nodiscard]] bool start_controlling() {
    return is_ok(loop.start(setup(), g_now)) && run_until(LoopState::Controlling, 2000, false);
  }

  // The fixture's follower (the left arm) on the default leader set, logged.
  [[nodiscard]] LoopSetup setup(std::uint32_t leader_base_id = drivers::kLeaderPoseDefaultBaseId) {
    LoopSetup s;
    s.arm[index(Arm::Left)] = config;
    s.leader_base_id = leader_base_id;
    s.log = log;
    return s;
  }

  bool run_until(LoopState state, int max_cycles, bool with_leader) {
    for (int i = 0; i < max_cycles && loop.state() != state; ++i)
      cycle(with_leader);
    return loop.state() == state;
  }

  CuriControllerFixture fixture;
  birp::testing::MemoryCanBus::Network network;
  birp::testing::MemoryCanBus arm_bus{network};
  birp::testing::MemoryCanBus leader_bus{network};
  birp::testing::MemoryCanBus sim_bus{network};
  birp::testing::MemoryCanBus leader_sender{network};
  drivers::SimulatedArm sim{sim_bus};
  drivers::ArmConfig config = drivers::curi_arm_config();
  RobotLoop loop;
  std::vector<CycleRecord> log = std::vector<CycleRecord>(20'000);
  std::uint32_t sequence = 0;
  bool leader_moves = true;
  double leader_time = 0.0;
};

}  // namespace birp::runtime::testing
