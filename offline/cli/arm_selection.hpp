#pragma once

#include <string>
#include <vector>

#include <birp/curi_arms.hpp>

#include "arguments.hpp"

namespace birp::cli {

using ArmChain = SerialChain<double, curi::kArmJoints>;
using JointAngles = Vec<double, curi::kArmJoints>;

// Which of CURI's arms `birp fk` and `birp ik` work on, as configured, and the frame their poses
// are written in: CURI's base (the floor frame) or the arm's own Panda link0.
struct ArmSelection {
  curi::Side side = curi::Side::Left;
  std::string description;  // "left arm, mount v2, torso 0,0,0 rad, tool tcp"
  bool in_link0 = false;
  ArmChain chain;  // chain.base is the arm's link0 in CURI's base frame
};

// --arm, --mount, --torso, --tool, --frame and --json, with their help.
[[nodiscard]] std::vector<OptionSpec> arm_selection_options();

// The selection the options ask for; UsageError naming the option when they are not valid
// (a torso angle outside its joint's range names that joint).
[[nodiscard]] ArmSelection read_arm_selection(const Arguments& args);
// The same for `side`, whatever --arm says (for a command that works on both arms).
[[nodiscard]] ArmSelection read_arm_selection(const Arguments& args, curi::Side side);

// "ready" (the arm's ready posture) or seven angles in rad, each within its joint's limits.
[[nodiscard]] JointAngles read_joint_angles(const Arguments& args, const std::string& option,
                                            const ArmSelection& arm);

// A pose in CURI's base frame as the selection's frame sees it, and back.
[[nodiscard]] RigidTransform<double> to_selected_frame(const ArmSelection& arm,
                                                       const RigidTransform<double>& in_base);
[[nodiscard]] RigidTransform<double> to_base_frame(const ArmSelection& arm,
                                                   const RigidTransform<double>& in_frame);

}  // namespace birp::cli
