#pragma once

#include <cstdint>
#include <filesystem>
#include <string>

namespace birp::offline {

// Every file birp reads is read whole through read_whole_file, and none may be larger: a take of
// hours at 240 Hz is a few hundred MB.
inline constexpr std::uintmax_t kMaxInputFileBytes = std::uintmax_t{2} << 30U;

// The bytes of a regular file of at most kMaxInputFileBytes; throws std::runtime_error naming it
// when it cannot be read, is a directory, a device or a pipe, or is larger.
[[nodiscard]] std::string read_whole_file(const std::filesystem::path& path);

}  // namespace birp::offline
