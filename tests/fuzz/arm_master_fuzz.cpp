// Fuzz target: the arm master, during bring-up or in operation, fed any frames from the bus.
#include <drivers/arm_master.hpp>
#include <drivers/simulated_arm.hpp>

#include "../support/curi_simulated_arm.hpp"
#include "../support/memory_can_bus.hpp"
#include "frame_source.hpp"

namespace {

using namespace birp::drivers;
using birp::testing::MemoryCanBus;

// Every identifier the master listens to, plus neighbours and the broadcast ones.
constexpr std::array<std::uint32_t, 12> kIds{0x000, 0x080, 0x081, 0x084, 0x181, 0x187,
                                             0x188, 0x581, 0x585, 0x701, 0x707, 0x77F};

// Two masters frozen once: just started, and operation enabled with the simulated arm.
struct Snapshots {
  MemoryCanBus::Network network;
  MemoryCanBus master_bus{network};
  MemoryCanBus sim_bus{network};
  ArmMaster started{master_bus};
  ArmMaster operating{master_bus};
  SimulatedArm sim{sim_bus};
  std::int64_t now = 0;

  void pump() {
    CanFrame frame;
    while (is_ok(sim_bus.receive(frame, 0)))
      sim.on_frame(frame, now);
    sim.poll(now);
  }

  Snapshots() {
    const ArmConfig config = curi_arm_config();
    if (!is_ok(sim.power_on(birp::testing::curi_simulated_arm(), now))) __builtin_trap();
    if (!is_ok(started.start(config, now)) || !is_ok(operating.start(config, now))) {
      __builtin_trap();
    }
    for (int k = 0; k < 2000 && operating.phase() != ArmPhase::OperationEnabled; ++k) {
      pump();
      now += config.cycle_period_ns;
      (void)operating.step(now);
      if (operating.phase() == ArmPhase::Ready) (void)operating.enable();
    }
    if (operating.phase() != ArmPhase::OperationEnabled) __builtin_trap();
    drain();
  }

  void drain() {
    CanFrame frame;
    while (is_ok(master_bus.receive(frame, 0))) {
    }
    while (is_ok(sim_bus.receive(frame, 0))) {
    }
  }
};

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static Snapshots snapshots;
  birp::testing::FrameSource source({data, size}, kIds);
  const bool operating = (source.take() & 1U) != 0;
  ArmMaster master(operating ? snapshots.operating : snapshots.started);
  MemoryCanBus intruder(snapshots.network);
  std::int64_t now = snapshots.now;
  CanFrame frame;
  while (source.next(frame)) {
    if (!is_well_formed(frame) || frame.error) continue;  // a bus cannot carry it
    (void)intruder.send(frame);
    if ((source.take() & 3U) == 0) {
      now += 4'000'000;
      const Status s = master.step(now);
      if (s == Status::InvalidArgument || s == Status::IoError) __builtin_trap();
    }
  }
  now += 4'000'000;
  (void)master.step(now);
  snapshots.drain();
  return 0;
}
