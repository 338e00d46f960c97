// Hostile NPY headers: each failed before its fix (a stack overflow, a bad_alloc).
#include <fstream>
#include <offline/npy_table.hpp>
#include <stdexcept>
#include <string>

#include <gtest/gtest.h>

#include "temp_dir.hpp"

namespace birp::offline {
namespace {

// An NPY 2.0 file (32-bit header length) with this header and data.
void write_npy(const std::filesystem::path& path, const std::string& header,
               const std::string& data) {
  std::string bytes = "\x93NUMPY\x02";
  bytes += '\0';
  for (std::size_t i = 0; i < 4; ++i)
    bytes += static_cast<char>((header.size() >> (8 * i)) & 0xFF);
  std::ofstream(path, std::ios::binary) << bytes << header << data;
}

std::string error_of(const std::filesystem::path& path) {
  try {
    (void)read_npy_table(path);
  } catch (const std::invalid_argument& e) {
    return e.what();
  }
  return "no error";
}

TEST(NpyTable, ADeeplyNestedHeaderIsRefusedNotRecursedInto) {
  const testing::TempDir dir;
  write_npy(dir / "nested.npy", "{'descr': " + std::string(1'000'000, '[') + "}", "");
  EXPECT_NE(error_of(dir / "nested.npy").find("NPY header: nested deeper than 16 levels"),
            std::string::npos)
      << error_of(dir / "nested.npy");
}

// 2^48 records of 8192 fields of 8 bytes: the product is 2^64, 0 in 64 bits, which an empty
// data part matched.
TEST(NpyTable, AShapeWhoseByteCountWrapsAroundIsRefused) {
  const testing::TempDir dir;
  std::string header = "{'descr': [";
  for (int f = 0; f < 8192; ++f)
    header += (f == 0 ? "('c" : ", ('c") + std::to_string(f) + "', '<f8')";
  header += "], 'fortran_order': False, 'shape': (281474976710656,), }";
  write_npy(dir / "wrap.npy", header, "");
  EXPECT_NE(error_of(dir / "wrap.npy").find("0 data bytes for 281474976710656 records of 65536"),
            std::string::npos)
      << error_of(dir / "wrap.npy");
}

// numpy never writes two fields of one name; a hand-made header did, and one column was lost.
TEST(NpyTable, AFieldNamedTwiceIsRefused) {
  const testing::TempDir dir;
  write_npy(dir / "twice.npy",
            "{'descr': [('time', '<f8'), ('time', '<f8')], 'fortran_order': False, "
            "'shape': (0,), }\n",
            "");
  EXPECT_NE(error_of(dir / "twice.npy").find(": column 2: 'time' is named twice"),
            std::string::npos);
}

}  // namespace
}  // namespace birp::offline
