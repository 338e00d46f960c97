#include "arm_selection.hpp"

#include <offline/arm_pose.hpp>
#include <offline/text_fields.hpp>
#include <stdexcept>

namespace birp::cli {

namespace {

std::vector<double> numbers(const Arguments& args, const std::string& option, std::size_t count) {
  try {
    return offline::parse_numbers(args.value(option), count, option);
  } catch (const std::invalid_argument& e) {
    throw UsageError(e.what());
  }
}

curi::TorsoAngles read_torso(const Arguments& args) {
  const std::vector<double> angles = numbers(args, "--torso", 3);
  const curi::TorsoAngles torso{angles[0], angles[1], angles[2]};
  if (const std::string problem = offline::torso_range_problem(torso); !problem.empty()) {
    throw UsageError("--torso: " + problem);
  }
  return torso;
}

template <typename T>
T one_of(const Arguments& args, const std::string& option,
         std::initializer_list<std::pair<const char*, T>> choices) {
  std::string names;
  for (const auto& [name, value] : choices) {
    if (args.value(option) == name) return value;
    names += (names.empty() ? "" : ", ") + std::string(name);
  }
  throw UsageError(option + ": '" + args.value(option) + "' is not one of " + names);
}

}  // namespace

std::vector<OptionSpec> arm_selection_options() {
  return {
      {"--arm", "left|right", "which of CURI's arms", "left"},
      {"--mount", "v2|v1", "the arm mount revision of the robot (docs/curi.md)", "v2"},
      {"--torso", "YAW,PITCH1,PITCH2", "the torso's actuated joints in rad, held still", "0,0,0"},
      {"--tool", "flange|hand|tcp", "the Panda flange, the hand, or the hand's tool point", "tcp"},
      {"--frame", "base|link0", "poses in CURI's base frame (the floor) or the arm's link0",
       "base"},
      {"--json", "", "print one JSON object instead of text"},
  };
}

ArmSelection read_arm_selection(const Arguments& args) {
  return read_arm_selection(
      args, one_of<curi::Side>(args, "--arm",
                               {{"left", curi::Side::Left}, {"right", curi::Side::Right}}));
}

ArmSelection read_arm_selection(const Arguments& args, curi::Side side) {
  ArmSelection arm;
  arm.side = side;
  const auto mount = one_of<curi::ArmMount>(
      args, "--mount", {{"v2", curi::ArmMount::V2}, {"v1", curi::ArmMount::V1}});
  const auto tool = one_of<curi::Tool>(
      args, "--tool",
      {{"flange", curi::Tool::Flange}, {"hand", curi::Tool::Hand}, {"tcp", curi::Tool::HandTcp}});
  arm.in_link0 = one_of<bool>(args, "--frame", {{"base", false}, {"link0", true}});
  const curi::TorsoAngles torso = read_torso(args);
  if (!is_ok(curi::make_arm_chain<double>(arm.side, torso, mount, tool, arm.chain))) {
    throw std::logic_error("CURI's arm description does not build a chain");
  }
  arm.description = std::string(side == curi::Side::Left ? "left" : "right") + " arm, mount " +
                    args.value("--mount") + ", torso " + args.value("--torso") + " rad, tool " +
                    args.value("--tool");
  return arm;
}

JointAngles read_joint_angles(const Arguments& args, const std::string& option,
                              const ArmSelection& arm) {
  if (args.value(option) == "ready") return curi::ready_posture<double>(arm.side);
  const std::vector<double> angles = numbers(args, option, curi::kArmJoints);
  JointAngles q;
  for (int i = 0; i < curi::kArmJoints; ++i)
    q[i] = angles[static_cast<std::size_t>(i)];
  if (const std::string problem = offline::joint_range_problem(arm.chain, q); !problem.empty()) {
    throw UsageError(option + ": " + problem);
  }
  return q;
}

RigidTransform<double> to_selected_frame(const ArmSelection& arm,
                                         const RigidTransform<double>& in_base) {
  return arm.in_link0 ? arm.chain.base.inverse() * in_base : in_base;
}

RigidTransform<double> to_base_frame(const ArmSelection& arm,
                                     const RigidTransform<double>& in_frame) {
  return arm.in_link0 ? arm.chain.base * in_frame : in_frame;
}

}  // namespace birp::cli
