#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <drivers/can_frame.hpp>
#include <span>

namespace birp::testing {

// Turns fuzz input bytes into CAN frames. Each frame: a flags byte (extended, FD, remote,
// error, bit rate switch, and whether to take the identifier from `interesting`), identifier
// bytes, a length byte (any value up to 64, so impossible lengths come too), then the data.
// Picking identifiers (and first data bytes) from the target's tables lets a plain random
// driver reach the decoders' deeper paths as well as libFuzzer would.
class FrameSource {
 public:
  FrameSource(std::span<const std::uint8_t> input, std::span<const std::uint32_t> interesting,
              std::span<const std::uint8_t> first_bytes = {})
      : input_(input), interesting_(interesting), first_bytes_(first_bytes) {}

  [[nodiscard]] bool next(drivers::CanFrame& frame) {
    if (at_ + 3 > input_.size()) return false;
    const std::uint8_t flags = take();
    frame = drivers::CanFrame{};
    frame.extended = (flags & 0x01U) != 0;
    frame.fd = (flags & 0x02U) != 0;
    frame.remote = (flags & 0x04U) != 0 && (flags & 0x40U) != 0;
    frame.error = (flags & 0x08U) != 0 && (flags & 0x80U) != 0;
    frame.bit_rate_switch = (flags & 0x10U) != 0;
    const std::uint16_t raw = static_cast<std::uint16_t>(take() << 8U | take());
    if ((flags & 0x20U) == 0 && !interesting_.empty()) {
      frame.id = interesting_[raw % interesting_.size()];
      frame.extended = false;
    } else {
      frame.id = frame.extended ? (raw * 40503U) & drivers::kExtendedIdMask
                                : raw & drivers::kStandardIdMask;
    }
    frame.length = static_cast<std::uint8_t>(take() % (drivers::kFdMaxLength + 1));
    for (std::size_t i = 0; i < frame.length; ++i)
      frame.data[i] = take();
    if (!first_bytes_.empty() && (flags & 0x40U) == 0) {
      frame.data[0] = first_bytes_[frame.data[0] % first_bytes_.size()];
    }
    return true;
  }

  // A byte for the target's own decisions (0 once the input is used up).
  [[nodiscard]] std::uint8_t take() { return at_ < input_.size() ? input_[at_++] : 0; }

 private:
  std::span<const std::uint8_t> input_;
  std::span<const std::uint32_t> interesting_;
  std::span<const std::uint8_t> first_bytes_;
  std::size_t at_ = 0;
};

}  // namespace birp::testing
