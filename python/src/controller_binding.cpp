// birp.Controller: the runtime's controller for CURI (runtime::CuriController), stepped from
// Python for simulation and testing. The same object the robot runs, cycle for cycle.
#include <chrono>
#include <memory>
#include <offline/task.hpp>
#include <pybind11/stl.h>
#include <runtime/curi_controller.hpp>

#include "bindings.hpp"
#include "model_handle.hpp"
#include "numpy_arrays.hpp"
#include "robot_setup.hpp"
#include "status_error.hpp"
#include "task_argument.hpp"

namespace birp::python {

namespace py = pybind11;
using runtime::CuriController;

namespace {

std::uint64_t monotonic_ns() {
  return static_cast<std::uint64_t>(std::chrono::duration_cast<std::chrono::nanoseconds>(
                                        std::chrono::steady_clock::now().time_since_epoch())
                                        .count());
}

CuriController::Task controller_task(const py::object& task) {
  const offline::OfflineTask<3> frames = offline::to_task_parameters<3>(task_from(task));
  CuriController::Task out;
  if (frames.object_count > static_cast<std::size_t>(CuriController::Task::kMaxObjects)) {
    throw py::value_error("the controller takes at most " +
                          std::to_string(CuriController::Task::kMaxObjects) + " task objects");
  }
  out.start = frames.start;
  out.end = frames.end;
  std::copy_n(frames.objects.begin(), frames.object_count, out.objects.begin());
  out.object_count = frames.object_count;
  return out;
}

using Input = runtime::CycleInput<double, curi::kArmJoints>;

void set_joints(Input& input, const py::object& left, const py::object& right) {
  const std::array<const py::object*, 2> given{&left, &right};
  const char* names[] = {"left", "right"};
  for (std::size_t h = 0; h < 2; ++h) {
    input.joints[h].valid = !given[h]->is_none();
    if (input.joints[h].valid) {
      input.joints[h].position = vector_from(*given[h], names[h], curi::kArmJoints);
    }
  }
}

// The controller with its storage (a CuriController is large: on the heap here, static on the
// robot).
class PyController {
 public:
  PyController(const ModelHandle& model, const py::object& task, const std::string& mode,
               const std::string& follower, std::size_t horizon, double control_period,
               const std::string& coordination, bool refactorize_every_cycle, double stale_timeout,
               double max_leader_speed, const std::string& mount,
               const std::array<double, 3>& torso, const std::string& tool)
      : controller_(std::make_unique<CuriController>()) {
    if (model.dimension() != 3) throw py::value_error("the controller takes 3-D models");
    if (model.poses()) {
      throw py::value_error(
          "the controller runs position models, as birp-runtime does: fit with "
          "orientation='off' (a pose model is for birp.generate)");
    }
    runtime::ControllerConfig<double, curi::kArmJoints> config = runtime::curi_default_config();
    if (mode == "leader-follower") {
      config.mode = runtime::ControlMode::LeaderFollower;
    } else if (mode == "synergistic") {
      config.mode = runtime::ControlMode::Synergistic;
    } else {
      throw py::value_error("mode: '" + mode + "' (leader-follower or synergistic)");
    }
    config.follower = side_named("follower", follower) == curi::Side::Left ? Arm::Left : Arm::Right;
    config.horizon = horizon;
    config.control_period = control_period;
    const auto online = runtime::online_coordination(coordination);
    if (!online) {
      throw py::value_error("coordination: '" + coordination +
                            "' (as-fitted, relative-frames or independent)");
    }
    config.coordination = *online;
    config.refactorize_every_cycle = refactorize_every_cycle;
    config.stale_timeout = stale_timeout;
    config.max_leader_speed = max_leader_speed;
    check(runtime::make_curi_chains(robot_setup(mount, torso, tool), chains_), "CURI's arm chains");
    const BlobReport report =
        controller_->configure(model.file.bytes, controller_task(task), config, chains_);
    if (!is_ok(report.status)) {
      throw StatusError(report, std::string("configure: ") + to_string(report.status) + " (" +
                                    report.field + ")");
    }
    controller_->set_clock(&monotonic_ns);
  }

  void start(const py::object& left, const py::object& right) {
    Input input;
    set_joints(input, left, right);
    check(controller_->start(input), "start");
  }

  py::dict cycle(double now, const py::object& leader, const py::object& left,
                 const py::object& right) {
    Input input;
    input.now = now;
    if (!leader.is_none()) {
      const auto pose = leader.cast<py::dict>();
      input.leader.valid = true;
      input.leader.position = vector_from(pose["position"], "leader position", 3);
      input.leader.sequence = pose["sequence"].cast<std::uint32_t>();
      input.leader.stamp = pose.contains("stamp") ? pose["stamp"].cast<double>() : now;
      input.leader.received = pose.contains("received") ? pose["received"].cast<double>() : now;
    }
    set_joints(input, left, right);
    const auto out = controller_->cycle(input);
    const runtime::CycleEvents& e = out.events;
    py::dict result(py::arg("status") = runtime::to_string(out.status),
                    py::arg("phase") = out.phase, py::arg("compute_ns") = out.compute_ns,
                    py::arg("events") = py::dict(
                        py::arg("leader_sample_accepted") = e.leader_sample_accepted,
                        py::arg("leader_jump_rejected") = e.leader_jump_rejected,
                        py::arg("leader_non_finite_rejected") = e.leader_non_finite_rejected,
                        py::arg("leader_out_of_order_rejected") = e.leader_out_of_order_rejected,
                        py::arg("feedback_non_finite") = e.feedback_non_finite,
                        py::arg("ik_unreachable") = e.ik_unreachable,
                        py::arg("joint_limited") = e.joint_limited,
                        py::arg("quadratic_refreshed") = e.quadratic_refreshed));
    const char* names[] = {"left", "right"};
    for (std::size_t h = 0; h < 2; ++h) {
      const auto& arm = out.arm[h];
      result[names[h]] = py::dict(py::arg("active") = arm.active,
                                  py::arg("joint_targets") = array_of(arm.joint_targets),
                                  py::arg("reference") = array_of(arm.reference),
                                  py::arg("commanded") = array_of(arm.commanded));
    }
    return result;
  }

  [[nodiscard]] bool started() const { return controller_->started(); }

 private:
  std::unique_ptr<CuriController> controller_;
  runtime::CuriChains chains_;
};

}  // namespace

void bind_controller(py::module_& m) {
  const auto d = runtime::curi_default_config();
  py::class_<PyController>(
      m, "Controller",
      "The runtime's controller for CURI (default build: K <= 8, P <= 4, horizon <= 100),\n"
      "configured with a 3-D model and a task, then stepped: start() where the arms are, cycle()\n"
      "once per control period: the controller birp-runtime runs, without the bus. Its\n"
      "control_period defaults to the controller's 1 ms; birp-runtime's cycle is 4 ms\n"
      "(its --cycle-us 4000).")
      .def(py::init<const ModelHandle&, const py::object&, const std::string&, const std::string&,
                    std::size_t, double, const std::string&, bool, double, double,
                    const std::string&, const std::array<double, 3>&, const std::string&>(),
           py::arg("model"), py::arg("task"), py::kw_only(), py::arg("mode") = "leader-follower",
           py::arg("follower") = "right", py::arg("horizon") = d.horizon,
           py::arg("control_period") = d.control_period, py::arg("coordination") = "as-fitted",
           py::arg("refactorize_every_cycle") = d.refactorize_every_cycle,
           py::arg("stale_timeout") = d.stale_timeout,
           py::arg("max_leader_speed") = d.max_leader_speed, py::arg("mount") = "v2",
           py::arg("torso") = std::array<double, 3>{0.0, 0.0, 0.0}, py::arg("tool") = "tcp",
           "task: a task-file dict or path; mount, torso, tool: the robot as birp.fk takes it\n"
           "(birp-runtime's defaults); coordination: as birp-runtime's --coordination\n"
           "(as-fitted, relative-frames or independent). Raises birp.Error when the model or\n"
           "the settings are refused (e.g. 'CapacityExceeded' beyond the default build, or a\n"
           "model whose coordination the controller cannot run as fitted).")
      .def("start", &PyController::start, py::arg("left") = py::none(),
           py::arg("right") = py::none(),
           "Starts the task where the commanded arms are: their measured joints (7,).")
      .def("cycle", &PyController::cycle, py::arg("now"), py::arg("leader") = py::none(),
           py::arg("left") = py::none(), py::arg("right") = py::none(),
           "One control cycle at controller time `now` (s). leader: None (nothing received yet)\n"
           "or {'position': (3,), 'sequence': int, 'stamp': s, 'received': s}; left, right: the\n"
           "measured joints (7,) or None. Returns status, phase, events, compute_ns and per arm\n"
           "active, joint_targets, reference and commanded ([x, xdot]).")
      .def_property_readonly("started", &PyController::started);
}

}  // namespace birp::python
