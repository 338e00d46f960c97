#include <fstream>
#include <offline/demonstration_file.hpp>
#include <offline/synthetic_demonstrations.hpp>

#include <gtest/gtest.h>

#include "python_script.hpp"
#include "temp_dir.hpp"

namespace birp::offline {
namespace {

void expect_same(const DemonstrationSet& a, const DemonstrationSet& b) {
  ASSERT_EQ(a.dimension, b.dimension);
  ASSERT_EQ(a.has_orientation, b.has_orientation);
  ASSERT_EQ(a.object_names, b.object_names);
  ASSERT_EQ(a.demos.size(), b.demos.size());
  for (std::size_t i = 0; i < a.demos.size(); ++i) {
    EXPECT_EQ(a.demos[i].id, b.demos[i].id);
    EXPECT_EQ(a.demos[i].time, b.demos[i].time);
    for (std::size_t h = 0; h < 2; ++h) {
      EXPECT_EQ(a.demos[i].arm[h].position, b.demos[i].arm[h].position);
      ASSERT_EQ(a.demos[i].arm[h].orientation.size(), b.demos[i].arm[h].orientation.size());
      for (std::size_t t = 0; t < a.demos[i].arm[h].orientation.size(); ++t)
        EXPECT_EQ(a.demos[i].arm[h].orientation[t].coeffs(),
                  b.demos[i].arm[h].orientation[t].coeffs());
    }
    for (std::size_t o = 0; o < a.demos[i].objects.size(); ++o)
      EXPECT_EQ(a.demos[i].objects[o].position, b.demos[i].objects[o].position);
  }
}

void write_text(const std::filesystem::path& path, const std::string& text) {
  std::ofstream(path) << text;
}

// Shortest round-trip formatting: the files hold every double exactly.
TEST(DemonstrationFile, CsvAndNpyRoundTripExactly) {
  const testing::TempDir dir;
  for (const DemonstrationSet& set :
       {bezier_demonstrations(2), bezier_demonstrations(3), box_carrying_demonstrations(3, 5)}) {
    for (const char* name : {"demos.csv", "demos.npy"}) {
      write_demonstrations(set, dir / name);
      expect_same(set, read_demonstrations(dir / name));
    }
  }
}

// numpy as the independent peer: it reads what we write and writes what we read.
TEST(DemonstrationFile, NumpyReadsAndWritesTheSameStructuredArrays) {
  const testing::TempDir dir;
  const DemonstrationSet set = pouring_demonstrations(2, 3);
  write_demonstrations(set, dir / "ours.npy");
  const std::string script = R"(
import numpy as np, sys
d = np.load(sys.argv[0].replace('check.py', 'ours.npy'))
assert d.dtype.names[:4] == ('demo', 'time', 'left_x', 'left_y'), d.dtype.names
assert d.dtype['demo'] == np.dtype('<i8') and d.dtype['cup_qw'] == np.dtype('<f8')
assert sorted(set(d['demo'].tolist())) == [0, 1]
first = d[d['demo'] == 0]
assert abs(first['time'][1] - 0.01) < 1e-12
rows = len(d)
# numpy writes: float32 columns and int32 ids, in a version 1.0 file
out = np.zeros(rows, dtype=[(n, '<i4' if n == 'demo' else '<f4') for n in d.dtype.names])
for n in d.dtype.names: out[n] = d[n]
np.save(sys.argv[0].replace('check.py', 'theirs.npy'), out)
np.savetxt(sys.argv[0].replace('check.py', 'right_x.txt'), d['right_x'])
)";
  ASSERT_EQ(testing::run_python(dir / "check.py", script), 0);
  const DemonstrationSet theirs = read_demonstrations(dir / "theirs.npy");
  ASSERT_EQ(theirs.demos.size(), 2U);
  EXPECT_EQ(theirs.object_names, std::vector<std::string>{"cup"});
  for (std::size_t i = 0; i < 2; ++i) {
    const Eigen::MatrixXd& ours = set.demos[i].arm[1].position;
    EXPECT_LT((theirs.demos[i].arm[1].position - ours).cwiseAbs().maxCoeff(), 1e-6);  // float32
  }
}

TEST(DemonstrationFile, RefusesMalformedFilesNamingTheFault) {
  const testing::TempDir dir;
  const auto error = [&](const std::string& text) -> std::string {
    write_text(dir / "bad.csv", text);
    try {
      (void)read_demonstrations(dir / "bad.csv");
    } catch (const std::exception& e) {
      return e.what();
    }
    return "no error";
  };
  EXPECT_NE(error("demo,time,left_x,left_y,right_x,right_y\n0,0,1,2,3,x4\n")
                .find(":2: column 'right_y': 'x4' is not a number"),
            std::string::npos);
  EXPECT_NE(error("time,demo,left_x,left_y,right_x,right_y\n").find("'demo,time'"),
            std::string::npos);
  EXPECT_NE(error("demo,time,left_x,left_y,right_x\n0,0,1,2,3\n").find("right_y"),
            std::string::npos);
  EXPECT_NE(error("demo,time,left_x,left_y,right_x,right_y\n0,0,1,2,3,4\n0,0,1,2,3,4\n")
                .find("strictly increasing"),
            std::string::npos);
  EXPECT_NE(error("demo,time,left_x,left_y,right_x,right_y\n0,0,1,2,3,4\n0,1,1,2,3,4\n1,0,1,2,3,"
                  "4\n1,1,1,2,3,4\n0,2,1,2,3,4\n0,3,1,2,3,4\n")
                .find("not contiguous"),
            std::string::npos);
  EXPECT_NE(error("demo,time,left_x,left_y,right_x,right_y\n0,0,1,2,3\n").find("5 fields"),
            std::string::npos);
  // Found by the fuzzer: a column named by an invisible BOM was read, then lost when written.
  EXPECT_NE(error("\n\t\xEF\xBB\xBF\t\n").find("bad.csv:2: column 1: its name is not printable"),
            std::string::npos);
  EXPECT_NE(error("demo,time,,left_y\n").find("bad.csv:1: column 3 has no name"),
            std::string::npos);
  EXPECT_NE(error("demo,time,left_x,left_x\n").find(": column 4: 'left_x' is named twice"),
            std::string::npos);
  write_text(dir / "plain.npy", "not numpy");
  EXPECT_THROW((void)read_demonstrations(dir / "plain.npy"), std::invalid_argument);
  EXPECT_THROW((void)read_demonstrations(dir / "demos.txt"), std::invalid_argument);
}

// A failed write leaves neither the output nor a temporary behind.
TEST(DemonstrationFile, FailedWritesLeaveNothingBehind) {
  const testing::TempDir dir;
  DemonstrationSet bad = bezier_demonstrations(2);
  bad.demos[0].time[3] = bad.demos[0].time[2];  // not increasing: refused before writing
  EXPECT_THROW(write_demonstrations(bad, dir / "out.csv"), std::invalid_argument);
  EXPECT_THROW(write_demonstrations(bezier_demonstrations(2), dir / "missing" / "out.csv"),
               std::runtime_error);
  EXPECT_TRUE(std::filesystem::is_empty(dir.path()));
}

}  // namespace
}  // namespace birp::offline
