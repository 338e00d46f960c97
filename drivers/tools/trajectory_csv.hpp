#pragma once

#include <cstddef>
#include <drivers/leader_pose.hpp>
#include <string>
#include <string_view>
#include <vector>

namespace birp::drivers::tools {

// The leader trajectory file birp-leader streams, kept in this one reader so that the format can
// be switched later: CSV with the header `time,x,y,z,qx,qy,qz,qw`, then one sample per line in
// SI units (s, m, unit quaternion), times strictly increasing.
struct TrajectorySample {
  double time = 0.0;
  LeaderPose pose;
};

// A trajectory file's bound: 64 MiB, about an hour of 100 Hz samples at full precision (8 numbers
// of up to 17 digits: some 160 bytes a line).
inline constexpr std::size_t kMaxTrajectoryBytes = std::size_t{64} << 20U;

// False with a message naming the line for a missing file, a wrong header, a bad number, a
// non-increasing time, a quaternion far from unit length, or fewer than one sample; also for
// what is not a regular file of at most kMaxTrajectoryBytes.
[[nodiscard]] bool read_trajectory_csv(const char* path, std::vector<TrajectorySample>& samples,
                                       std::string& error);
// The same from the file's text; `source` names it in messages.
[[nodiscard]] bool parse_trajectory_csv(std::string_view text, const std::string& source,
                                        std::vector<TrajectorySample>& samples, std::string& error);

// The pose at time t (clamped to the file's span): positions linear, orientations normalised
// linear interpolation along the shorter arc.
[[nodiscard]] LeaderPose sample_trajectory(const std::vector<TrajectorySample>& samples, double t);

}  // namespace birp::drivers::tools
