#include <cstdio>
#include <iostream>
#include <memory>
#include <offline/demonstration_file.hpp>
#include <offline/fit_settings.hpp>
#include <offline/fitted_model.hpp>
#include <offline/model_file.hpp>
#include <offline/output_set.hpp>
#include <offline/text_fields.hpp>

#include "arguments.hpp"
#include "commands.hpp"
#include "distinct_paths.hpp"
#include "progress.hpp"

namespace birp::cli {

namespace {

// Fits with `fit` (a fit_validated_* call) under a progress line, reports each model's EM and
// stages the blob.
template <typename Model, typename Fit>
void fit_and_stage(const Fit& fit, const offline::FitOptions& options, const std::string& output,
                   offline::OutputSet& outputs) {
  Progress progress;
  offline::FitOptions with_progress = options;
  with_progress.progress = [&](const char* model, int iteration, double ll) {
    std::array<char, 96> line{};
    std::snprintf(line.data(), line.size(), "  %-8s EM iteration %4d  log-likelihood %.6g", model,
                  iteration, ll);
    progress.update(line.data());
  };
  auto fitted = std::make_unique<offline::Fitted<Model>>();  // large: not on the stack
  if (const Status s = fit(with_progress, *fitted); !is_ok(s)) {
    throw std::runtime_error(offline::describe_fit_failure(s, fitted->validation));
  }
  const char* names[] = {"left", "right", "relative"};
  for (std::size_t role = 0; role < (fitted->model.has_relative_model ? 3U : 2U); ++role) {
    const offline::EmReport& em = fitted->report.em[role];
    std::array<char, 160> line{};
    std::snprintf(line.data(), line.size(), "  %-8s %s after %d EM iterations, log-likelihood %.6g",
                  names[role], em.converged ? "converged" : "NOT converged (iteration cap)",
                  em.iterations(), em.log_likelihood.back());
    progress.done(line.data());
  }
  outputs.stage_bytes(output, fitted->blob);
}

// The EM and tracking settings, checked before any file is read.
offline::FitOptions fit_options(const Arguments& args, offline::Coordination coordination) {
  offline::FitOptions options;
  options.em.components = args.integer("--components");
  options.em.regularizer = args.number("--regularizer");
  options.em.tolerance = args.number("--tolerance");
  options.em.max_iterations = args.integer("--max-iterations");
  options.samples = args.integer("--samples");
  options.tracking.control_cost = args.number("--control-cost");
  options.tracking.sigma_ctrl = args.number("--sigma-ctrl");
  options.tracking.min_precision = args.number("--min-precision");
  options.tracking.max_precision = args.number("--max-precision");
  options.label = args.given("--label")
                      ? args.value("--label")
                      : offline::default_fit_label(coordination, options.em.components);
  try {
    offline::check_fit_options(options, args.number("--sigma-repr"));
  } catch (const offline::InvalidSetting& e) {
    throw UsageError(std::string("--") + e.what());
  }
  return options;
}

// What will be fitted, and a warning when the robot's default build could not hold it.
void report_fit_plan(const offline::DemonstrationSet& set, const offline::FrameLayout& layout,
                     const offline::FitOptions& options) {
  std::cerr << set.demos.size() << " demonstrations, " << set.dimension << "-D, "
            << options.em.components << " components\n";
  const char* names[] = {"left", "right"};
  std::size_t largest = layout.relative.size();
  for (std::size_t h = 0; h < 2; ++h) {
    std::string list;
    for (const ModelFrame<double>& f : layout.arm[h])
      list += (list.empty() ? "" : ", ") + offline::describe(f, layout.objects);
    std::cerr << "  " << names[h] << " frames: " << list << "\n";
    largest = std::max(largest, layout.arm[h].size());
  }
  if (!layout.relative.empty()) {
    std::string list;
    for (const ModelFrame<double>& f : layout.relative)
      list += (list.empty() ? "" : ", ") + offline::describe(f, layout.objects);
    std::cerr << "  relative-motion model frames: " << list << "\n";
  }
  if (options.em.components > offline::kRuntimeComponents ||
      largest > static_cast<std::size_t>(offline::kRuntimeFrames)) {
    std::cerr << "warning: " << options.em.components << " components and " << largest
              << " frames exceed the runtime's default capacity (K <= "
              << offline::kRuntimeComponents << ", P <= " << offline::kRuntimeFrames
              << "): its default build will refuse this model\n";
  }
}

}  // namespace

int fit_command(std::span<char* const> arguments) {
  const offline::FitOptions defaults;
  const auto text = [](double v) { return offline::format_number(v); };
  Arguments args(
      "birp fit DEMOS -o MODEL.birp [--coordination none|repr|ctrl|all] [options]",
      "Fits one TP-GMM per arm (and, for ctrl and all, one of the relative motion\n"
      "x_left - x_right) by EM in the log domain, and writes the model blob\n"
      "(with orientation, a pose model: each hand's position and orientation, EM on the\n"
      "manifold; the relative-motion model stays positional)\n"
      "(docs/model-blob.md) and a task file of the demonstrations' mean task beside it\n"
      "(MODEL.task.json, the template for birp generate --task). Frames: start, end,\n"
      "relative, OBJECT or OBJECT@end (an object at the demonstrations' end); relative-motion\n"
      "frames: relative_start, relative_end, OBJECT, OBJECT@end.",
      {{"--output", "MODEL", "model blob to write", "", "-o"},
       {"--coordination", "METHOD", "none, repr, ctrl or all", "repr"},
       {"--frames", "LIST", "frames of both arms", "start,end"},
       {"--left-frames", "LIST", "frames of the left arm (overrides --frames)"},
       {"--right-frames", "LIST", "frames of the right arm (overrides --frames)"},
       {"--relative-frames", "LIST", "frames of the relative-motion model",
        "relative_start,relative_end"},
       {"--components", "K", "Gaussian components per model",
        std::to_string(defaults.em.components)},
       {"--samples", "T", "phase samples each demonstration is resampled to",
        std::to_string(defaults.samples)},
       {"--regularizer", "L", "added to every covariance in every M-step",
        text(defaults.em.regularizer)},
       {"--tolerance", "E", "EM stops when the log-likelihood changes by less (relative)",
        text(defaults.em.tolerance)},
       {"--max-iterations", "N", "EM iteration cap", std::to_string(defaults.em.max_iterations)},
       {"--sigma-repr", "S", "weight of the relative frame in the product of experts",
        text(offline::kDefaultSigmaRepr)},
       {"--sigma-ctrl", "S", "weight of the relative-motion cost in the controller",
        text(defaults.tracking.sigma_ctrl)},
       {"--control-cost", "R", "R = r I on accelerations", text(defaults.tracking.control_cost)},
       {"--min-precision", "Q", "floor of the tracking precision's eigenvalues",
        text(defaults.tracking.min_precision)},
       {"--max-precision", "Q", "ceiling of the tracking precision's eigenvalues",
        text(defaults.tracking.max_precision)},
       {"--orientation", "WHEN",
        "learn the hands' orientations: on, auto (when the demonstrations carry them) or off "
        "(birp-runtime runs position models only)",
        "off"},
       {"--label", "TEXT", "label stored in the blob (printable ASCII, < 40 characters)"},
       {"--task-out", "FILE", "where to write the mean task (default MODEL.task.json)"}},
      1, 1);
  if (!args.parse(arguments)) return 0;
  if (!args.given("--output")) throw UsageError("--output is required");
  const std::string output = args.value("--output");
  const std::string task_out = args.given("--task-out") ? args.value("--task-out")
                                                        : offline::model_task_path(output).string();
  require_distinct_outputs({{"DEMOS", args.positionals()[0]}},
                           {{"--output", output}, {"--task-out", task_out}});
  const offline::Coordination coordination =
      offline::parse_coordination(args.value("--coordination"));
  const offline::FitOptions options = fit_options(args, coordination);
  offline::OrientationSetting orientation_setting{};
  try {
    orientation_setting = offline::parse_orientation_setting(args.value("--orientation"));
    offline::check_orientation_setting(orientation_setting, coordination);
  } catch (const offline::InvalidSetting& e) {
    throw UsageError(std::string("--") + e.what());
  }
  const offline::DemonstrationSet set = offline::read_demonstrations(args.positionals()[0]);
  const std::string frames = args.value("--frames");
  const offline::FrameLayout layout = offline::make_frame_layout(
      args.given("--left-frames") ? args.value("--left-frames") : frames,
      args.given("--right-frames") ? args.value("--right-frames") : frames,
      args.value("--relative-frames"), coordination, args.number("--sigma-repr"), set);
  bool orientation = false;
  try {
    orientation = offline::learns_orientation(orientation_setting, coordination, set);
  } catch (const offline::InvalidSetting& e) {
    throw std::runtime_error(std::string("--") + e.what());  // the data's, not the usage's
  }
  report_fit_plan(set, layout, options);
  std::cerr << "  orientation: "
            << (orientation
                    ? "learned (a pose model)"
                    : (set.has_orientation && set.dimension == 3 ? "not learned (--orientation off)"
                                                                 : "none in the demonstrations"))
            << "\n";
  // The model and its task file appear together or not at all.
  offline::OutputSet outputs;
  if (orientation) {
    fit_and_stage<offline::OfflineBimanualPoseModel>(
        [&](const offline::FitOptions& o, offline::FittedPoseModel& f) {
          return offline::fit_validated_pose_model(set, layout, o, f);
        },
        options, output, outputs);
  } else if (set.dimension == 2) {
    fit_and_stage<offline::OfflineModel<2>>(
        [&](const offline::FitOptions& o, offline::FittedModel<2>& f) {
          return offline::fit_validated_model<2>(set, layout, o, f);
        },
        options, output, outputs);
  } else {
    fit_and_stage<offline::OfflineModel<3>>(
        [&](const offline::FitOptions& o, offline::FittedModel<3>& f) {
          return offline::fit_validated_model<3>(set, layout, o, f);
        },
        options, output, outputs);
  }
  offline::stage_task(offline::mean_task(set, layout.objects), task_out, outputs);
  outputs.commit();
  std::cerr << "wrote " << output << " and " << task_out << "\n";
  return 0;
}

}  // namespace birp::cli
