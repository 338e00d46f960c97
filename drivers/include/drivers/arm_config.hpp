#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <drivers/bus_load.hpp>
#include <drivers/joint_scaling.hpp>

namespace birp::drivers {

// Drives on one bus: CURI has 7 per arm; one more leaves room for a gripper on the same bus.
inline constexpr std::size_t kMaxJoints = 8;

struct JointConfig {
  std::uint8_t node_id = 0;  // 1..127
  JointScaling scaling;
};

// One bus of CiA 402 drives in cyclic synchronous position mode, and how the master runs it.
struct ArmConfig {
  std::size_t joint_count = 0;
  std::array<JointConfig, kMaxJoints> joints{};
  std::int64_t cycle_period_ns = 4'000'000;       // SYNC period; written to each drive's 0x60C2
  std::uint16_t heartbeat_period_ms = 100;        // each drive's producer time (0x1017)
  std::uint16_t heartbeat_timeout_ms = 200;       // consumer: longer silence faults the drive
  std::int64_t sdo_timeout_ns = 100'000'000;      // per expedited transfer
  std::int64_t boot_timeout_ns = 2'000'000'000;   // NMT reset communication to boot-up message
  std::uint32_t feedback_miss_limit = 10;         // consecutive cycles without a TPDO -> fault
  double following_error_window = 0.05;           // rad, written to 0x6065 (in increments)
  std::uint16_t following_error_timeout_ms = 20;  // 0x6066
  bool produce_sync = true;  // false when the kernel (BcmSyncProducer) or another node sends it
  FrameFormat format = FrameFormat::Classic;
  std::uint32_t nominal_bitrate = 1'000'000;
  std::uint32_t data_bitrate = 0;  // FD with bit rate switch; 0: none
  double max_bus_load = 0.8;       // refuse configurations whose worst-case load is higher
};

// CURI's documented default (docs in drivers/README.md): one bus per arm, node IDs 1..7 from
// shoulder to wrist, a 19-bit motor encoder (2^19 increments per motor turn) behind a 100:1
// gear, zero offsets, positive directions, 250 Hz on a classic 1 Mbit/s bus (42 % worst case).
// The scaling numbers are placeholders until the real drives' data sheets are in hand.
[[nodiscard]] ArmConfig curi_arm_config();

// The bus traffic of a configuration, for compute_bus_load.
[[nodiscard]] BusLoadConfig bus_load_config(const ArmConfig& config);

}  // namespace birp::drivers
