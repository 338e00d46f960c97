#pragma once

#include <filesystem>
#include <offline/demonstration_table.hpp>
#include <ostream>
#include <string>
#include <string_view>

namespace birp::offline {

// A table as CSV: one header row of column names, then one row of numbers per sample.
[[nodiscard]] Table read_csv_table(const std::filesystem::path& path);
// The same from the file's bytes; `source` names them in messages.
[[nodiscard]] Table parse_csv_table(std::string_view bytes, const std::string& source);
void write_csv_table(const Table& table, std::ostream& out);

}  // namespace birp::offline
