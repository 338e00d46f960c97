// Fuzz target: NPY demonstrations (the header's literal, the records, then the demonstrations in
// them), and the writer as an oracle: what was read, written and read again is the same table.
#include <offline/npy_table.hpp>

#include "table_round_trip.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  birp::testing::check_table_round_trip(
      birp::testing::as_text(data, size),
      [](std::string_view bytes, const std::string& source) {
        return birp::offline::parse_npy_table(bytes, source);
      },
      [](const birp::offline::Table& table, std::ostream& out) {
        birp::offline::write_npy_table(table, {}, out);
      });
  return 0;
}
