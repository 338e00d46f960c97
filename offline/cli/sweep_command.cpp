#include <filesystem>
#include <iostream>
#include <offline/output_set.hpp>
#include <offline/sigma_sweep.hpp>
#include <offline/text_fields.hpp>

#include "arguments.hpp"
#include "commands.hpp"
#include "paper_settings.hpp"
#include "progress.hpp"

namespace birp::cli {

namespace {
std::vector<double> numbers(const std::string& text, const std::string& option) {
  std::vector<double> out;
  for (const std::string_view f : offline::split_fields(text)) {
    double v = 0.0;
    if (!offline::parse_number(f, v) || !(v > 0.0)) throw UsageError(option + ": '" + text + "'");
    out.push_back(v);
  }
  return out;
}
}  // namespace

int sweep_command(std::span<char* const> arguments) {
  Arguments args(
      "birp sweep [--out DIR] [--repr LIST] [--ctrl LIST] [options]",
      "Sweeps sigma_repr (method repr: the synergistic and leader-follower experiments) and\n"
      "sigma_ctrl (method ctrl) on the paper's synthetic experiments, everything else at the\n"
      "defaults, and prints one row per run with relative_rms as a ratio to `none`: the sweep\n"
      "the documented defaults were chosen by (docs/method-notes.md).",
      paper_setting_options(
          {{"--out", "DIR", "also write DIR/sweep.json"},
           {"--repr", "LIST", "sigma_repr values", "0.5,1,2,3,5,7,10,20,50"},
           {"--ctrl", "LIST", "sigma_ctrl values", "0.1,1,3,10,30,97,100,300,1000"}}),
      0, 0);
  if (!args.parse(arguments)) return 0;
  const offline::PaperSettings settings = paper_settings(args);
  Progress progress;
  std::vector<offline::SweepRow> rows;
  const Status s = offline::run_sigma_sweep(
      settings, numbers(args.value("--repr"), "--repr"), numbers(args.value("--ctrl"), "--ctrl"),
      [&](const offline::SweepRow& row) {
        progress.update("  " + row.parameter + " = " + offline::format_number(row.value) + " " +
                        row.result.name);
      },
      rows);
  if (!is_ok(s)) throw std::runtime_error(std::string("sweep failed: ") + to_string(s));
  progress.done("  " + std::to_string(rows.size()) + " runs");
  std::cout << offline::sweep_table(rows);
  if (args.given("--out")) {
    const std::filesystem::path out = args.value("--out");
    std::filesystem::create_directories(out);
    const std::string json = offline::sweep_json(rows);
    offline::write_file_atomically(out / "sweep.json", [&](std::ostream& o) { o << json; });
  }
  return 0;
}

}  // namespace birp::cli
