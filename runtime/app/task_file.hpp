#pragma once

#include <string>
#include <string_view>

#include "runtime_options.hpp"

namespace birp::runtime::app {

// Reads a task file as `birp fit` and `birp generate` write it (docs/demonstrations.md, "Task
// files": both hands' start and end positions and the objects' poses, robot frame, m) into the
// task of `options`, replacing the frames it held. The runtime runs 3-D models only. False with
// `error` naming the file and the field for anything it cannot take.
[[nodiscard]] bool read_task_file(const std::string& path, RuntimeOptions& options,
                                  std::string& error);
// The same from the file's text; `path` names it in messages.
[[nodiscard]] bool parse_task_file(std::string_view text, const std::string& path,
                                   RuntimeOptions& options, std::string& error);

}  // namespace birp::runtime::app
