#pragma once

#include <cstdint>
#include <drivers/can_frame.hpp>
#include <drivers/status.hpp>

namespace birp::drivers {

enum class NmtCommand : std::uint8_t {
  Start = 0x01,
  Stop = 0x02,
  EnterPreOperational = 0x80,
  ResetNode = 0x81,
  ResetCommunication = 0x82,
};

// The state byte of a heartbeat (BootUp is the boot-up message).
enum class NmtState : std::uint8_t {
  BootUp = 0x00,
  Stopped = 0x04,
  Operational = 0x05,
  PreOperational = 0x7F,
};

// NMT command to one node, or to all with node 0.
[[nodiscard]] CanFrame nmt_command_frame(NmtCommand command, std::uint8_t node);
[[nodiscard]] Status decode_nmt_command(const CanFrame& frame, NmtCommand& command,
                                        std::uint8_t& node);

[[nodiscard]] CanFrame heartbeat_frame(std::uint8_t node, NmtState state);
// Malformed unless a one-byte frame on 0x701..0x77F with a known state; node is taken from the ID.
[[nodiscard]] Status decode_heartbeat(const CanFrame& frame, std::uint8_t& node, NmtState& state);

// SYNC without a counter (CiA 301 allows one; our drives do not use it).
[[nodiscard]] CanFrame sync_frame();
[[nodiscard]] bool is_sync(const CanFrame& frame);

}  // namespace birp::drivers
