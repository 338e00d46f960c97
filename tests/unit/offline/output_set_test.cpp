// A command's outputs as one unit: all written or none, and no temporary left behind by an
// error or a signal. Before OutputSet each output was renamed into place on its own: an error
// or a kill after the first left it new beside a stale second, and a killed write left its
// temporary.
#include <algorithm>
#include <csignal>
#include <fstream>
#include <offline/output_set.hpp>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "temp_dir.hpp"

namespace birp::offline {
namespace {

std::string read(const std::filesystem::path& path) {
  std::ifstream in(path);
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

std::vector<std::string> names_in(const std::filesystem::path& dir) {
  std::vector<std::string> names;
  for (const auto& entry : std::filesystem::directory_iterator(dir))
    names.push_back(entry.path().filename().string());
  std::sort(names.begin(), names.end());
  return names;
}

const auto kNew = [](std::ostream& out) { out << "new"; };

TEST(OutputSet, WritesEveryOutputOnCommitAndNoneWithout) {
  const testing::TempDir dir;
  std::ofstream(dir / "model.birp") << "old";
  {
    OutputSet outputs;
    outputs.stage(dir / "model.birp", kNew);
    outputs.stage(dir / "model.task.json", kNew);
  }  // never committed: an error between the stages and the commit
  EXPECT_EQ(names_in(dir.path()), std::vector<std::string>{"model.birp"});
  EXPECT_EQ(read(dir / "model.birp"), "old");
  OutputSet outputs;
  outputs.stage(dir / "model.birp", kNew);
  outputs.stage(dir / "model.task.json", kNew);
  outputs.commit();
  EXPECT_EQ(names_in(dir.path()), (std::vector<std::string>{"model.birp", "model.task.json"}));
  EXPECT_EQ(read(dir / "model.birp"), "new");
  EXPECT_EQ(read(dir / "model.task.json"), "new");
}

TEST(OutputSet, AFailingOutputDiscardsTheOthersStagedBeforeIt) {
  const testing::TempDir dir;
  std::ofstream(dir / "motion.csv") << "old";
  OutputSet outputs;
  outputs.stage(dir / "motion.csv", kNew);
  EXPECT_THROW(outputs.stage(dir / "leader.csv",
                             [](std::ostream&) { throw std::runtime_error("disk full"); }),
               std::runtime_error);
  EXPECT_THROW(outputs.stage(dir / "missing" / "leader.csv", kNew), std::runtime_error);
  outputs.commit();  // nothing left to commit
  EXPECT_EQ(names_in(dir.path()), std::vector<std::string>{"motion.csv"});
  EXPECT_EQ(read(dir / "motion.csv"), "old");
}

// Killed while writing its second output (SIGTERM, SIGINT or SIGHUP): the first is as it was and
// no temporary is left.
TEST(OutputSetDeathTest, ASignalWhileStagingLeavesTheOutputsAsTheyWere) {
  // Forked (gtest's "fast" style), so that the child writes into this test's directory.
  GTEST_FLAG_SET(death_test_style, "fast");
  const testing::TempDir dir;
  std::ofstream(dir / "model.birp") << "old";
  for (const int signal : {SIGTERM, SIGINT, SIGHUP}) {
    EXPECT_EXIT(
        {
          remove_temporaries_on_signals();
          OutputSet outputs;
          outputs.stage(dir / "model.birp", kNew);
          outputs.stage(dir / "model.task.json", [signal](std::ostream& out) {
            out << "half";
            out.flush();
            std::raise(signal);
          });
          outputs.commit();
        },
        ::testing::KilledBySignal(signal), "")
        << signal;
    EXPECT_EQ(names_in(dir.path()), std::vector<std::string>{"model.birp"}) << signal;
    EXPECT_EQ(read(dir / "model.birp"), "old") << signal;
  }
}

}  // namespace
}  // namespace birp::offline
