#pragma once

#include <cstddef>
#include <string>

namespace birp::drivers {

// The whole of a regular file of at most max_bytes, or false with the reason in error: a
// directory, a device or a pipe (which may never end) is refused before anything is read, and
// so is a file larger than the bound, or one that grows past it while read. The robot programs'
// files come from users; none of them may make a program read without end or crash.
[[nodiscard]] bool read_bounded_file(const char* path, std::size_t max_bytes, std::string& bytes,
                                     std::string& error);

}  // namespace birp::drivers
