#pragma once

#include <array>
#include <cmath>
#include <drivers/arm_master.hpp>
#include <drivers/monotonic_clock.hpp>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "../support/curi_simulated_arm.hpp"
#include "child_process.hpp"
#include "simulated_arm_process.hpp"
#include "vcan_environment.hpp"

namespace birp::testing {

// birp-sim-arm as its own process on the vcan interface, our ArmMaster on another socket, the
// cycle paced by the clock as on the robot.
class ArmOnVcan : public ::testing::Test {
 protected:
  void SetUp() override {
    interface_ = vcan_interface();
    limits_ = output_path("curi_limits.csv");
    // An emulated machine shared with other work stalls for tens of milliseconds at times;
    // timing there says nothing about real time, so the watchdogs get room (3 heartbeat
    // periods still bound the heartbeat reaction the tests check).
    config_.heartbeat_period_ms = 200;
    config_.heartbeat_timeout_ms = 450;
    config_.feedback_miss_limit = 50;
    ASSERT_TRUE(write_curi_limits(limits_));
    bus_ = open_vcan();
  }

  void TearDown() override {
    if (sim_started_) {
      EXPECT_EQ(sim_.stop(), 0) << "birp-sim-arm did not exit cleanly";
    }
  }

  // Starts the simulated arm (extra options such as --fault) and waits for its boot-ups.
  void start_sim(const std::vector<std::string>& extra = {}) {
    sim_started_ = true;
    ASSERT_TRUE(start_simulated_arm(sim_, bus_, interface_, limits_, extra,
                                    output_path(test_name() + ".sim.log")));
  }

  // One paced cycle. After an overrun the schedule restarts from now instead of catching up
  // with back-to-back cycles that no drive could have answered (as a real-time loop would).
  drivers::Status cycle() {
    next_ += config_.cycle_period_ns;
    const std::int64_t now = drivers::monotonic_now_ns();
    if (next_ <= now) next_ = now + config_.cycle_period_ns;
    drivers::sleep_until_ns(next_);
    return master_.step(drivers::monotonic_now_ns());
  }

  bool run_until(drivers::ArmPhase phase, int max_cycles) {
    for (int i = 0; i < max_cycles && master_.phase() != phase; ++i)
      (void)cycle();
    return master_.phase() == phase;
  }

  void bring_up_and_enable() {
    next_ = drivers::monotonic_now_ns();
    ASSERT_EQ(master_.start(config_, next_), drivers::Status::Ok);
    ASSERT_TRUE(run_until(drivers::ArmPhase::Ready, 2000)) << describe();
    ASSERT_EQ(master_.enable(), drivers::Status::Ok);
    ASSERT_TRUE(run_until(drivers::ArmPhase::OperationEnabled, 200)) << describe();
    for (std::size_t j = 0; j < 7; ++j)
      start_[j] = master_.joint(j).position;
  }

  // Out of Faulted: reset, enable, and 200 cycles of the wave in operation.
  void reset_enable_and_stream() {
    ASSERT_EQ(master_.reset_faults(), drivers::Status::Ok);
    ASSERT_TRUE(run_until(drivers::ArmPhase::Ready, 200)) << describe();
    ASSERT_EQ(master_.enable(), drivers::Status::Ok);
    ASSERT_TRUE(run_until(drivers::ArmPhase::OperationEnabled, 200)) << describe();
    EXPECT_EQ(stream(200), 200) << describe();
  }

  // A smooth motion from where the joints were enabled, within CURI's velocity limits.
  std::array<double, 7> wave(int cycle) const {
    std::array<double, 7> q{};
    const double t = cycle * 1e-9 * static_cast<double>(config_.cycle_period_ns);
    for (std::size_t j = 0; j < 7; ++j) {
      const double phase = static_cast<double>(j);
      q[j] = start_[j] + 0.2 * (std::sin(2.0 * t + phase) - std::sin(phase));
    }
    return q;
  }

  // Streams the wave until the phase leaves OperationEnabled or `cycles` passed.
  int stream(int cycles) {
    int k = 0;
    for (; k < cycles && master_.phase() == drivers::ArmPhase::OperationEnabled; ++k) {
      EXPECT_EQ(master_.set_targets(wave(k)), drivers::Status::Ok);
      (void)cycle();
    }
    return k;
  }

  // The master's view, for failure messages. Appended piece by piece: GCC 12 -O2 misreads
  // `" " + std::to_string(...)` as an overlapping copy (-Wrestrict) in the aarch64 build.
  std::string describe() const {
    std::string text = to_string(master_.phase());
    text += ", fault ";
    text += to_string(master_.fault().kind);
    text += " at joint ";
    text += std::to_string(master_.fault().joint);
    text += ", feedback misses";
    for (std::size_t j = 0; j < 7; ++j) {
      text += ' ';
      text += std::to_string(master_.joint(j).feedback_misses);
    }
    text += ", rx overflow ";
    text += std::to_string(bus_.counters().rx_overflow);
    return text;
  }

  static std::string test_name() {
    return ::testing::UnitTest::GetInstance()->current_test_info()->name();
  }

  std::string interface_;
  std::string limits_;
  drivers::SocketCanBus bus_;
  drivers::ArmConfig config_ = drivers::curi_arm_config();
  drivers::ArmMaster master_{bus_};
  ChildProcess sim_;
  bool sim_started_ = false;
  std::int64_t next_ = 0;
  std::array<double, 7> start_{};
};

}  // namespace birp::testing
