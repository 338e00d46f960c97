#include <array>

#include <birp/crc32.hpp>

namespace birp {
namespace {

// Half a byte at a time from a 16-entry table: 64 bytes of flash where a byte-wise table takes
// 1 KB (the compact image has 64 kB), for two lookups per byte (a blob is checked once, by
// configure(), not in the cycle).
constexpr std::array<std::uint32_t, 16> make_table() {
  std::array<std::uint32_t, 16> table{};
  for (std::uint32_t i = 0; i < 16; ++i) {
    std::uint32_t c = i;
    for (int bit = 0; bit < 4; ++bit)
      c = (c & 1U) != 0 ? 0xEDB88320U ^ (c >> 1) : c >> 1;
    table[i] = c;
  }
  return table;
}

constexpr std::array<std::uint32_t, 16> kTable = make_table();

}  // namespace

std::uint32_t crc32(std::span<const std::byte> bytes, std::uint32_t previous) {
  std::uint32_t c = previous ^ 0xFFFFFFFFU;
  for (const std::byte b : bytes) {
    c ^= static_cast<std::uint32_t>(b);
    c = kTable[c & 0xFU] ^ (c >> 4);
    c = kTable[c & 0xFU] ^ (c >> 4);
  }
  return c ^ 0xFFFFFFFFU;
}

}  // namespace birp
