#pragma once

#include <cstdio>
#include <drivers/arm_config.hpp>
#include <drivers/simulated_arm.hpp>
#include <string>

#include <birp/curi_arms.hpp>

namespace birp::testing {

// The simulated arm the tests talk to: CURI's left-arm joint limits (libbirp's transcription of
// the robot description), CURI's default scaling and node IDs, each joint starting mid-range.
// The simulator takes limits as configuration so that drivers stay independent of libbirp.
inline drivers::SimulatedArmConfig curi_simulated_arm() {
  const drivers::ArmConfig arm = drivers::curi_arm_config();
  drivers::SimulatedArmConfig config;
  config.joint_count = arm.joint_count;
  config.first_node = arm.joints[0].node_id;
  for (std::size_t i = 0; i < config.joint_count; ++i) {
    const JointDescription& joint = curi::kLeftArm[i];
    drivers::SimulatedJoint& sim = config.joints[i];
    sim.scaling = arm.joints[i].scaling;
    sim.min_position = joint.lower;
    sim.max_position = joint.upper;
    sim.max_velocity = joint.velocity;
    sim.initial_position = 0.5 * (joint.lower + joint.upper);
  }
  return config;
}

// The same limits as birp-sim-arm's --limits file; false if the file cannot be written.
inline bool write_curi_limits(const std::string& path) {
  std::FILE* file = std::fopen(path.c_str(), "w");
  if (file == nullptr) return false;
  const drivers::SimulatedArmConfig config = curi_simulated_arm();
  std::fprintf(file, "min,max,max_velocity,initial\n");
  for (std::size_t i = 0; i < config.joint_count; ++i) {
    const drivers::SimulatedJoint& j = config.joints[i];
    std::fprintf(file, "%.17g,%.17g,%.17g,%.17g\n", j.min_position, j.max_position, j.max_velocity,
                 j.initial_position);
  }
  return std::fclose(file) == 0;
}

}  // namespace birp::testing
