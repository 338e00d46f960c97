#include <filesystem>
#include <iostream>
#include <offline/output_set.hpp>
#include <offline/paper_experiments.hpp>
#include <offline/text_fields.hpp>

#include "arguments.hpp"
#include "commands.hpp"
#include "paper_settings.hpp"

namespace birp::cli {

int paper_command(std::span<char* const> arguments) {
  Arguments args(
      "birp paper --out DIR [options]",
      "Reproduces the paper's synthetic experiments (method.md section 9): the Bezier\n"
      "demonstrations in 2-D (meeting at (5, 5)) and 3-D (at (5, 8, 5)) with the methods none,\n"
      "repr, ctrl and all, and a leader-follower case whose follower has no end frame. Prints\n"
      "the table and writes DIR/paper.json, the figures DIR/<experiment>.svg (Fig. 3 style)\n"
      "and the fitted models DIR/models/<experiment>_<method>.birp.",
      paper_setting_options({{"--out", "DIR", "output folder (created if missing)"}}), 0, 0);
  if (!args.parse(arguments)) return 0;
  if (!args.given("--out")) throw UsageError("--out is required");
  const offline::PaperSettings settings = paper_settings(args);
  const std::filesystem::path out = args.value("--out");
  std::filesystem::create_directories(out / "models");
  offline::PaperOutput output;
  const Status s = offline::run_paper_experiments(
      settings,
      [](const offline::ExperimentResult& r) {
        std::cerr << "  " << r.name << " " << offline::to_string(r.method) << ": final gap "
                  << offline::format_number(r.metrics.final_gap) << "\n";
      },
      output);
  if (!is_ok(s)) throw std::runtime_error(std::string("experiment failed: ") + to_string(s));
  // Models, figures and results appear together or not at all.
  offline::OutputSet outputs;
  for (const auto& [stem, blob] : output.models)
    outputs.stage_bytes(out / "models" / (stem + ".birp"), blob);
  for (const auto& [stem, figure] : output.figures) {
    const std::string svg = offline::render_svg(figure);
    outputs.stage(out / (stem + ".svg"), [&](std::ostream& o) { o << svg; });
  }
  const std::string json = offline::paper_json(output.results);
  outputs.stage(out / "paper.json", [&](std::ostream& o) { o << json; });
  outputs.commit();
  std::cout << offline::paper_table(output.results);
  std::cerr << "wrote " << (out / "paper.json").string() << ", " << output.figures.size()
            << " figures and " << output.models.size() << " models\n";
  return 0;
}

}  // namespace birp::cli
