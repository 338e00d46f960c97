#pragma once

#include <filesystem>
#include <offline/demonstration.hpp>
#include <offline/output_set.hpp>

namespace birp::offline {

// Canonical demonstration files (docs/demonstrations.md), chosen by extension: `.csv` (text with
// a header row) or `.npy` (a NumPy structured array with the same field names). Reading throws
// std::invalid_argument or std::runtime_error naming the file, line and column at fault; writing
// is atomic (nothing is left behind on failure).
[[nodiscard]] DemonstrationSet read_demonstrations(const std::filesystem::path& path);
void write_demonstrations(const DemonstrationSet& set, const std::filesystem::path& path);
// The same as one of a command's outputs, written when `outputs` is committed.
void stage_demonstrations(const DemonstrationSet& set, const std::filesystem::path& path,
                          OutputSet& outputs);

}  // namespace birp::offline
