#pragma once

#include <filesystem>
#include <offline/demonstration_table.hpp>
#include <ostream>

namespace birp::offline {

// A table as CSV: one header row of column names, then one row of numbers per sample.
[[nodiscard]] Table read_csv_table(const std::filesystem::path& path);
void write_csv_table(const Table& table, std::ostream& out);

}  // namespace birp::offline
