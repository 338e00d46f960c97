#pragma once

#include <bit>
#include <cstddef>
#include <cstdint>
#include <span>

namespace birp {

// Little-endian reads from a byte span, byte by byte (independent of the host's byte order),
// every one bounds-checked: a read past the end returns false and leaves the value unchanged.
class ByteReader {
 public:
  explicit ByteReader(std::span<const std::byte> bytes, std::size_t offset = 0)
      : bytes_(bytes), offset_(offset) {}

  [[nodiscard]] bool u8(std::uint8_t& out) {
    if (offset_ + 1 > bytes_.size()) return false;
    out = static_cast<std::uint8_t>(bytes_[offset_++]);
    return true;
  }
  [[nodiscard]] bool u16(std::uint16_t& out) {
    std::uint32_t v = 0;
    if (!little_endian(2, v)) return false;
    out = static_cast<std::uint16_t>(v);
    return true;
  }
  [[nodiscard]] bool u32(std::uint32_t& out) { return little_endian(4, out); }
  [[nodiscard]] bool f32(float& out) {
    std::uint32_t bits = 0;
    if (!little_endian(4, bits)) return false;
    out = std::bit_cast<float>(bits);
    return true;
  }

  [[nodiscard]] std::size_t offset() const { return offset_; }
  void seek(std::size_t offset) { offset_ = offset; }

 private:
  [[nodiscard]] bool little_endian(std::size_t count, std::uint32_t& out) {
    if (offset_ + count > bytes_.size()) return false;
    std::uint32_t v = 0;
    for (std::size_t i = 0; i < count; ++i) {
      v |= static_cast<std::uint32_t>(bytes_[offset_ + i]) << (8 * i);
    }
    offset_ += count;
    out = v;
    return true;
  }

  std::span<const std::byte> bytes_;
  std::size_t offset_;
};

}  // namespace birp
