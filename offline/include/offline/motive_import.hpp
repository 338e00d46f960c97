#pragma once

#include <offline/demonstration.hpp>
#include <offline/motive_take.hpp>
#include <offline/robot_mapping.hpp>
#include <string>
#include <vector>

namespace birp::offline {

struct MotiveObject {
  std::string body;  // the rigid body's name in the take
  std::string name;  // the object's name in the demonstrations
};

struct MotiveImportOptions {
  std::string left;  // rigid body of the left hand
  std::string right;
  std::vector<MotiveObject> objects;
  RobotMapping mapping{y_up_to_z_up(), Eigen::Vector3d::Zero()};
  double max_gap = 0.1;  // s: occlusions up to this long are interpolated, longer ones refused
};

// "BODY" or "BODY=NAME" (`birp import --object`): the object's name is NAME or the body's default.
[[nodiscard]] MotiveObject parse_motive_object(const std::string& spec);
// The rigid bodies the options name: left, right, then the objects.
[[nodiscard]] std::vector<std::string> motive_bodies(const MotiveImportOptions& options);

// The object name a body gets by default: lower case, other characters than letters and digits
// replaced by '_' ("Box" -> "box", "Cup 2" -> "cup_2").
[[nodiscard]] std::string object_name_for(const std::string& body);

// The whole take as one demonstration in the robot frame: metres, the mapping applied, short
// occlusions interpolated (positions linearly, orientations by slerp), quaternion signs made
// continuous (q and -q are the same rotation). Throws std::invalid_argument naming the body and
// the frames of an occlusion longer than max_gap or touching the take's first or last frame.
[[nodiscard]] DemonstrationSet import_motive(const MotiveTake& take,
                                             const MotiveImportOptions& options);

struct TimeRange {
  double begin = 0.0;  // s
  double end = 0.0;
};

// "0:2.5,3.1:7.5" (seconds); throws std::invalid_argument.
[[nodiscard]] std::vector<TimeRange> parse_time_ranges(const std::string& text);

// The automatic split into demonstrations: the demonstrator rests between them. A rest is a
// stretch of at least min_rest seconds in which both hands move slower than rest_speed (speeds
// smoothed over `smoothing` seconds); each motion between rests becomes one demonstration,
// extended by `margin` into the rests around it (at most halfway, so that segments never
// overlap), and kept if at least min_length long.
struct RestRule {
  double rest_speed = 0.05;  // m/s
  double min_rest = 0.4;     // s
  double smoothing = 0.1;    // s
  double margin = 0.1;       // s
  double min_length = 0.5;   // s
};
[[nodiscard]] std::vector<TimeRange> find_motion_segments(const Demonstration& take,
                                                          const RestRule& rule);

// One demonstration per range (time rebased to start at 0, ids 0, 1, ...). Throws
// std::invalid_argument for a range outside the take, reversed, or holding fewer than 2 samples.
[[nodiscard]] DemonstrationSet split_demonstrations(const DemonstrationSet& take,
                                                    const std::vector<TimeRange>& ranges);

// A take imported as one demonstration, split as `segments` says: "auto" (at rests, by `rule`)
// or time ranges ("0:2.5,3.1:7.5"). Throws std::runtime_error when "auto" finds no motion.
struct SegmentedTake {
  DemonstrationSet set;
  std::vector<TimeRange> ranges;
};
[[nodiscard]] SegmentedTake segment_take(const DemonstrationSet& take, const std::string& segments,
                                         const RestRule& rule);

}  // namespace birp::offline
