#pragma once

#include <bit>
#include <cstddef>
#include <cstdint>
#include <span>

#include <birp/crc32.hpp>
#include <birp/model_blob_format.hpp>

// Edits of a model blob's bytes for the corruption tests (host suites and the MCU check image):
// little-endian fields as docs/model-blob.md lays them out, and the trailing CRC-32 recomputed so
// that a field check, not the checksum, is what refuses an edit.

namespace birp::testing {

inline void put_u32(std::span<std::byte> b, std::size_t at, std::uint32_t v) {
  for (std::size_t i = 0; i < 4; ++i)
    b[at + i] = static_cast<std::byte>((v >> (8 * i)) & 0xFFU);
}

inline void put_f32(std::span<std::byte> b, std::size_t at, float v) {
  put_u32(b, at, std::bit_cast<std::uint32_t>(v));
}

inline void fix_checksum(std::span<std::byte> b) {
  const std::size_t body = b.size() - blob::kChecksumSize;
  put_u32(b, body, crc32(b.first(body)));
}

}  // namespace birp::testing
