#include <numbers>
#include <offline/motive_import.hpp>
#include <offline/synthetic_demonstrations.hpp>

#include <gtest/gtest.h>

namespace birp::offline {
namespace {

// A take of several pouring demonstrations (the hands never pause within one) with the hands at
// rest for `rest` seconds between them (and before and after).
DemonstrationSet take_with_rests(int demos, double rest) {
  const DemonstrationSet source = pouring_demonstrations(demos, 9);
  DemonstrationSet take = source;
  take.demos.assign(1, Demonstration{});
  Demonstration& whole = take.demos[0];
  whole.objects.resize(1);
  const auto append = [&](const Demonstration& d, Eigen::Index t, double time) {
    whole.time.push_back(time);
    for (std::size_t h = 0; h < 2; ++h) {
      BodyTrack& track = whole.arm[h];
      track.position.conservativeResize(3, track.position.cols() + 1);
      track.position.col(track.position.cols() - 1) = d.arm[h].position.col(t);
      track.orientation.push_back(d.arm[h].orientation[static_cast<std::size_t>(t)]);
    }
    BodyTrack& box = whole.objects[0];
    box.position.conservativeResize(3, box.position.cols() + 1);
    box.position.col(box.position.cols() - 1) = d.objects[0].position.col(t);
    box.orientation.push_back(d.objects[0].orientation[static_cast<std::size_t>(t)]);
  };
  double time = 0.0;
  const auto hold = [&](const Demonstration& d, Eigen::Index t) {
    for (int i = 0; i < static_cast<int>(rest * 100); ++i, time += 0.01)
      append(d, t, time);
  };
  for (const Demonstration& d : source.demos) {
    hold(d, 0);
    for (Eigen::Index t = 0; t < static_cast<Eigen::Index>(d.samples()); ++t, time += 0.01)
      append(d, t, time);
    hold(d, static_cast<Eigen::Index>(d.samples()) - 1);
  }
  validate(take);
  return take;
}

TEST(MotionSegments, FindsTheDemonstrationsBetweenRests) {
  const DemonstrationSet take = take_with_rests(3, 1.0);
  const std::vector<TimeRange> segments = find_motion_segments(take.demos[0], RestRule{});
  ASSERT_EQ(segments.size(), 3U);
  // Each demonstration lasts 3 s +- 10 % and is separated from the next by 2 s of rest; the
  // segments hold it with the 0.1 s margin (and the slow starts and ends of min-jerk motions).
  const DemonstrationSet source = pouring_demonstrations(3, 9);
  double begin = 1.0;
  for (std::size_t i = 0; i < 3; ++i) {
    const double duration = source.demos[i].duration();
    EXPECT_NEAR(segments[i].begin, begin, 0.35) << i;
    EXPECT_NEAR(segments[i].end - segments[i].begin, duration, 0.6) << i;
    begin += duration + 2.01;
  }
  const DemonstrationSet split = split_demonstrations(take, segments);
  ASSERT_EQ(split.demos.size(), 3U);
  EXPECT_EQ(split.demos[1].id, 1);
  EXPECT_EQ(split.demos[1].time.front(), 0.0);
  EXPECT_EQ(split.object_names, take.object_names);
}

TEST(MotionSegments, ShortPausesDoNotSplit) {
  const DemonstrationSet take = take_with_rests(2, 0.15);  // 0.3 s between, below min_rest
  EXPECT_EQ(find_motion_segments(take.demos[0], RestRule{}).size(), 1U);
}

// A margin wider than half a rest extended both neighbours into each other: segments overlapped
// and the samples in between became part of two demonstrations.
TEST(MotionSegments, MarginsNeverMakeSegmentsOverlap) {
  const DemonstrationSet take = take_with_rests(3, 0.5);  // 1 s between the motions
  RestRule rule;
  rule.margin = 0.7;
  const std::vector<TimeRange> segments = find_motion_segments(take.demos[0], rule);
  ASSERT_GE(segments.size(), 3U);
  for (std::size_t i = 1; i < segments.size(); ++i)
    EXPECT_LE(segments[i - 1].end, segments[i].begin) << i;
}

TEST(MotionSegments, RefusesRangesOutsideTheTake) {
  const DemonstrationSet take = take_with_rests(1, 0.5);
  EXPECT_THROW((void)split_demonstrations(take, {{2.0, 1.0}}), std::invalid_argument);
  EXPECT_THROW((void)split_demonstrations(take, {{0.0, 100.0}}), std::invalid_argument);
  EXPECT_THROW((void)split_demonstrations(take, {{1.0, 1.005}}), std::invalid_argument);
  EXPECT_EQ(parse_time_ranges("0:2.5, 3:7.5").size(), 2U);
  EXPECT_THROW((void)parse_time_ranges("0-2.5"), std::invalid_argument);
}

TEST(RobotMapping, TurnsMotivesYUpIntoZUp) {
  const Eigen::Matrix3d r = y_up_to_z_up();
  EXPECT_LT((r * r.transpose() - Eigen::Matrix3d::Identity()).norm(), 1e-15);
  EXPECT_DOUBLE_EQ(r.determinant(), 1.0);
  EXPECT_EQ(r * Eigen::Vector3d::UnitY(), Eigen::Vector3d::UnitZ());
  EXPECT_EQ(parse_rotation("yup-to-zup"), r);
  EXPECT_EQ(parse_rotation("identity"), Eigen::Matrix3d::Identity());
  // The authors' example: -90 degrees about y.
  const Eigen::Matrix3d authors = parse_rotation("y:-90");
  EXPECT_LT((authors * Eigen::Vector3d::UnitX() - Eigen::Vector3d::UnitZ()).norm(), 1e-15);
  // Steps apply in order to capture coordinates: x:90 first, then z:90.
  const Eigen::Matrix3d two = parse_rotation("x:90,z:90");
  const Eigen::Matrix3d expected =
      (Eigen::AngleAxisd(std::numbers::pi / 2, Eigen::Vector3d::UnitZ()) *
       Eigen::AngleAxisd(std::numbers::pi / 2, Eigen::Vector3d::UnitX()))
          .toRotationMatrix();
  EXPECT_LT((two - expected).norm(), 1e-15);
  EXPECT_THROW((void)parse_rotation("w:10"), std::invalid_argument);
  EXPECT_THROW((void)parse_rotation("y90"), std::invalid_argument);
}

// Orientations are mapped consistently with positions: a body-fixed point ends up where the
// mapped pose puts it.
TEST(RobotMapping, MapsOrientationsWithThePositions) {
  const RobotMapping mapping{parse_rotation("x:30,y:-90"), Eigen::Vector3d(0.95, 0, -0.2)};
  const Eigen::Quaterniond body(Eigen::AngleAxisd(0.7, Eigen::Vector3d(1, 2, 3).normalized()));
  const Eigen::Vector3d where(0.1, 0.8, 0.3);
  const Eigen::Vector3d marker(0.05, -0.02, 0.01);  // in the body's frame
  const Eigen::Vector3d mapped_marker = mapping.position(where + body * marker);
  const Eigen::Vector3d from_pose = mapping.position(where) + mapping.orientation(body) * marker;
  EXPECT_LT((mapped_marker - from_pose).norm(), 1e-15);
}

TEST(ObjectNames, AreMadeValidFromBodyNames) {
  EXPECT_EQ(object_name_for("Box"), "box");
  EXPECT_EQ(object_name_for("Cup 2"), "cup_2");
  EXPECT_EQ(object_name_for("2nd"), "o_2nd");
  EXPECT_TRUE(is_valid_object_name(object_name_for("Rigid Body-3")));
}

}  // namespace
}  // namespace birp::offline
