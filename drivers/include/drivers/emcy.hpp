#pragma once

#include <array>
#include <cstdint>
#include <drivers/can_frame.hpp>
#include <drivers/status.hpp>

namespace birp::drivers {

// Emergency error codes (CiA 301 / CiA 402) the simulated drives raise and the master names.
enum class EmcyCode : std::uint16_t {
  NoError = 0x0000,
  Overcurrent = 0x2310,
  PdoLength = 0x8210,
  FollowingError = 0x8611,
};

struct Emcy {
  std::uint16_t code = 0;
  std::uint8_t error_register = 0;
  std::array<std::uint8_t, 5> vendor{};
};

[[nodiscard]] CanFrame encode_emcy(std::uint8_t node, const Emcy& emcy);
// Malformed unless an 8-byte frame on 0x081..0x0FF; node is taken from the identifier.
[[nodiscard]] Status decode_emcy(const CanFrame& frame, std::uint8_t& node, Emcy& emcy);

}  // namespace birp::drivers
