#pragma once

#include <cstdint>

namespace birp::drivers {

// CANopen's predefined connection set (CiA 301): a function code plus the node ID (1..127).
enum class FunctionCode : std::uint16_t {
  Nmt = 0x000,
  Sync = 0x080,  // node ID 0
  Emcy = 0x080,  // node ID 1..127
  Tpdo1 = 0x180,
  Rpdo1 = 0x200,
  SdoTx = 0x580,  // server to client (the server's transmit SDO)
  SdoRx = 0x600,  // client to server
  Heartbeat = 0x700,
};

inline constexpr std::uint8_t kMaxNodeId = 127;

[[nodiscard]] constexpr bool is_valid_node_id(unsigned node) {
  return node >= 1 && node <= kMaxNodeId;
}

[[nodiscard]] constexpr std::uint32_t cob_id(FunctionCode code, std::uint8_t node) {
  return static_cast<std::uint32_t>(code) + node;
}

}  // namespace birp::drivers
