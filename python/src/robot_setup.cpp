#include "robot_setup.hpp"

#include <offline/arm_pose.hpp>
#include <pybind11/pybind11.h>

namespace birp::python {

namespace py = pybind11;

namespace {

template <typename T>
T one_of(const std::string& what, const std::string& name,
         std::initializer_list<std::pair<const char*, T>> choices) {
  std::string names;
  for (const auto& [choice, value] : choices) {
    if (name == choice) return value;
    names.append(names.empty() ? "" : ", ").append(choice);
  }
  throw py::value_error(what + ": '" + name + "' is not one of " + names);
}

}  // namespace

runtime::CuriArmSetup robot_setup(const std::string& mount, const std::array<double, 3>& torso,
                                  const std::string& tool) {
  runtime::CuriArmSetup setup;
  setup.torso = {torso[0], torso[1], torso[2]};
  if (const std::string problem = offline::torso_range_problem(setup.torso); !problem.empty()) {
    throw py::value_error("torso: " + problem);
  }
  setup.mount = one_of<curi::ArmMount>("mount", mount,
                                       {{"v2", curi::ArmMount::V2}, {"v1", curi::ArmMount::V1}});
  setup.tool = one_of<curi::Tool>(
      "tool", tool,
      {{"flange", curi::Tool::Flange}, {"hand", curi::Tool::Hand}, {"tcp", curi::Tool::HandTcp}});
  return setup;
}

curi::Side side_named(const std::string& what, const std::string& name) {
  return one_of<curi::Side>(what, name, {{"left", curi::Side::Left}, {"right", curi::Side::Right}});
}

}  // namespace birp::python
