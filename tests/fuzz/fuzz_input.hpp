#pragma once

#include <cstddef>
#include <cstdint>
#include <string_view>

namespace birp::testing {

// The fuzz input as the text a file reader would have read.
inline std::string_view as_text(const std::uint8_t* data, std::size_t size) {
  return {reinterpret_cast<const char*>(data), size};
}

// A broken invariant: libFuzzer (and the GCC driver's ctest) report it as a crash.
[[noreturn]] inline void violated() {
  __builtin_trap();
}

}  // namespace birp::testing
