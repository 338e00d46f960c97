#include "joint_limits_csv.hpp"

#include <array>
#include <drivers/bounded_file.hpp>
#include <span>
#include <sstream>

#include "tool_support.hpp"

namespace birp::drivers::tools {

bool read_joint_limits(const char* path, SimulatedArmConfig& config, std::string& error) {
  std::string text;
  return read_bounded_file(path, kMaxJointLimitsBytes, text, error) &&
         parse_joint_limits(text, path, config, error);
}

bool parse_joint_limits(std::string_view text, const std::string& source,
                        SimulatedArmConfig& config, std::string& error) {
  std::istringstream file{std::string(text)};
  std::string line;
  std::array<SimulatedJoint, kMaxJoints> joints = config.joints;
  std::size_t joint = 0;
  for (int number = 1; std::getline(file, line); ++number) {
    if (!line.empty() && line.back() == '\r') line.pop_back();
    if (line.empty() || line.rfind("min", 0) == 0) continue;  // blank lines, the header
    const std::string where = source + ":" + std::to_string(number) + ": ";
    std::array<double, 4> v{};
    const bool four = parse_csv_numbers(line, v);
    const bool three = !four && parse_csv_numbers(line, std::span(v).first(3));
    if (!four && !three) {
      error = where + "expected min,max,max_velocity[,initial]";
      return false;
    }
    if (joint == config.joint_count) {
      error = where + "more than " + std::to_string(config.joint_count) + " joints";
      return false;
    }
    if (!(v[0] < v[1])) {
      error = where + "min is not below max";
      return false;
    }
    if (!(v[2] > 0.0)) {
      error = where + "max_velocity is not above zero";
      return false;
    }
    if (!four) v[3] = 0.5 * (v[0] + v[1]);
    if (!(v[0] <= v[3] && v[3] <= v[1])) {
      error = where + "the initial position is outside [min, max]";
      return false;
    }
    SimulatedJoint& j = joints[joint++];
    j.min_position = v[0];
    j.max_position = v[1];
    j.max_velocity = v[2];
    j.initial_position = v[3];
  }
  if (joint != config.joint_count) {
    error = source + " has " + std::to_string(joint) + " joints, expected " +
            std::to_string(config.joint_count);
    return false;
  }
  config.joints = joints;
  return true;
}

}  // namespace birp::drivers::tools
