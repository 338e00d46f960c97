#pragma once

#include <array>
#include <runtime/curi_controller.hpp>
#include <string>

namespace birp::python {

// How CURI is built and what its hands hold, as `birp fk`/`birp ik` name it (mount v2|v1, the
// torso's three actuated angles in rad, tool flange|hand|tcp); ValueError naming the argument.
[[nodiscard]] runtime::CuriArmSetup robot_setup(const std::string& mount,
                                                const std::array<double, 3>& torso,
                                                const std::string& tool);

// "left" or "right"; ValueError naming `what` otherwise.
[[nodiscard]] curi::Side side_named(const std::string& what, const std::string& name);

}  // namespace birp::python
