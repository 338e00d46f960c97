// Fuzz target: the simulated drives (object dictionary, SDO server, NMT, PDOs) fed any frames.
#include <drivers/simulated_arm.hpp>

#include "../support/curi_simulated_arm.hpp"
#include "../support/memory_can_bus.hpp"
#include "frame_source.hpp"

namespace {
using namespace birp::drivers;
constexpr std::array<std::uint32_t, 10> kIds{0x000, 0x080, 0x201, 0x203, 0x207,
                                             0x601, 0x604, 0x607, 0x608, 0x6FF};
// SDO command bytes: expedited downloads of 1..4 bytes, upload, abort, segmented, garbage.
constexpr std::array<std::uint8_t, 10> kCommands{0x2F, 0x2B, 0x27, 0x23, 0x22,
                                                 0x40, 0x80, 0x21, 0x60, 0x01};
}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  birp::testing::MemoryCanBus::Network network;
  birp::testing::MemoryCanBus bus(network);
  birp::testing::MemoryCanBus master(network);
  SimulatedArm arm(bus);
  if (!is_ok(arm.power_on(birp::testing::curi_simulated_arm(), 0))) __builtin_trap();
  birp::testing::FrameSource source({data, size}, kIds, kCommands);
  CanFrame frame;
  std::int64_t now = 0;
  while (source.next(frame)) {
    now += source.take() * 1'000'000;
    arm.on_frame(frame, now);
    arm.poll(now);
    while (is_ok(master.receive(frame, 0))) {
      if (!is_well_formed(frame)) __builtin_trap();  // the drives only send what a bus carries
    }
  }
  return 0;
}
