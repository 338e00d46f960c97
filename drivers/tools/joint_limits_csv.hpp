#pragma once

#include <cstddef>
#include <drivers/simulated_arm.hpp>
#include <string>
#include <string_view>

namespace birp::drivers::tools {

// birp-sim-arm's joint limits file: CSV, an optional header line starting with "min", then one
// line per joint `min,max,max_velocity[,initial]` (rad, rad/s; initial defaults to mid-range).
// A few lines per joint: anything near this bound is not a limits file.
inline constexpr std::size_t kMaxJointLimitsBytes = 64 * 1024;

// Fills config.joints[0, config.joint_count); false with a message naming the line for a bad
// number, min not below max, a velocity not above zero, an initial position outside the range,
// or a joint count other than config.joint_count; also for what is not a regular file of at most
// kMaxJointLimitsBytes.
[[nodiscard]] bool read_joint_limits(const char* path, SimulatedArmConfig& config,
                                     std::string& error);
// The same from the file's text; `source` names it in messages.
[[nodiscard]] bool parse_joint_limits(std::string_view text, const std::string& source,
                                      SimulatedArmConfig& config, std::string& error);

}  // namespace birp::drivers::tools
