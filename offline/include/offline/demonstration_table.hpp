#pragma once

#include <offline/demonstration.hpp>
#include <string>
#include <vector>

#include <Eigen/Core>

namespace birp::offline {

// A demonstration set as one table with named columns (docs/demonstrations.md): `demo`, `time`,
// then for each body (left, right, the objects in order) `<body>_x`, `<body>_y`[, `<body>_z`]
// [, `<body>_qx`, `<body>_qy`, `<body>_qz`, `<body>_qw`]; one row per sample, rows grouped by
// demonstration. The CSV and the NPY files are two encodings of this table.
struct Table {
  std::vector<std::string> columns;
  Eigen::MatrixXd values;  // rows x columns
};

[[nodiscard]] Table to_table(const DemonstrationSet& set);
// Both readers' check of a header: every column named once, in printable ASCII without commas,
// quotes or backslashes (an empty, invisible or repeated name cannot be a column of the format,
// and would not survive being written out as CSV or NPY). Throws std::invalid_argument with
// `source` and the column.
void check_column_names(const std::vector<std::string>& columns, const std::string& source);

// Throws std::invalid_argument with `source` and the column or row at fault.
[[nodiscard]] DemonstrationSet from_table(const Table& table, const std::string& source);

}  // namespace birp::offline
