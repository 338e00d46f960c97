// Fuzz target: NPY demonstrations (the header's literal, the records, then the demonstrations in
// them), and the writer as an oracle: what was read, written and read again is the same table.
#include <cmath>
#include <offline/npy_table.hpp>
#include <sstream>
#include <stdexcept>

#include "fuzz_input.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace birp::offline;
  Table table;
  try {
    table = parse_npy_table(birp::testing::as_text(data, size), "fuzz.npy");
  } catch (const std::invalid_argument&) {
    return 0;
  }
  std::ostringstream written;
  write_npy_table(table, {}, written);
  const Table again = parse_npy_table(written.str(), "written.npy");
  // NaN is a value an NPY file may hold (the CSV reader refuses it).
  const auto same = [&](Eigen::Index i) {
    const double a = table.values.data()[i];
    const double b = again.values.data()[i];
    return a == b || (std::isnan(a) && std::isnan(b));
  };
  if (again.columns != table.columns || again.values.rows() != table.values.rows() ||
      again.values.cols() != table.values.cols()) {
    birp::testing::violated();
  }
  for (Eigen::Index i = 0; i < table.values.size(); ++i)
    if (!same(i)) birp::testing::violated();
  try {
    (void)from_table(table, "fuzz.npy");
  } catch (const std::invalid_argument&) {
  }
  return 0;
}
