#pragma once

#include <cstddef>
#include <cstdint>
#include <span>

namespace birp {

// CRC-32 as in IEEE 802.3, zlib and PNG (reflected polynomial 0xEDB88320, initial and final
// XOR 0xFFFFFFFF): crc32("123456789") = 0xCBF43926. Chainable: pass the previous result.
[[nodiscard]] std::uint32_t crc32(std::span<const std::byte> bytes, std::uint32_t previous = 0);

}  // namespace birp
