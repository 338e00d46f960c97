#include <filesystem>
#include <iostream>
#include <offline/meeting_grid.hpp>
#include <offline/output_set.hpp>

#include "arguments.hpp"
#include "commands.hpp"
#include "paper_settings.hpp"
#include "progress.hpp"

namespace birp::cli {

int meet_command(std::span<char* const> arguments) {
  Arguments args(
      "birp meet [--out DIR] [options]",
      "Runs the experiments of `birp paper` with each of their methods on new situations held\n"
      "out from the paper's: the demonstrations' mean meeting point, and that point moved by\n"
      "one unit along each axis (and by (+-1, +-1) in 2-D), each with the mean starts, the\n"
      "left start moved by +0.5 and the right start moved by -0.5 on every axis. Prints one row\n"
      "per experiment and method: the final gap between the hands, each hand's distance from\n"
      "the meeting point, the relative-motion RMS, and in how many situations a hand ends\n"
      "further from the meeting point than with `none` (docs/method-notes.md, \"The meeting\n"
      "point\").",
      paper_setting_options(
          {{"--out", "DIR", "also write DIR/meet.json and DIR/<experiment>_meet.svg"}}),
      0, 0);
  if (!args.parse(arguments)) return 0;
  const offline::PaperSettings settings = paper_settings(args);
  Progress progress;
  std::vector<offline::GridSummary> rows;
  const Status s = offline::run_meeting_grid(
      settings,
      [&](const offline::GridSummary& row) {
        progress.update("  " + row.experiment + " " + offline::to_string(row.method) + ": " +
                        std::to_string(row.situations) + " situations");
      },
      rows);
  if (!is_ok(s)) throw std::runtime_error(std::string("experiment failed: ") + to_string(s));
  progress.done("  " + std::to_string(rows.size()) + " experiment and method pairs");
  std::cout << offline::meeting_grid_table(rows);
  if (args.given("--out")) {
    const std::filesystem::path out = args.value("--out");
    std::filesystem::create_directories(out);
    // The table's numbers and their pictures appear together or not at all.
    offline::OutputSet outputs;
    for (const std::string& experiment : offline::kPaperExperiments) {
      const std::string svg = offline::render_svg(offline::meeting_grid_figure(rows, experiment));
      outputs.stage(out / (experiment + "_meet.svg"), [&](std::ostream& o) { o << svg; });
    }
    const std::string json = offline::meeting_grid_json(rows);
    outputs.stage(out / "meet.json", [&](std::ostream& o) { o << json; });
    outputs.commit();
  }
  return 0;
}

}  // namespace birp::cli
