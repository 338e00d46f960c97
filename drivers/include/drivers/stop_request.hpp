#pragma once

namespace birp::drivers {

// SIGINT and SIGTERM ask a program's loop to end in order: after install_stop_handlers(),
// stop_requested() turns true at the first of them.
void install_stop_handlers();
[[nodiscard]] bool stop_requested();

}  // namespace birp::drivers
