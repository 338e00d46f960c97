#pragma once

#include <filesystem>
#include <string>

namespace birp::offline {

// The bytes of a file; throws std::runtime_error naming it when it cannot be read.
[[nodiscard]] std::string read_whole_file(const std::filesystem::path& path);

}  // namespace birp::offline
