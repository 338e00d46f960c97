// birp.Model, birp.load and birp.fit: the same fit, blob and validator as `birp fit`.
#include <cstring>
#include <offline/demonstration_file.hpp>
#include <offline/fit_settings.hpp>
#include <offline/fitted_model.hpp>
#include <offline/model_summary.hpp>
#include <offline/output_set.hpp>
#include <pybind11/functional.h>
#include <pybind11/stl.h>
#include <pybind11/stl/filesystem.h>

#include "bindings.hpp"
#include "model_handle.hpp"
#include "status_error.hpp"

namespace birp::python {

namespace py = pybind11;

ModelHandle model_from_bytes(std::vector<std::byte> bytes, const std::string& source) {
  ModelHandle handle;
  handle.file = offline::parse_model_file(std::move(bytes), source);
  if (handle.file.poses) {
    auto model = std::make_shared<offline::OfflineBimanualPoseModel>();
    offline::load_model(handle.file, source, *model);
    handle.model = std::shared_ptr<const offline::OfflineBimanualPoseModel>(std::move(model));
  } else if (handle.file.dimension == 2) {
    handle.model = std::make_shared<const offline::OfflineModel<2>>(
        offline::load_model<2>(handle.file, source));
  } else {
    handle.model = std::make_shared<const offline::OfflineModel<3>>(
        offline::load_model<3>(handle.file, source));
  }
  return handle;
}

namespace {

std::vector<std::byte> bytes_of(const py::bytes& b) {
  const std::string_view view = b;
  std::vector<std::byte> out(view.size());
  std::memcpy(out.data(), view.data(), view.size());
  return out;
}

// Demonstrations, or the path of a canonical file.
offline::DemonstrationSet demonstrations_of(const py::object& demos) {
  if (py::isinstance<offline::DemonstrationSet>(demos))
    return demos.cast<offline::DemonstrationSet>();
  return offline::read_demonstrations(demos.cast<std::filesystem::path>());
}

// Keyword names as Python spells them: "max_iterations", not "max-iterations".
std::string python_name(std::string setting) {
  std::replace(setting.begin(), setting.end(), '-', '_');
  return setting;
}

// A setting refused, as Python spells its keyword: "max_iterations must be >= 1".
py::value_error value_error(const offline::InvalidSetting& e) {
  return py::value_error(python_name(e.setting) + std::string(e.what()).substr(e.setting.size()));
}

// One fit (fit_validated_model<D> or fit_validated_pose_model, as `birp fit` runs them) into a
// handle; a refusal raises birp.Error with the fit's own message.
template <typename Model, typename Fit>
ModelHandle fit_as(const offline::DemonstrationSet& set, const offline::FrameLayout& layout,
                   const offline::FitOptions& options, Fit fit_validated) {
  auto fitted = std::make_unique<offline::Fitted<Model>>();  // a pose model is large
  if (const Status s = fit_validated(set, layout, options, *fitted); !is_ok(s)) {
    const std::string message = offline::describe_fit_failure(s, fitted->validation);
    if (!is_ok(fitted->validation.status)) throw StatusError(fitted->validation, message);
    throw StatusError(s, message);
  }
  ModelHandle handle;
  handle.file = offline::parse_model_file(std::move(fitted->blob), "the fitted model");
  handle.model = std::make_shared<const Model>(std::move(fitted->model));
  handle.task = offline::mean_task(set, layout.objects);
  handle.report = fitted->report;
  return handle;
}

ModelHandle fit(const py::object& demos, const std::string& coordination_name,
                const std::string& frames, const std::optional<std::string>& left_frames,
                const std::optional<std::string>& right_frames, const std::string& relative_frames,
                int components, int samples, double regularizer, double tolerance,
                int max_iterations, double sigma_repr, double sigma_ctrl, double control_cost,
                double min_precision, double max_precision, const std::optional<std::string>& label,
                const std::string& orientation_name,
                const std::function<void(const std::string&, int, double)>& progress) {
  const offline::Coordination coordination = offline::parse_coordination(coordination_name);
  offline::FitOptions options;
  options.em.components = components;
  options.em.regularizer = regularizer;
  options.em.tolerance = tolerance;
  options.em.max_iterations = max_iterations;
  options.samples = samples;
  options.tracking = {control_cost, sigma_ctrl, min_precision, max_precision};
  options.label = label ? *label : offline::default_fit_label(coordination, components);
  offline::OrientationSetting orientation{};
  try {
    offline::check_fit_options(options, sigma_repr);
    orientation = offline::parse_orientation_setting(orientation_name);
    offline::check_orientation_setting(orientation, coordination);
  } catch (const offline::InvalidSetting& e) {
    throw value_error(e);
  }
  if (progress) {
    options.progress = [&](const char* model, int iteration, double ll) {
      progress(model, iteration, ll);
    };
  }
  const offline::DemonstrationSet set = demonstrations_of(demos);
  const offline::FrameLayout layout =
      offline::make_frame_layout(left_frames.value_or(frames), right_frames.value_or(frames),
                                 relative_frames, coordination, sigma_repr, set);
  bool poses = false;
  try {
    poses = offline::learns_orientation(orientation, coordination, set);
  } catch (const offline::InvalidSetting& e) {
    throw value_error(e);
  }
  if (poses) {
    return fit_as<offline::OfflineBimanualPoseModel>(set, layout, options,
                                                     offline::fit_validated_pose_model);
  }
  if (set.dimension == 2) {
    return fit_as<offline::OfflineModel<2>>(set, layout, options, offline::fit_validated_model<2>);
  }
  return fit_as<offline::OfflineModel<3>>(set, layout, options, offline::fit_validated_model<3>);
}

py::dict fit_report(const ModelHandle& m) {
  py::dict out;
  if (!m.report) return out;
  const char* names[] = {"left", "right", "relative"};
  const bool relative = m.visit([](const auto& model) { return model.has_relative_model; });
  for (std::size_t role = 0; role < (relative ? 3U : 2U); ++role) {
    const offline::EmReport& em = m.report->em[role];
    out[names[role]] =
        py::dict(py::arg("converged") = em.converged, py::arg("iterations") = em.iterations(),
                 py::arg("log_likelihood") = em.log_likelihood);
  }
  return out;
}

}  // namespace

void bind_model(py::module_& m) {
  const offline::FitOptions d;
  py::class_<ModelHandle>(m, "Model",
                          "A validated model blob (docs/model-blob.md) and the model read from it "
                          "by the robot's reader: positions (what birp-runtime runs) or poses.")
      .def_property_readonly("dimension", &ModelHandle::dimension, "2 or 3: the positions'.")
      .def_property_readonly("poses", &ModelHandle::poses,
                             "True for a pose model (format 2.0): the hands' orientations too.")
      .def_property_readonly("blob",
                             [](const ModelHandle& h) {
                               return py::bytes(reinterpret_cast<const char*>(h.file.bytes.data()),
                                                h.file.bytes.size());
                             })
      .def_property_readonly(
          "label",
          [](const ModelHandle& h) {
            return h.visit([](const auto& model) { return std::string(model.label.data()); });
          })
      .def_property_readonly(
          "task",
          [](const ModelHandle& h) -> py::object {
            if (!h.task) return py::none();
            return py::module_::import("json").attr("loads")(offline::task_json(*h.task));
          },
          "The demonstrations' mean task as a task-file dict (fitted here), else None.")
      .def_property_readonly("fit_report", &fit_report,
                             "Per model: converged, iterations, log_likelihood (fitted here).")
      .def(
          "save",
          [](const ModelHandle& h, const std::filesystem::path& path) {
            offline::write_bytes_atomically(path, h.file.bytes);
          },
          py::arg("path"), "Writes the blob (atomically).")
      .def(
          "save_task",
          [](const ModelHandle& h, const std::filesystem::path& path) {
            if (!h.task) throw py::value_error("this model was not fitted here: it has no task");
            offline::write_task(*h.task, path);
          },
          py::arg("path"), "Writes the mean task file `birp fit` writes beside the model.")
      .def(
          "inspect",
          [](const ModelHandle& h, bool components) {
            const std::string json = h.visit([&](const auto& model) {
              return offline::model_summary_json(h.file, model, components);
            });
            return py::module_::import("json").attr("loads")(json);
          },
          py::arg("components") = false, "What `birp inspect --json` prints, as a dict.")
      .def_static(
          "from_bytes",
          [](const py::bytes& b) { return model_from_bytes(bytes_of(b), "the bytes given"); },
          py::arg("blob"), "Validates a blob held in memory.")
      .def("__repr__", [](const ModelHandle& h) {
        return "<birp.Model " + std::to_string(h.dimension()) + "-D" +
               (h.poses() ? " poses, " : ", ") + std::to_string(h.file.bytes.size()) + " bytes>";
      });

  m.def(
      "load",
      [](const std::filesystem::path& path) {
        offline::ModelFile file = offline::read_model_file(path);
        return model_from_bytes(std::move(file.bytes), path.string());
      },
      py::arg("path"), "Reads and validates a model blob with the robot's validator.");

  m.def("fit", &fit, py::arg("demos"), py::kw_only(), py::arg("coordination") = "repr",
        py::arg("frames") = "start,end", py::arg("left_frames") = std::nullopt,
        py::arg("right_frames") = std::nullopt,
        py::arg("relative_frames") = "relative_start,relative_end",
        py::arg("components") = d.em.components, py::arg("samples") = d.samples,
        py::arg("regularizer") = d.em.regularizer, py::arg("tolerance") = d.em.tolerance,
        py::arg("max_iterations") = d.em.max_iterations,
        py::arg("sigma_repr") = offline::kDefaultSigmaRepr,
        py::arg("sigma_ctrl") = d.tracking.sigma_ctrl,
        py::arg("control_cost") = d.tracking.control_cost,
        py::arg("min_precision") = d.tracking.min_precision,
        py::arg("max_precision") = d.tracking.max_precision, py::arg("label") = std::nullopt,
        py::arg("orientation") = "off", py::arg("progress") = nullptr,
        "`birp fit` in-process: one TP-GMM per arm (and for ctrl, all the relative motion's) by\n"
        "EM, encoded and read back through the robot's validator. `demos`: Demonstrations or a\n"
        "file path; the other arguments are birp fit's options (same defaults; orientation\n"
        "'on' or 'auto' fits a pose model, both hands' positions and orientations); progress is\n"
        "called as progress(model, iteration, log_likelihood). The same inputs give the same\n"
        "blob bytes as the CLI.");
}

}  // namespace birp::python
