#pragma once

#include <array>
#include <runtime/cycle_record.hpp>
#include <span>
#include <string>

namespace birp::runtime::app {

// Which of a record's parts the run filled: the leader (leader-follower) and the driven arms.
struct CycleLogColumns {
  bool leader = true;
  std::array<bool, 2> arm{};  // indexed by index(Arm)
};

// Writes the per-cycle log as CSV (header first; docs/runtime.md lists the columns) to a
// temporary file renamed over `path`, so that a failed write leaves nothing half-written. One
// driven arm's columns are unprefixed; with two, each arm's are prefixed "left_" and "right_".
// False with the reason on stderr.
[[nodiscard]] bool write_cycle_log_csv(const std::string& path,
                                       std::span<const CycleRecord> records,
                                       const CycleLogColumns& columns);

}  // namespace birp::runtime::app
