#pragma once

#include <cstddef>
#include <cstdint>
#include <drivers/status.hpp>

namespace birp::drivers {

enum class FrameFormat : std::uint8_t { Classic, Fd };

// Length of one frame on the wire (11-bit identifier), in bit times of each phase: without stuff
// bits (min) and with the most stuff bits the bit stuffing rule allows (max). Classic frames:
// 47 + 8n bits, plus up to floor((34 + 8n - 1) / 4) stuff bits (the 34 + 8n bits from SOF to
// the CRC are stuffed). FD frames: the arbitration and end fields run at the nominal bit rate,
// the data phase (ESI .. CRC delimiter) at the data bit rate (ISO 11898-1:2015, fixed stuff
// bits in the CRC field included).
struct FrameBits {
  std::uint32_t nominal_min = 0;
  std::uint32_t nominal_max = 0;
  std::uint32_t data_min = 0;  // FD with bit rate switch only
  std::uint32_t data_max = 0;
};
[[nodiscard]] FrameBits frame_bits(FrameFormat format, bool bit_rate_switch, std::size_t payload);

// The cyclic traffic of one bus: per cycle one RPDO and one TPDO per joint and a SYNC, plus
// each joint's heartbeat.
struct BusLoadConfig {
  std::size_t joints = 7;
  double cycle_rate_hz = 250.0;
  std::uint32_t nominal_bitrate = 1'000'000;
  std::uint32_t data_bitrate = 0;  // FD only; 0 or equal to nominal: no bit rate switch
  FrameFormat format = FrameFormat::Classic;
  std::size_t rpdo_bytes = 6;  // controlword + target position
  std::size_t tpdo_bytes = 6;  // statusword + position actual
  double heartbeat_period_s = 0.1;
  double max_load = 0.8;  // of the worst case; headroom for SDO, EMCY and retransmissions
};

struct BusLoad {
  std::uint32_t frames_per_cycle = 0;
  double cycle_time_min_s = 0.0;  // bus time of one cycle's frames, no stuff bits
  double cycle_time_max_s = 0.0;  // ... with worst-case stuffing
  double load_min = 0.0;          // fraction of the bus, heartbeats included
  double load_max = 0.0;
};

// Fills load and returns Ok when load_max <= max_load, DoesNotFit (load still filled) when not,
// InvalidArgument for a configuration that is not a bus (zero rate, payload over the format).
[[nodiscard]] Status compute_bus_load(const BusLoadConfig& config, BusLoad& load);

}  // namespace birp::drivers
