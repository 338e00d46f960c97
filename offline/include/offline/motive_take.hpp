#pragma once

#include <filesystem>
#include <map>
#include <string>
#include <string_view>
#include <vector>

#include <Eigen/Core>

namespace birp::offline {

// The rigid bodies of an OptiTrack Motive CSV export (format 1.2x), as written: Motive's global
// frame, the file's length unit, quaternions (x, y, z, w).
struct MotiveTake {
  std::string source;
  std::map<std::string, std::string> info;  // line 1's key/value pairs
  double frame_rate = 0.0;                  // Hz, the export frame rate
  std::string length_units;                 // as written ("Millimeters", ...)
  double metres_per_unit = 1.0;
  std::vector<std::string> rigid_bodies;  // every rigid body in the file, in column order
  std::vector<long> frame;                // frame numbers of the data rows
  // Seconds since the first row, frame / frame_rate: Motive 1.23 writes the time column
  // truncated to milliseconds (steps of 8 and 9 ms at 120 Hz), so it is only checked.
  std::vector<double> time;
  // The requested bodies: per frame qx qy qz qw px py pz; NaN where the cells are empty (the
  // body was occluded).
  std::map<std::string, Eigen::Matrix<double, 7, Eigen::Dynamic>> samples;
};

// Parses the take, reading the data columns of `bodies` only (other columns may hold anything).
// The header rows are found by their content, not counted (newer Motive versions add a `Parent`
// row). Throws std::invalid_argument with the file, line, column and body at fault: not a
// Motive export, rotation type other than quaternion, unknown length units, a missing body,
// a truncated file (short rows, or fewer rows than the header's frame count), garbage cells,
// time going backwards or disagreeing with the frame rate.
[[nodiscard]] MotiveTake read_motive_take(const std::filesystem::path& path,
                                          const std::vector<std::string>& bodies);
// The same from the file's bytes; `source` names them in messages.
[[nodiscard]] MotiveTake parse_motive_take(std::string_view bytes, const std::string& source,
                                           const std::vector<std::string>& bodies);

}  // namespace birp::offline
