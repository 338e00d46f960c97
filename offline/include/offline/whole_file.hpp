#pragma once

#include <cstdint>
#include <filesystem>
#include <string>

namespace birp::offline {

// Every file birp reads is read whole through read_whole_file, and none may be larger: the real
// Motive take (3 rigid bodies, 120 Hz) is 955 KB for 7.5 s, about 460 MB an hour.
inline constexpr std::uintmax_t kMaxInputFileBytes = std::uintmax_t{2} << 30U;

// The bytes of a regular file of at most kMaxInputFileBytes; throws std::runtime_error naming it
// when it cannot be read, is a directory, a device or a pipe, or is larger.
[[nodiscard]] std::string read_whole_file(const std::filesystem::path& path);

}  // namespace birp::offline
