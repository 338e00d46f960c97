// Fuzz target: canonical CSV demonstrations (the table, then the demonstrations in it), and the
// writer as an oracle: what was read, written and read again is the same table.
#include <offline/csv_table.hpp>
#include <sstream>
#include <stdexcept>

#include "fuzz_input.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace birp::offline;
  Table table;
  try {
    table = parse_csv_table(birp::testing::as_text(data, size), "fuzz.csv");
  } catch (const std::invalid_argument&) {
    return 0;
  }
  std::ostringstream written;
  write_csv_table(table, written);
  const Table again = parse_csv_table(written.str(), "written.csv");
  if (again.columns != table.columns || again.values != table.values) {
    birp::testing::violated();
  }
  try {
    (void)from_table(table, "fuzz.csv");
  } catch (const std::invalid_argument&) {
  }
  return 0;
}
