#pragma once

#include <concepts>
#include <cstddef>
#include <cstdint>
#include <span>
#include <type_traits>

namespace birp::drivers {

// CANopen and our own messages are little-endian on the wire.
template <std::integral T>
constexpr void put_le(std::span<std::uint8_t> bytes, std::size_t offset, T value) {
  using U = std::make_unsigned_t<T>;
  auto bits = static_cast<U>(value);
  for (std::size_t i = 0; i < sizeof(T); ++i) {
    bytes[offset + i] = static_cast<std::uint8_t>(bits & 0xFFU);
    bits = static_cast<U>(bits >> 8U);
  }
}

template <std::integral T>
[[nodiscard]] constexpr T get_le(std::span<const std::uint8_t> bytes, std::size_t offset) {
  using U = std::make_unsigned_t<T>;
  U bits = 0;
  for (std::size_t i = sizeof(T); i > 0; --i) {
    bits = static_cast<U>((bits << 8U) | bytes[offset + i - 1]);
  }
  return static_cast<T>(bits);
}

}  // namespace birp::drivers
