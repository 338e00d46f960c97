#pragma once

#include <cstdint>
#include <drivers/arm_master.hpp>
#include <drivers/simulated_arm.hpp>

#include "../../support/curi_simulated_arm.hpp"
#include "../../support/memory_can_bus.hpp"

namespace birp::testing {

// The master and the simulated arm on one in-memory bus, advanced in lock step: each cycle the
// master steps, then the drives handle everything it sent (so feedback is there next cycle).
struct ArmRig {
  explicit ArmRig(const drivers::SimulatedArmConfig& sim_config = curi_simulated_arm()) {
    const drivers::Status s = sim.power_on(sim_config, now);
    EXPECT_EQ(s, drivers::Status::Ok);
    drivers::CanFrame boot_up;
    while (is_ok(master_bus.receive(boot_up, 0))) {  // the power-on boot-ups are old news
    }
  }

  void pump() {
    drivers::CanFrame frame;
    while (is_ok(sim_bus.receive(frame, 0)))
      sim.on_frame(frame, now);
    sim.poll(now);
  }

  drivers::Status cycle() {
    now += config.cycle_period_ns;
    const drivers::Status s = master.step(now);
    pump();
    return s;
  }

  // Cycles until the master is in phase (true) or max_cycles passed (false).
  bool run_until(drivers::ArmPhase phase, int max_cycles) {
    for (int i = 0; i < max_cycles; ++i) {
      if (master.phase() == phase) return true;
      (void)cycle();
    }
    return master.phase() == phase;
  }

  bool bring_up_and_enable() {
    if (!is_ok(master.start(config, now))) return false;
    pump();
    if (!run_until(drivers::ArmPhase::Ready, 500)) return false;
    return is_ok(master.enable()) && run_until(drivers::ArmPhase::OperationEnabled, 50);
  }

  MemoryCanBus::Network network;
  MemoryCanBus master_bus{network};
  MemoryCanBus sim_bus{network};
  drivers::ArmMaster master{master_bus};
  drivers::SimulatedArm sim{sim_bus};
  drivers::ArmConfig config = drivers::curi_arm_config();
  std::int64_t now = 1'000'000'000;
};

}  // namespace birp::testing
