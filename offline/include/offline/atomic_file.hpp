#pragma once

#include <cstddef>
#include <filesystem>
#include <functional>
#include <ostream>
#include <span>

namespace birp::offline {

// Writes `path` through a temporary file beside it that is renamed over it once complete and
// flushed: a failure (a throwing writer, a full disk) leaves neither a half-written output nor
// the temporary. Throws std::runtime_error naming the path.
void write_file_atomically(const std::filesystem::path& path,
                           const std::function<void(std::ostream&)>& write);

void write_bytes_atomically(const std::filesystem::path& path, std::span<const std::byte> bytes);

}  // namespace birp::offline
