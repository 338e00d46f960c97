#include <drivers/bus_load.hpp>
#include <drivers/can_frame.hpp>

namespace birp::drivers {
namespace {

// CAN FD payloads go in the next valid length; the padding is on the wire too.
std::uint32_t fd_wire_length(std::size_t payload) {
  for (std::uint32_t length : {0U, 1U, 2U, 3U, 4U, 5U, 6U, 7U, 8U, 12U, 16U, 20U, 24U, 32U, 48U}) {
    if (payload <= length) return length;
  }
  return 64;
}

double frame_time(const FrameBits& bits, bool worst, double nominal, double data) {
  const double n = worst ? bits.nominal_max : bits.nominal_min;
  const double d = worst ? bits.data_max : bits.data_min;
  return n / nominal + d / data;
}

}  // namespace

FrameBits frame_bits(FrameFormat format, bool bit_rate_switch, std::size_t payload) {
  FrameBits bits;
  const auto n = static_cast<std::uint32_t>(payload);
  if (format == FrameFormat::Classic) {
    bits.nominal_min = 47 + 8 * n;
    bits.nominal_max = bits.nominal_min + (34 + 8 * n - 1) / 4;
    return bits;
  }
  const std::uint32_t length = fd_wire_length(payload);
  // Nominal: SOF, 11-bit ID, RRS, IDE, FDF, res, BRS (17) + ACK, ACK delimiter, EOF, IFS (12).
  constexpr std::uint32_t kArbitration = 17;
  constexpr std::uint32_t kEnd = 12;
  // Data phase: ESI, DLC (5), data, stuff count (4), CRC (17 up to 16 bytes, else 21), fixed
  // stuff bits (one per 4 bits from the stuff count on), CRC delimiter.
  const std::uint32_t crc = length <= 16 ? 17 : 21;
  const std::uint32_t fixed_stuff = (4 + crc + 3) / 4;
  const std::uint32_t data_min = 5 + 8 * length + 4 + crc + fixed_stuff + 1;
  // Dynamic stuffing covers SOF .. data: at most one bit in four after the first.
  const std::uint32_t dynamic_arbitration = (kArbitration - 1) / 4;
  const std::uint32_t dynamic_data = (5 + 8 * length) / 4;
  const std::uint32_t nominal_min = kArbitration + kEnd;
  if (bit_rate_switch) {
    bits.nominal_min = nominal_min;
    bits.nominal_max = nominal_min + dynamic_arbitration;
    bits.data_min = data_min;
    bits.data_max = data_min + dynamic_data;
  } else {
    bits.nominal_min = nominal_min + data_min;
    bits.nominal_max = bits.nominal_min + dynamic_arbitration + dynamic_data;
  }
  return bits;
}

Status compute_bus_load(const BusLoadConfig& config, BusLoad& load) {
  const std::size_t max_payload =
      config.format == FrameFormat::Fd ? kFdMaxLength : kClassicMaxLength;
  if (!(config.cycle_rate_hz > 0.0) || config.nominal_bitrate == 0 || config.joints == 0 ||
      config.rpdo_bytes > max_payload || config.tpdo_bytes > max_payload ||
      !(config.heartbeat_period_s > 0.0) || !(config.max_load > 0.0)) {
    return Status::InvalidArgument;
  }
  const bool brs = config.format == FrameFormat::Fd && config.data_bitrate != 0 &&
                   config.data_bitrate != config.nominal_bitrate;
  const double nominal = config.nominal_bitrate;
  const double data = brs ? config.data_bitrate : nominal;
  // SYNC and heartbeats stay classic-sized frames without bit rate switch (CiA 1301 allows FD
  // for PDOs and SDOs; NMT services keep their classic lengths).
  const FrameBits rpdo = frame_bits(config.format, brs, config.rpdo_bytes);
  const FrameBits tpdo = frame_bits(config.format, brs, config.tpdo_bytes);
  const FrameBits sync = frame_bits(FrameFormat::Classic, false, 0);
  const FrameBits heartbeat = frame_bits(FrameFormat::Classic, false, 1);
  const double joints = static_cast<double>(config.joints);
  for (bool worst : {false, true}) {
    const double cycle =
        joints * (frame_time(rpdo, worst, nominal, data) + frame_time(tpdo, worst, nominal, data)) +
        frame_time(sync, worst, nominal, data);
    const double heartbeats = joints * frame_time(heartbeat, worst, nominal, data);
    const double fraction = cycle * config.cycle_rate_hz + heartbeats / config.heartbeat_period_s;
    (worst ? load.cycle_time_max_s : load.cycle_time_min_s) = cycle;
    (worst ? load.load_max : load.load_min) = fraction;
  }
  load.frames_per_cycle = static_cast<std::uint32_t>(2 * config.joints + 1);
  return load.load_max <= config.max_load ? Status::Ok : Status::DoesNotFit;
}

}  // namespace birp::drivers
