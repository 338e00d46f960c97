#pragma once

#include <filesystem>
#include <offline/demonstration_table.hpp>
#include <ostream>
#include <set>
#include <string>
#include <string_view>

namespace birp::offline {

// A table as a NumPy .npy file holding a one-dimensional structured array: one record per row,
// one named field per column (little-endian '<f8', or '<i8' for the columns in
// `integer_columns`), so that `np.load(f)["left_x"]` is a column. Reading accepts the NPY format
// versions 1.0 to 3.0 and the field types '<f8', '<f4', '<i8', '<i4'; anything else (a plain
// unnamed array, big-endian data, Fortran order, nested fields) is refused with a clear message.
[[nodiscard]] Table read_npy_table(const std::filesystem::path& path);
// The same from the file's bytes; `source` names them in messages.
[[nodiscard]] Table parse_npy_table(std::string_view bytes, const std::string& source);
void write_npy_table(const Table& table, const std::set<std::string>& integer_columns,
                     std::ostream& out);

}  // namespace birp::offline
