// Task files (docs/demonstrations.md, "Task files"): what the reader takes, and what it refuses
// with the file and field named.
#include <offline/task.hpp>
#include <stdexcept>
#include <string>

#include <gtest/gtest.h>

#include "temp_dir.hpp"

namespace birp::offline {
namespace {

const std::string kPlanar =
    R"({"dimension": 2, "start": {"left": [0, 0], "right": [10, 0]},
        "end": {"left": [5, 5], "right": [5, 5]}})";

std::string error_of(const std::string& text) {
  try {
    (void)parse_task(text, "t.json");
  } catch (const std::invalid_argument& e) {
    return e.what();
  }
  return "no error";
}

std::string with_dimension(const std::string& value) {
  std::string text = kPlanar;
  text.replace(text.find('2'), 1, value);
  return text;
}

TEST(TaskFile, ReadsWhatItWrites) {
  const testing::TempDir dir;
  Task task = parse_task(kPlanar, "t.json");
  EXPECT_EQ(task.dimension, 2);
  EXPECT_EQ(task.start[1], Eigen::Vector2d(10, 0));
  task.objects.push_back({"cup", Eigen::Vector2d(1, 2), Eigen::Quaterniond::Identity()});
  write_task(task, dir / "t.json");
  const Task again = read_task(dir / "t.json");
  EXPECT_EQ(again.dimension, 2);
  EXPECT_EQ(again.end[0], task.end[0]);
  ASSERT_EQ(again.objects.size(), 1U);
  EXPECT_EQ(again.objects[0].name, "cup");
  EXPECT_EQ(again.objects[0].position, task.objects[0].position);
}

// The dimension as a float was truncated (2.5 read as 2, silently), and one beyond int's range
// was undefined behaviour (UBSan: "outside the range of representable values of type 'int'").
TEST(TaskFile, TheDimensionIsAnIntegerInRange) {
  for (const std::string bad : {"2.5", "3e200", "0", "17", "-1", "\"2\"", "true", "[2]",
                                "33333333333333333333333333333333333333333"}) {
    EXPECT_EQ(error_of(with_dimension(bad)), "t.json: dimension must be an integer in [1, 16]")
        << bad;
  }
}

TEST(TaskFile, RefusesMalformedFieldsNamingThem) {
  EXPECT_NE(error_of("{").find("t.json: "), std::string::npos);
  EXPECT_NE(error_of(R"({"dimension": 2})").find("t.json: "), std::string::npos);
  std::string text = kPlanar;
  text.replace(text.find("[10, 0]"), 7, "[10]");
  EXPECT_EQ(error_of(text), "t.json: start.right: expected 2 numbers");
  text = kPlanar;
  text.replace(text.find("[10, 0]"), 7, "[10, \"x\"]");
  EXPECT_EQ(error_of(text), "t.json: start.right: not a number");
  text = kPlanar;
  text.insert(text.size() - 1, R"(, "objects": [{"name": "cup", "position": [1, 2],
                                   "orientation": [0, 0, 0, 2]}])");
  EXPECT_EQ(error_of(text),
            "t.json: object cup orientation is not a unit quaternion [qx, qy, qz, qw]");
}

}  // namespace
}  // namespace birp::offline
