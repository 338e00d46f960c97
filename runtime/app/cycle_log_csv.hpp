#pragma once

#include <runtime/cycle_record.hpp>
#include <span>
#include <string>

namespace birp::runtime::app {

// Writes the per-cycle log as CSV (header first; docs/runtime.md lists the columns) to a
// temporary file renamed over `path`, so that a failed write leaves nothing half-written.
// False with the reason on stderr.
[[nodiscard]] bool write_cycle_log_csv(const std::string& path,
                                       std::span<const CycleRecord> records);

}  // namespace birp::runtime::app
