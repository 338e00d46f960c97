#include "trajectory_csv.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <drivers/bounded_file.hpp>
#include <sstream>

#include "tool_support.hpp"

namespace birp::drivers::tools {

bool read_trajectory_csv(const char* path, std::vector<TrajectorySample>& samples,
                         std::string& error) {
  std::string text;
  return read_bounded_file(path, kMaxTrajectoryBytes, text, error) &&
         parse_trajectory_csv(text, path, samples, error);
}

bool parse_trajectory_csv(std::string_view text, const std::string& source,
                          std::vector<TrajectorySample>& samples, std::string& error) {
  std::istringstream file{std::string(text)};
  std::string line;
  std::getline(file, line);
  if (!line.empty() && line.back() == '\r') line.pop_back();
  if (line != "time,x,y,z,qx,qy,qz,qw") {
    error = source + ":1: the header must be time,x,y,z,qx,qy,qz,qw";
    return false;
  }
  std::vector<TrajectorySample> read;
  for (int number = 2; std::getline(file, line); ++number) {
    if (line.empty() || line == "\r") continue;
    std::array<double, 8> v{};
    const std::string where = source + ":" + std::to_string(number) + ": ";
    if (!parse_csv_numbers(line, v)) {
      error = where + "expected 8 numbers";
      return false;
    }
    const double norm = std::sqrt(v[4] * v[4] + v[5] * v[5] + v[6] * v[6] + v[7] * v[7]);
    if (std::abs(norm - 1.0) > 1e-3) {
      error = where + "the quaternion is not of unit length";
      return false;
    }
    if (!read.empty() && !(v[0] > read.back().time)) {
      error = where + "time does not increase";
      return false;
    }
    read.push_back(
        {v[0], {{v[1], v[2], v[3]}, {v[4] / norm, v[5] / norm, v[6] / norm, v[7] / norm}}});
  }
  if (read.empty()) {
    error = source + ": no samples";
    return false;
  }
  samples = std::move(read);
  return true;
}

LeaderPose sample_trajectory(const std::vector<TrajectorySample>& samples, double t) {
  if (t <= samples.front().time) return samples.front().pose;
  if (t >= samples.back().time) return samples.back().pose;
  const auto after =
      std::upper_bound(samples.begin(), samples.end(), t,
                       [](double v, const TrajectorySample& s) { return v < s.time; });
  const TrajectorySample& b = *after;
  const TrajectorySample& a = *(after - 1);
  const double u = (t - a.time) / (b.time - a.time);
  LeaderPose pose;
  for (std::size_t i = 0; i < 3; ++i) {
    pose.position[i] = a.pose.position[i] + u * (b.pose.position[i] - a.pose.position[i]);
  }
  double dot = 0.0;
  for (std::size_t i = 0; i < 4; ++i)
    dot += a.pose.orientation[i] * b.pose.orientation[i];
  const double sign = dot < 0.0 ? -1.0 : 1.0;
  double norm = 0.0;
  for (std::size_t i = 0; i < 4; ++i) {
    pose.orientation[i] = (1.0 - u) * a.pose.orientation[i] + u * sign * b.pose.orientation[i];
    norm += pose.orientation[i] * pose.orientation[i];
  }
  for (double& q : pose.orientation)
    q /= std::sqrt(norm);
  return pose;
}

}  // namespace birp::drivers::tools
