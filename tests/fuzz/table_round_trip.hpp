#pragma once

#include <cmath>
#include <offline/demonstration_table.hpp>
#include <sstream>
#include <stdexcept>
#include <string>
#include <string_view>

#include "fuzz_input.hpp"

namespace birp::testing {

// The demonstration tables' contract, for the CSV and the NPY target: the input parses or is
// refused with std::invalid_argument; what parses is written, read back as the same table (NaN,
// which an NPY file may hold, equal to NaN), and turned into demonstrations or refused.
template <typename Parse, typename Write>
void check_table_round_trip(std::string_view bytes, Parse parse, Write write) {
  using offline::Table;
  Table table;
  try {
    table = parse(bytes, "fuzz");
  } catch (const std::invalid_argument&) {
    return;
  }
  std::ostringstream written;
  write(table, written);
  const Table again = parse(written.str(), "written");
  if (again.columns != table.columns || again.values.rows() != table.values.rows() ||
      again.values.cols() != table.values.cols()) {
    violated();
  }
  for (Eigen::Index i = 0; i < table.values.size(); ++i) {
    const double a = table.values.data()[i];
    const double b = again.values.data()[i];
    if (a != b && !(std::isnan(a) && std::isnan(b))) violated();
  }
  try {
    (void)offline::from_table(table, "fuzz");
  } catch (const std::invalid_argument&) {
  }
}

}  // namespace birp::testing
