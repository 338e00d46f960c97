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
const std::string kPoses =
    R"({"dimension": 3, "start": {"left": [0.6, 0.2, 1], "right": [0.6, -0.2, 1]},
        "end": {"left": [0.8, 0, 1], "right": [0.8, -0.1, 1.1]},
        "start_orientation": {"left": [0, 0, 0.6, 0.8], "right": [0, 0, 0, 1]},
        "end_orientation": {"left": [0, 0, 0, -1], "right": [0.6, 0, 0, 0.8]}})";

// The hands' orientations of a pose model's task: read, written back, and refused when only one
// of the two is given, not unit, or for a 2-D task.
TEST(TaskFile, HandOrientationsComeTogether) {
  const Task task = parse_task(kPoses, "t.json");
  ASSERT_TRUE(task.has_hand_orientation);
  EXPECT_TRUE(task.start_orientation[0].isApprox(Eigen::Quaterniond(0.8, 0, 0, 0.6)));
  EXPECT_TRUE(task.end_orientation[1].isApprox(Eigen::Quaterniond(0.8, 0.6, 0, 0)));
  const Task again = parse_task(task_json(task), "again.json");
  ASSERT_TRUE(again.has_hand_orientation);
  for (std::size_t h = 0; h < 2; ++h) {
    EXPECT_TRUE(again.start_orientation[h].isApprox(task.start_orientation[h]));
    EXPECT_TRUE(again.end_orientation[h].isApprox(task.end_orientation[h]));
  }
  EXPECT_FALSE(parse_task(kPlanar, "t.json").has_hand_orientation);
  EXPECT_EQ(task_json(parse_task(kPlanar, "t.json")).find("orientation"), std::string::npos);

  std::string one = kPoses;
  one.erase(one.rfind(',', one.find(R"("end_orientation")")));
  one += "}";
  EXPECT_NE(error_of(one).find("start_orientation and end_orientation come together"),
            std::string::npos)
      << error_of(one);
  std::string stretched = kPoses;
  stretched.replace(stretched.find("0, 0, 0.6, 0.8"), 14, "0, 0, 0.6, 0.9");
  EXPECT_NE(error_of(stretched).find("start_orientation.left is not a unit quaternion"),
            std::string::npos)
      << error_of(stretched);
  std::string planar = kPlanar;
  planar.insert(planar.rfind('}'),
                R"(, "start_orientation": {"left": [0, 0, 0, 1], "right": [0, 0, 0, 1]},
                   "end_orientation": {"left": [0, 0, 0, 1], "right": [0, 0, 0, 1]})");
  EXPECT_NE(error_of(planar).find("hand orientations need dimension 3"), std::string::npos)
      << error_of(planar);
}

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
