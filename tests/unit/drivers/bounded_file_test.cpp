#include <cstdio>
#include <drivers/bounded_file.hpp>
#include <string>
#include <sys/stat.h>

#include <gtest/gtest.h>

namespace birp::drivers {
namespace {

std::string write_file(const std::string& name, const std::string& text) {
  const std::string path = ::testing::TempDir() + name;
  std::FILE* f = std::fopen(path.c_str(), "wb");
  std::fwrite(text.data(), 1, text.size(), f);
  std::fclose(f);
  return path;
}

TEST(BoundedFile, ReadsARegularFileWithinTheBound) {
  const std::string text("a,b\n\0binary\xff", 13);
  const std::string path = write_file("bounded_ok.bin", text);
  std::string bytes;
  std::string error;
  ASSERT_TRUE(read_bounded_file(path.c_str(), text.size(), bytes, error)) << error;
  EXPECT_EQ(bytes, text);
  ASSERT_TRUE(read_bounded_file(write_file("bounded_empty", "").c_str(), 0, bytes, error));
  EXPECT_TRUE(bytes.empty());
}

TEST(BoundedFile, RefusesAFileOverTheBoundAndLeavesTheOutputAlone) {
  const std::string path = write_file("bounded_big.txt", std::string(101, 'x'));
  std::string bytes = "untouched";
  std::string error;
  EXPECT_FALSE(read_bounded_file(path.c_str(), 100, bytes, error));
  EXPECT_EQ(error, path + " is larger than 100 bytes");
  EXPECT_EQ(bytes, "untouched");
}

// What may never end, or is not data at all, is refused before a byte is read.
TEST(BoundedFile, RefusesDirectoriesDevicesAndPipesWithoutWaiting) {
  std::string bytes;
  std::string error;
  EXPECT_FALSE(read_bounded_file(::testing::TempDir().c_str(), 1 << 20, bytes, error));
  EXPECT_NE(error.find("is a directory, not a file"), std::string::npos) << error;
  EXPECT_FALSE(read_bounded_file("/dev/zero", 1 << 20, bytes, error));
  EXPECT_EQ(error, "/dev/zero is a device, not a file");
  const std::string fifo = ::testing::TempDir() + "bounded_fifo";
  std::remove(fifo.c_str());
  ASSERT_EQ(mkfifo(fifo.c_str(), 0600), 0);
  EXPECT_FALSE(read_bounded_file(fifo.c_str(), 1 << 20, bytes, error));  // no writer: no wait
  EXPECT_EQ(error, fifo + " is a pipe, not a file");
  std::remove(fifo.c_str());
  EXPECT_FALSE(read_bounded_file("/nonexistent/birp", 1 << 20, bytes, error));
  EXPECT_EQ(error, "cannot open /nonexistent/birp: No such file or directory");
}

// A file whose size says 0 but which has content (procfs): read to its end, within the bound.
TEST(BoundedFile, AFileLargerThanItsStatedSizeIsReadToTheBoundAndNoFurther) {
  std::string bytes;
  std::string error;
  ASSERT_TRUE(read_bounded_file("/proc/self/status", 1 << 20, bytes, error)) << error;
  EXPECT_NE(bytes.find("Name:"), std::string::npos);
  EXPECT_FALSE(read_bounded_file("/proc/self/status", 10, bytes, error));
  EXPECT_EQ(error, "/proc/self/status grew past 10 bytes while it was read");
}

}  // namespace
}  // namespace birp::drivers
