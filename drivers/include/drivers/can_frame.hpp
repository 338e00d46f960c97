#pragma once

#include <array>
#include <cstddef>
#include <cstdint>

namespace birp::drivers {

inline constexpr std::size_t kClassicMaxLength = 8;
inline constexpr std::size_t kFdMaxLength = 64;
inline constexpr std::uint32_t kStandardIdMask = 0x7FF;
inline constexpr std::uint32_t kExtendedIdMask = 0x1FFF'FFFF;

// One CAN (or CAN FD) frame, independent of any operating system's layout.
struct CanFrame {
  std::uint32_t id = 0;  // 11-bit, or 29-bit when extended
  std::uint8_t length = 0;
  bool extended = false;
  bool fd = false;
  bool bit_rate_switch = false;   // FD only: data phase at the data bit rate
  bool remote = false;            // classic only
  bool error = false;             // a controller error report (SocketCAN error frame), not bus data
  std::int64_t timestamp_ns = 0;  // receive time from the interface (CLOCK_REALTIME), 0 if unknown
  std::array<std::uint8_t, kFdMaxLength> data{};
};

// CAN FD carries 0..8, 12, 16, 20, 24, 32, 48 or 64 bytes.
[[nodiscard]] constexpr bool is_valid_fd_length(std::size_t length) {
  return length <= 8 || length == 12 || length == 16 || length == 20 || length == 24 ||
         length == 32 || length == 48 || length == 64;
}

// Whether a frame can go on a bus as it is: identifier within its width, length allowed for its
// kind, no remote FD frames.
[[nodiscard]] constexpr bool is_well_formed(const CanFrame& frame) {
  const std::uint32_t id_mask = frame.extended ? kExtendedIdMask : kStandardIdMask;
  if ((frame.id & ~id_mask) != 0) return false;
  if (frame.fd) return !frame.remote && is_valid_fd_length(frame.length);
  return !frame.bit_rate_switch && frame.length <= kClassicMaxLength;
}

}  // namespace birp::drivers
