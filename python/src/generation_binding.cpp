// birp.generate, birp.Motion, the paper's metrics: the same generation as `birp generate`.
#include <chrono>
#include <offline/demonstration_file.hpp>
#include <offline/motion_metrics.hpp>
#include <offline/paper_experiments.hpp>
#include <offline/pose_task_motion.hpp>
#include <offline/task_motion.hpp>
#include <optional>
#include <pybind11/stl.h>
#include <pybind11/stl/filesystem.h>
#include <type_traits>

#include "bindings.hpp"
#include "model_handle.hpp"
#include "numpy_arrays.hpp"
#include "robot_setup.hpp"
#include "status_error.hpp"
#include "task_argument.hpp"

namespace birp::python {

namespace py = pybind11;

namespace {

// A generated motion: both arms' states [x; xdot] on the model's phase grid and, from a pose
// model, the hands' orientations and angular velocities.
struct Motion {
  int dimension = 0;
  double time_step = 0.0;
  std::array<Eigen::MatrixXd, 2> states;  // 2D x T per arm
  std::optional<offline::GeneratedPoseMotion> poses;
  std::string mode;
  int iterations = 1;
  double residual = 0.0;
  bool converged = true;
  double compute_seconds = 0.0;  // generation alone, in C++

  [[nodiscard]] Eigen::MatrixXd positions(std::size_t arm) const {
    return states[arm].topRows(dimension);
  }
};

// A task (task_from), or None for the mean task of a model fitted here.
offline::Task task_of(const ModelHandle& model, const py::object& task) {
  if (!task.is_none()) return task_from(task);
  if (!model.task) throw py::value_error("give a task: this model was not fitted here");
  return *model.task;
}

// [x; xdot] of a generated state, position or pose.
template <int D>
Vec<double, 2 * D> translational(const Vec<double, 2 * D>& state) {
  return state;
}
template <int D>
Vec<double, 2 * D> translational(const PoseState<double>& state) {
  Vec<double, 2 * D> out;
  out << state.position, state.linear_velocity;
  return out;
}

// The positional motion (GeneratedMotion<D>) or the pose motion, timed.
template <int D, typename Generated, typename Generate>
Motion generate_as(const offline::GenerationOptions& options, Generate generate_motion) {
  Generated generated;
  const auto begin = std::chrono::steady_clock::now();
  const Status s = generate_motion(generated);
  const std::chrono::duration<double> elapsed = std::chrono::steady_clock::now() - begin;
  if (!is_ok(s)) throw StatusError(s, offline::describe_generation_failure(options.mode, s));
  Motion out;
  out.dimension = D;
  out.time_step = generated.time_step;
  for (std::size_t h = 0; h < 2; ++h) {
    out.states[h].resize(2 * D, static_cast<Eigen::Index>(generated.states[h].size()));
    for (std::size_t t = 0; t < generated.states[h].size(); ++t)
      out.states[h].col(static_cast<Eigen::Index>(t)) = translational<D>(generated.states[h][t]);
  }
  if constexpr (std::is_same_v<Generated, offline::GeneratedPoseMotion>) out.poses = generated;
  out.mode = offline::to_string(options.mode);
  out.iterations = generated.iterations;
  out.residual = generated.residual;
  out.converged = generated.converged;
  out.compute_seconds = elapsed.count();
  return out;
}

Motion generate(const ModelHandle& model, const py::object& task,
                const std::optional<std::string>& mode, const std::string& leader,
                const py::object& leader_trajectory, const py::object& leader_orientation,
                const py::object& leader_time, double tolerance, int max_iterations,
                const std::optional<int>& acceleration) {
  offline::GenerationOptions options;
  options.mode = mode ? offline::parse_generation_mode(*mode)
                      : model.visit([](const auto& m) { return offline::default_mode(m); });
  options.leader = side_named("leader", leader) == curi::Side::Left ? Arm::Left : Arm::Right;
  options.tolerance = finite_number(tolerance, "tolerance");
  options.max_iterations = max_iterations;
  if (acceleration) options.acceleration = *acceleration;
  if (model.poses()) {
    if (const char* refusal = offline::pose_mode_refusal(options.mode); refusal != nullptr) {
      throw py::value_error("mode " + std::string(offline::to_string(options.mode)) + ": " +
                            refusal);
    }
    if (acceleration) {
      throw py::value_error(std::string("acceleration: ") + offline::kPoseSweepsNotAccelerated);
    }
  }
  offline::Trajectory trajectory;
  if (!leader_trajectory.is_none()) {
    trajectory.position =
        columns_from(leader_trajectory, "leader_trajectory", model.dimension(), 2);
    const Eigen::Index n = trajectory.position.cols();
    const double dt = model.visit([](const auto& m) { return m.timing.time_step; });
    const Eigen::VectorXd time =
        leader_time.is_none()
            ? Eigen::VectorXd(Eigen::VectorXd::LinSpaced(n, 0.0, dt * double(n - 1)))
            : vector_from(leader_time, "leader_time", n);
    trajectory.time.assign(time.data(), time.data() + n);
    if (!leader_orientation.is_none()) {
      if (!model.poses()) {
        throw py::value_error("leader_orientation: a position model's leader has positions only");
      }
      trajectory.orientation = quaternions_from(leader_orientation, "leader_orientation", n);
    } else if (model.poses()) {
      throw py::value_error(std::string("leader_orientation: ") +
                            offline::kPoseLeaderNeedsOrientations);
    }
    offline::check_trajectory(trajectory, trajectory.orientation.empty()
                                              ? "leader_trajectory"
                                              : "leader_trajectory and leader_orientation");
  } else if (!leader_time.is_none()) {
    throw py::value_error("leader_time needs leader_trajectory");
  } else if (!leader_orientation.is_none()) {
    throw py::value_error("leader_orientation needs leader_trajectory");
  }
  const offline::Task t = task_of(model, task);
  if (model.poses() && !t.has_hand_orientation) {
    throw py::value_error(std::string("task: ") + offline::kPoseTaskNeedsOrientations);
  }
  const offline::Trajectory* given = leader_trajectory.is_none() ? nullptr : &trajectory;
  return model.visit([&](const auto& m) {
    constexpr int D = model_dimension_v<decltype(m)>;
    if constexpr (is_pose_model<std::decay_t<decltype(m)>>) {
      return generate_as<D, offline::GeneratedPoseMotion>(
          options, [&](offline::GeneratedPoseMotion& out) {
            return offline::generate_pose_motion(m, t, options, given, out);
          });
    } else {
      return generate_as<D, offline::GeneratedMotion<D>>(
          options, [&](offline::GeneratedMotion<D>& out) {
            return offline::generate_task_motion<D>(m, t, options, given, out);
          });
    }
  });
}

// One hand's orientations or angular velocities of a pose motion, or None.
py::object orientations(const Motion& motion, std::size_t arm) {
  if (!motion.poses) return py::none();
  std::vector<Eigen::Quaterniond> q;
  for (const PoseState<double>& x : motion.poses->states[arm])
    q.push_back(x.orientation);
  return quaternion_rows(q);
}
py::object angular_velocities(const Motion& motion, std::size_t arm) {
  if (!motion.poses) return py::none();
  const std::vector<PoseState<double>>& states = motion.poses->states[arm];
  Eigen::MatrixXd w(3, static_cast<Eigen::Index>(states.size()));
  for (std::size_t t = 0; t < states.size(); ++t)
    w.col(static_cast<Eigen::Index>(t)) = states[t].angular_velocity;
  return rows_of(w);
}

py::dict metrics_dict(const offline::MotionMetrics& m) {
  return py::dict(
      py::arg("final_gap") = m.final_gap, py::arg("meet_error_left") = m.meet_error_left,
      py::arg("meet_error_right") = m.meet_error_right, py::arg("relative_rms") = m.relative_rms);
}

py::dict motion_metrics(const Motion& motion, const py::object& meet,
                        const offline::DemonstrationSet& demos) {
  if (demos.dimension != motion.dimension) {
    throw py::value_error("the demonstrations are " + std::to_string(demos.dimension) +
                          "-D, the motion " + std::to_string(motion.dimension) + "-D");
  }
  return metrics_dict(
      offline::measure_against_demonstrations({motion.positions(0), motion.positions(1)},
                                              vector_from(meet, "meet", motion.dimension), demos));
}

py::dict paper_experiment(const std::string& experiment, const std::string& method) {
  if (std::find(offline::kPaperExperiments.begin(), offline::kPaperExperiments.end(), experiment) ==
      offline::kPaperExperiments.end()) {
    throw py::value_error("unknown experiment '" + experiment +
                          "' (bezier2d, bezier3d, leader_follower_2d, leader_follower_3d)");
  }
  const offline::Coordination coordination = offline::parse_coordination(method);
  const std::vector<offline::Coordination> methods = offline::paper_methods(experiment);
  if (std::find(methods.begin(), methods.end(), coordination) == methods.end()) {
    std::string names;
    for (const offline::Coordination c : methods)
      names.append(names.empty() ? "" : ", ").append(offline::to_string(c));
    throw py::value_error(experiment + " is run with " + names + ", not " + method);
  }
  offline::ExperimentResult r;
  check(offline::run_experiment(offline::default_paper_settings(), experiment, coordination, r),
        experiment + " " + method);
  py::dict out = metrics_dict(r.metrics);
  out["name"] = r.name;
  out["method"] = offline::to_string(r.method);
  out["meet"] = r.meet;
  out["iterations"] = r.iterations;
  out["residual"] = r.residual;
  out["converged"] = r.converged;
  return out;
}

}  // namespace

void bind_generation(py::module_& m) {
  const offline::GenerationOptions d;
  py::class_<Motion>(m, "Motion",
                     "Both arms' generated states on the model's phase grid: left and right are "
                     "(T, 2D) arrays [x, xdot], time is (T,).")
      .def_readonly("dimension", &Motion::dimension)
      .def_readonly("time_step", &Motion::time_step)
      .def_property_readonly("time",
                             [](const Motion& mo) {
                               // t dt, as birp generate writes it.
                               Eigen::VectorXd time(mo.states[0].cols());
                               for (Eigen::Index t = 0; t < time.size(); ++t)
                                 time[t] = static_cast<double>(t) * mo.time_step;
                               return array_of(time);
                             })
      .def_property_readonly("left", [](const Motion& mo) { return rows_of(mo.states[0]); })
      .def_property_readonly("right", [](const Motion& mo) { return rows_of(mo.states[1]); })
      .def_property_readonly(
          "poses", [](const Motion& mo) { return mo.poses.has_value(); },
          "True for a pose model's motion: the orientations below are set.")
      .def_property_readonly(
          "left_orientation", [](const Motion& mo) { return orientations(mo, 0); },
          "(T, 4) quaternions x, y, z, w of the left hand (a pose model's motion), else None.")
      .def_property_readonly(
          "right_orientation", [](const Motion& mo) { return orientations(mo, 1); },
          "(T, 4) quaternions x, y, z, w of the right hand, else None.")
      .def_property_readonly(
          "left_angular_velocity", [](const Motion& mo) { return angular_velocities(mo, 0); },
          "(T, 3) the left hand's angular velocity in the world, rad/s, else None.")
      .def_property_readonly(
          "right_angular_velocity", [](const Motion& mo) { return angular_velocities(mo, 1); },
          "(T, 3) the right hand's angular velocity in the world, rad/s, else None.")
      .def_readonly("mode", &Motion::mode)
      .def_readonly("iterations", &Motion::iterations)
      .def_readonly("residual", &Motion::residual)
      .def_readonly("converged", &Motion::converged)
      .def_readonly("compute_seconds", &Motion::compute_seconds,
                    "The generation's own time in C++, without the call's overhead.")
      .def(
          "save",
          [](const Motion& mo, const std::filesystem::path& path) {
            offline::write_demonstrations(
                mo.poses
                    ? offline::as_demonstrations(*mo.poses)
                    : offline::as_demonstrations({mo.positions(0), mo.positions(1)}, mo.time_step),
                path);
          },
          py::arg("path"),
          "Writes the motion as `birp generate -o` does (canonical file, with the orientations\n"
          "of a pose model's motion).");

  static const std::string generate_doc =
      "`birp generate` in-process. task: a task-file dict, a task file's path, or None for\n"
      "the mean task of a model fitted here. mode: independent, leader-follower, synergistic,\n"
      "coordinated or all (default: the model's). leader_trajectory: the leader's positions\n"
      "(n, D), at leader_time (n,) or every model time step; for a pose model also\n"
      "leader_orientation (n, 4: x, y, z, w). acceleration: the synergistic sweeps' Anderson\n"
      "memory (default " +
      std::to_string(d.acceleration) +
      "). A pose model (fit(..., orientation='on')) generates the hands' orientations too:\n"
      "its task needs the hands' orientations, its modes are independent, leader-follower and\n"
      "synergistic, and its sweeps are not accelerated.";
  m.def("generate", &generate, py::arg("model"), py::arg("task") = py::none(), py::kw_only(),
        py::arg("mode") = std::nullopt, py::arg("leader") = "left",
        py::arg("leader_trajectory") = py::none(), py::arg("leader_orientation") = py::none(),
        py::arg("leader_time") = py::none(), py::arg("tolerance") = d.tolerance,
        py::arg("max_iterations") = d.max_iterations, py::arg("acceleration") = std::nullopt,
        generate_doc.c_str());
  m.def("motion_metrics", &motion_metrics, py::arg("motion"), py::arg("meet"),
        py::arg("demonstrations"),
        "What `birp paper` reports: final_gap, meet_error_left/right (to `meet`), relative_rms\n"
        "(to the demonstrations' mean left - right displacement at the same phase).");
  m.def("paper_experiment", &paper_experiment, py::arg("experiment"), py::arg("method"),
        "One of `birp paper`'s experiments (bezier2d, bezier3d, leader_follower_2d,\n"
        "leader_follower_3d) with one method (none, repr, ctrl, all): its metrics.");
}

}  // namespace birp::python
