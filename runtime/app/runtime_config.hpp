#pragma once

#include <string>
#include <string_view>

#include "runtime_options.hpp"

namespace birp::runtime::app {

// Reads birp-runtime's TOML configuration file (docs/runtime.md: its keys mirror the command
// line's options) into `options`, over what they hold. Relative paths in it are relative to
// the file's folder. False with `error` naming the file, line and key for anything it cannot
// take: a syntax error, an unknown key, a wrong type, a value out of range.
[[nodiscard]] bool read_runtime_config(const std::string& path, RuntimeOptions& options,
                                       std::string& error);
// The same from the file's text (`path` names it, and relative paths are relative to it).
[[nodiscard]] bool parse_runtime_config(std::string_view text, const std::string& path,
                                        RuntimeOptions& options, std::string& error);

}  // namespace birp::runtime::app
