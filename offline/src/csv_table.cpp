#include <algorithm>
#include <limits>
#include <offline/csv_table.hpp>
#include <offline/text_fields.hpp>
#include <offline/whole_file.hpp>
#include <sstream>
#include <stdexcept>
#include <string>

namespace birp::offline {

Table read_csv_table(const std::filesystem::path& path) {
  return parse_csv_table(read_whole_file(path), path.string());
}

Table parse_csv_table(std::string_view bytes, const std::string& source) {
  std::vector<std::vector<std::string>> no_text;
  return parse_csv_table(bytes, source, {}, no_text);
}

Table read_csv_table(const std::filesystem::path& path,
                     const std::vector<std::string>& text_columns,
                     std::vector<std::vector<std::string>>& text) {
  return parse_csv_table(read_whole_file(path), path.string(), text_columns, text);
}

Table parse_csv_table(std::string_view bytes, const std::string& source,
                      const std::vector<std::string>& text_columns,
                      std::vector<std::vector<std::string>>& text) {
  std::istringstream in{std::string(bytes)};
  Table table;
  text.assign(text_columns.size(), {});
  std::vector<std::ptrdiff_t> text_index;  // per column: its list in `text`, or -1
  std::string line;
  std::size_t line_number = 0;
  std::vector<double> values;
  while (std::getline(in, line)) {
    ++line_number;
    if (line_number == 1 && line.rfind("\xEF\xBB\xBF", 0) == 0) line.erase(0, 3);  // UTF-8 BOM
    const std::vector<std::string_view> fields = split_fields(line);
    if (fields.size() == 1 && fields[0].empty()) continue;  // blank line
    if (table.columns.empty()) {
      for (const std::string_view f : fields)
        table.columns.emplace_back(f);
      check_column_names(table.columns, source + ":" + std::to_string(line_number));
      for (const std::string& column : table.columns) {
        const auto at = std::find(text_columns.begin(), text_columns.end(), column);
        text_index.push_back(at == text_columns.end() ? -1 : at - text_columns.begin());
      }
      for (const std::string& wanted : text_columns) {
        if (std::find(table.columns.begin(), table.columns.end(), wanted) == table.columns.end()) {
          throw std::invalid_argument(source + ": no column '" + wanted + "'");
        }
      }
      continue;
    }
    if (fields.size() != table.columns.size()) {
      throw std::invalid_argument(source + ":" + std::to_string(line_number) + ": " +
                                  std::to_string(fields.size()) + " fields, the header has " +
                                  std::to_string(table.columns.size()));
    }
    for (std::size_t c = 0; c < fields.size(); ++c) {
      if (text_index[c] >= 0) {
        text[static_cast<std::size_t>(text_index[c])].emplace_back(fields[c]);
        values.push_back(std::numeric_limits<double>::quiet_NaN());
        continue;
      }
      double v = 0.0;
      if (!parse_number(fields[c], v)) {
        throw std::invalid_argument(source + ":" + std::to_string(line_number) + ": column '" +
                                    table.columns[c] + "': '" + std::string(fields[c]) +
                                    "' is not a number");
      }
      values.push_back(v);
    }
  }
  if (table.columns.empty()) throw std::invalid_argument(source + ": empty file");
  const auto cols = static_cast<Eigen::Index>(table.columns.size());
  const auto rows = static_cast<Eigen::Index>(values.size()) / cols;
  table.values =
      Eigen::Map<const Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>>(
          values.data(), rows, cols);
  return table;
}

void write_csv_table(const Table& table, std::ostream& out) {
  for (std::size_t c = 0; c < table.columns.size(); ++c)
    out << (c == 0 ? "" : ",") << table.columns[c];
  out << '\n';
  for (Eigen::Index r = 0; r < table.values.rows(); ++r) {
    for (Eigen::Index c = 0; c < table.values.cols(); ++c)
      out << (c == 0 ? "" : ",") << format_number(table.values(r, c));
    out << '\n';
  }
}

}  // namespace birp::offline
