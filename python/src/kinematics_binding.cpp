// birp.fk and birp.ik: CURI's arms by the robot description and the solver the runtime runs.
#include <offline/arm_pose.hpp>
#include <offline/text_fields.hpp>
#include <pybind11/stl.h>

#include <birp/inverse_kinematics.hpp>

#include "bindings.hpp"
#include "numpy_arrays.hpp"
#include "robot_setup.hpp"
#include "status_error.hpp"

namespace birp::python {

namespace py = pybind11;
using ArmChain = SerialChain<double, curi::kArmJoints>;
using JointAngles = Vec<double, curi::kArmJoints>;

namespace {

// The arm as `birp fk`/`birp ik`'s --arm, --mount, --torso, --tool, --frame select it.
struct ArmSetup {
  curi::Side side;
  ArmChain chain;
  bool in_link0;
};

ArmSetup arm_setup(const std::string& arm, const std::string& mount,
                   const std::array<double, 3>& torso, const std::string& tool,
                   const std::string& frame) {
  if (frame != "base" && frame != "link0") {
    throw py::value_error("frame: '" + frame + "' is not one of base, link0");
  }
  ArmSetup setup{side_named("arm", arm), {}, frame == "link0"};
  const runtime::CuriArmSetup robot = robot_setup(mount, torso, tool);
  check(curi::make_arm_chain<double>(setup.side, robot.torso, robot.mount, robot.tool, setup.chain),
        "CURI's arm description");
  return setup;
}

JointAngles joints_from(const py::object& q, const std::string& name, const ArmSetup& arm) {
  if (py::isinstance<py::str>(q) && q.cast<std::string>() == "ready") {
    return curi::ready_posture<double>(arm.side);
  }
  const JointAngles angles = vector_from(q, name, curi::kArmJoints);
  if (const std::string problem = offline::joint_range_problem(arm.chain, angles);
      !problem.empty()) {
    throw py::value_error(name + ": " + problem);
  }
  return angles;
}

py::dict pose_dict(const RigidTransform<double>& pose) {
  const Eigen::Quaterniond q = offline::canonical_quaternion(pose.rotation);
  return py::dict(py::arg("position") = array_of(pose.translation),
                  py::arg("quaternion") = array_of(q.coeffs()),
                  py::arg("rotation") = rows_of(pose.rotation.transpose()));
}

py::dict fk(const py::object& q, const std::string& arm, const std::string& mount,
            const std::array<double, 3>& torso, const std::string& tool, const std::string& frame) {
  const ArmSetup setup = arm_setup(arm, mount, torso, tool, frame);
  RigidTransform<double> pose;
  check(forward_kinematics(setup.chain, joints_from(q, "q", setup), pose), "forward kinematics");
  return pose_dict(setup.in_link0 ? setup.chain.base.inverse() * pose : pose);
}

py::dict ik(const py::object& position, const py::object& quaternion, const std::string& arm,
            const py::object& seed, int iterations, bool best_effort, const std::string& mount,
            const std::array<double, 3>& torso, const std::string& tool, const std::string& frame) {
  const ArmSetup setup = arm_setup(arm, mount, torso, tool, frame);
  if (iterations < 1 || iterations > offline::kMaxIkIterations) {
    throw py::value_error("iterations must be in [1, " + std::to_string(offline::kMaxIkIterations) +
                          "]");
  }
  RigidTransform<double> target_pose;
  target_pose.translation = vector_from(position, "position", 3);
  const bool constrain = !quaternion.is_none();
  if (constrain) {
    const Eigen::Vector4d xyzw = vector_from(quaternion, "quaternion", 4);
    if (std::abs(xyzw.norm() - 1.0) > offline::kQuaternionNormTolerance) {
      throw py::value_error("quaternion: its norm is " + offline::format_number(xyzw.norm()) +
                            ", not 1 (x, y, z, w)");
    }
    target_pose.rotation =
        Eigen::Quaterniond(xyzw[3], xyzw[0], xyzw[1], xyzw[2]).normalized().toRotationMatrix();
  }
  const RigidTransform<double> in_base =
      setup.in_link0 ? setup.chain.base * target_pose : target_pose;
  const IkTarget<double> target{in_base.translation, in_base.rotation, constrain};
  IkOptions<double, curi::kArmJoints> options;
  options.max_iterations = iterations;
  options.posture = joints_from(seed, "seed", setup);
  options.use_posture = true;
  IkResult<double, curi::kArmJoints> result;
  const Status s = solve_ik(setup.chain, target, options.posture, options, result);
  if (s == Status::Unreachable && !best_effort) {
    throw StatusError(s, "the pose is out of reach: the closest posture found is " +
                             offline::describe_ik_error(result.position_error,
                                                        result.orientation_error, constrain) +
                             " away (best_effort=True returns it)");
  }
  if (s != Status::Unreachable) check(s, "inverse kinematics");
  return py::dict(py::arg("q") = array_of(result.q), py::arg("converged") = is_ok(s),
                  py::arg("position_error") = result.position_error,
                  py::arg("orientation_error") = result.orientation_error,
                  py::arg("iterations") = result.iterations);
}

}  // namespace

void bind_kinematics(py::module_& m) {
  const std::array<double, 3> upright{0.0, 0.0, 0.0};
  m.def("fk", &fk, py::arg("q"), py::kw_only(), py::arg("arm") = "left", py::arg("mount") = "v2",
        py::arg("torso") = upright, py::arg("tool") = "tcp", py::arg("frame") = "base",
        "`birp fk`: the tool's pose for joint angles q (7,) or 'ready': a dict of position (3,),\n"
        "quaternion (4,: x, y, z, w with w >= 0) and rotation (3, 3), in CURI's base frame or\n"
        "the arm's link0. Angles outside the joints' limits raise ValueError.");
  m.def("ik", &ik, py::arg("position"), py::arg("quaternion") = py::none(), py::kw_only(),
        py::arg("arm") = "left", py::arg("seed") = "ready", py::arg("iterations") = 500,
        py::arg("best_effort") = false, py::arg("mount") = "v2", py::arg("torso") = upright,
        py::arg("tool") = "tcp", py::arg("frame") = "base",
        "`birp ik`: joint angles that put the tool at position (3,) and, when given, orientation\n"
        "quaternion (4,: x, y, z, w), by the runtime's solver (damped least squares within the\n"
        "joint limits) from `seed`. A pose out of reach raises birp.Error (status\n"
        "'Unreachable') unless best_effort, which returns the closest posture, converged False.");
}

}  // namespace birp::python
