#pragma once

#include <filesystem>
#include <offline/demonstration_table.hpp>
#include <ostream>
#include <string>
#include <string_view>
#include <vector>

namespace birp::offline {

// A table as CSV: one header row of column names, then one row of numbers per sample.
[[nodiscard]] Table read_csv_table(const std::filesystem::path& path);
// The same from the file's bytes; `source` names them in messages.
[[nodiscard]] Table parse_csv_table(std::string_view bytes, const std::string& source);
// The same where the columns named in `text_columns` hold words (a robot run's status columns):
// their fields land in `text` (one list per named column, a field per row) and are NaN in the
// table. A named column the file lacks is an error.
[[nodiscard]] Table read_csv_table(const std::filesystem::path& path,
                                   const std::vector<std::string>& text_columns,
                                   std::vector<std::vector<std::string>>& text);
[[nodiscard]] Table parse_csv_table(std::string_view bytes, const std::string& source,
                                    const std::vector<std::string>& text_columns,
                                    std::vector<std::vector<std::string>>& text);
void write_csv_table(const Table& table, std::ostream& out);

}  // namespace birp::offline
