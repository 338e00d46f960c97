#include <filesystem>
#include <iostream>
#include <offline/demonstration_file.hpp>
#include <offline/model_figures.hpp>
#include <offline/model_file.hpp>
#include <offline/output_set.hpp>
#include <offline/task.hpp>
#include <offline/text_fields.hpp>

#include "arguments.hpp"
#include "commands.hpp"
#include "distinct_paths.hpp"

namespace birp::cli {

namespace {

// The task file's object names in model order ("box", "box@end").
std::vector<offline::ObjectSpec> object_specs(const offline::Task& task) {
  std::vector<offline::ObjectSpec> out;
  for (const offline::TaskObject& o : task.objects) {
    const std::size_t at = o.name.find("@end");
    out.push_back({o.name.substr(0, at), at != std::string::npos});
  }
  return out;
}

// Model: OfflineModel<D> or the pose model.
template <typename Model>
void add_frame_panels(const offline::ModelFile& file, const std::string& source,
                      const offline::DemonstrationSet& demos,
                      const std::vector<offline::ObjectSpec>& objects, offline::Figure& figure) {
  auto model = std::make_unique<Model>();  // a pose model is large: not on the stack
  offline::load_model(file, source, *model);
  for (offline::FigurePanel& p : offline::frame_panels(*model, demos, objects))
    figure.panels.push_back(std::move(p));
}

offline::MotionPair motion_of(const offline::DemonstrationSet& set) {
  const offline::Demonstration& demo = set.demos.front();
  return {{demo.arm[0].position, demo.arm[1].position},
          {demo.arm[0].orientation, demo.arm[1].orientation}};
}

constexpr const char* kRotationTitle = "rotation from the start (rad) over the phase";

}  // namespace

int plot_command(std::span<char* const> arguments) {
  Arguments args(
      "birp plot [--demos FILE] [--model MODEL.birp] [--motion FILE [--baseline FILE]] -o OUT.svg",
      "Draws an SVG figure in the paper's Fig. 3 style: the demonstrations, the model's\n"
      "Gaussians in each of its frames (one-standard-deviation ellipses over the\n"
      "demonstrations seen from that frame; needs --demos), and a generated motion beside a\n"
      "baseline (e.g. without coordination) in light colours. 3-D data is drawn in an oblique\n"
      "view. With orientations (a pose model's motion, or demonstrations that carry them): the\n"
      "hands' triads along the motion (x y z: red green blue) and each hand's rotation from\n"
      "its start over the phase; a pose model's panels have each component's mean\n"
      "orientation in the frame as a triad at its mean.",
      {{"--demos", "FILE", "demonstrations (.csv or .npy)"},
       {"--model", "FILE", "model blob"},
       {"--task", "FILE", "the model's task file, for its object names (default MODEL.task.json)"},
       {"--motion", "FILE", "a generated motion (birp generate's output)"},
       {"--baseline", "FILE", "another motion, drawn light"},
       {"--meet", "X,Y[,Z]", "a point to mark on the motion (e.g. the meeting point)"},
       {"--title", "TEXT", "figure title", "birp"},
       {"--output", "OUT", "SVG file to write", "", "-o"}},
      0, 0);
  if (!args.parse(arguments)) return 0;
  if (!args.given("--output")) throw UsageError("--output is required");
  std::vector<NamedPath> inputs =
      given_paths(args, {"--demos", "--model", "--task", "--motion", "--baseline"});
  if (args.given("--model") && !args.given("--task")) {
    inputs.push_back({"--task (default)", offline::model_task_path(args.value("--model"))});
  }
  require_distinct_outputs(inputs, given_paths(args, {"--output"}));
  if (!args.given("--demos") && !args.given("--motion")) {
    throw UsageError("nothing to draw: give --demos and/or --motion");
  }
  if (args.given("--model") && !args.given("--demos")) {
    throw UsageError("--model is drawn over the demonstrations: give --demos too");
  }
  offline::Figure figure;
  figure.title = args.value("--title");
  figure.legend = {{"left", offline::kLeftColor, 1.0}, {"right", offline::kRightColor, 1.0}};
  if (args.given("--demos")) {
    const offline::DemonstrationSet demos = offline::read_demonstrations(args.value("--demos"));
    figure.panels.push_back(offline::demonstrations_panel(demos, "demonstrations"));
    if (demos.has_orientation) {
      figure.panels.push_back(
          offline::rotation_panel(demos, std::string("demonstrations: ") + kRotationTitle));
    }
    if (args.given("--model")) {
      const std::string source = args.value("--model");
      const std::filesystem::path task_path = args.given("--task")
                                                  ? std::filesystem::path(args.value("--task"))
                                                  : offline::model_task_path(source);
      std::vector<offline::ObjectSpec> objects;
      if (std::filesystem::exists(task_path)) objects = object_specs(offline::read_task(task_path));
      const offline::ModelFile file = offline::read_model_file(source);
      if (file.dimension != demos.dimension) {
        throw std::runtime_error(source + ": a " + std::to_string(file.dimension) +
                                 "-D model for " + std::to_string(demos.dimension) +
                                 "-D demonstrations");
      }
      if (file.poses) {
        add_frame_panels<offline::OfflineBimanualPoseModel>(file, source, demos, objects, figure);
      } else if (file.dimension == 2) {
        add_frame_panels<offline::OfflineModel<2>>(file, source, demos, objects, figure);
      } else {
        add_frame_panels<offline::OfflineModel<3>>(file, source, demos, objects, figure);
      }
    }
  }
  if (args.given("--motion")) {
    const offline::DemonstrationSet motion_set =
        offline::read_demonstrations(args.value("--motion"));
    const offline::MotionPair motion = motion_of(motion_set);
    offline::MotionPair baseline;
    if (args.given("--baseline")) {
      baseline = motion_of(offline::read_demonstrations(args.value("--baseline")));
    }
    Eigen::VectorXd meet;
    if (args.given("--meet")) {
      const std::vector<double> v = offline::parse_numbers(
          args.value("--meet"), static_cast<std::size_t>(motion.positions[0].rows()), "--meet");
      meet = Eigen::Map<const Eigen::VectorXd>(v.data(), static_cast<Eigen::Index>(v.size()));
    }
    figure.panels.push_back(offline::motion_panel(
        args.given("--baseline") ? "motion (light: baseline)" : "motion", motion,
        args.given("--baseline") ? &baseline : nullptr, args.given("--meet") ? &meet : nullptr));
    if (motion_set.has_orientation) {
      figure.panels.push_back(
          offline::rotation_panel(motion_set, std::string("motion: ") + kRotationTitle));
    }
  }
  figure.columns = 4;
  const std::string svg = offline::render_svg(figure);
  offline::write_file_atomically(args.value("--output"), [&](std::ostream& o) { o << svg; });
  std::cerr << "wrote " << args.value("--output") << " (" << figure.panels.size() << " panels)\n";
  return 0;
}

}  // namespace birp::cli
