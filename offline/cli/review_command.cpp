// birp review: what a robot run did against the offline motion it executed (the follower's tool
// from the drives' measured joints, the motion at the controller's phase), in numbers and an SVG.
#include <cmath>
#include <cstdio>
#include <iostream>
#include <offline/demonstration_file.hpp>
#include <offline/figure.hpp>
#include <offline/output_set.hpp>
#include <offline/run_review.hpp>

#include <nlohmann/json.hpp>

#include <birp/bimanual_model.hpp>

#include "arm_selection.hpp"
#include "commands.hpp"
#include "distinct_paths.hpp"

namespace birp::cli {

namespace {

double rms(const Eigen::VectorXd& v) {
  return std::sqrt(v.squaredNorm() / static_cast<double>(v.size()));
}

void print_review(const offline::RunReview& r, const ArmSelection& arm, const std::string& log) {
  const Eigen::Index n = r.distance.size();
  std::printf("%s: %zu cycles logged, %td commanded; the follower is the %s\n", log.c_str(),
              r.logged_cycles, static_cast<std::ptrdiff_t>(n), arm.description.c_str());
  std::printf("  time s   phase   to the plan, mm   to the controller's reference, mm\n");
  constexpr int kRows = 10;
  for (int k = 0; k <= kRows; ++k) {
    const Eigen::Index i = (n - 1) * k / kRows;
    std::printf("  %6.2f   %5.2f   %15.1f   %33.1f\n", r.time[i], r.phase[i],
                1000.0 * r.distance[i], 1000.0 * r.tracking_error[i]);
  }
  Eigen::Index worst = 0;
  r.distance.maxCoeff(&worst);
  std::printf(
      "to the plan: RMS %.1f mm, max %.1f mm (at phase %.2f); at the end (phase %.2f) %.1f mm\n",
      1000.0 * rms(r.distance), 1000.0 * r.distance[worst], r.phase[worst], r.phase[n - 1],
      1000.0 * r.distance[n - 1]);
  std::printf("to the reference: RMS %.1f mm, max %.1f mm; at the end %.1f mm\n",
              1000.0 * rms(r.tracking_error), 1000.0 * r.tracking_error.maxCoeff(),
              1000.0 * r.tracking_error[n - 1]);
}

}  // namespace

int review_command(std::span<char* const> arguments) {
  std::vector<OptionSpec> options{
      {"--motion", "FILE", "the offline motion the run executed (birp generate's output)"},
      {"--output", "OUT.svg", "draw the executed path against the planned one", "", "-o"}};
  for (OptionSpec& o : arm_selection_options())
    options.push_back(std::move(o));
  Arguments args(
      "birp review RUN.csv --motion MOTION.csv --arm left|right [options]",
      "A robot run (birp-runtime --log RUN.csv) against the offline motion it executed:\n"
      "the follower's tool by forward kinematics of the drives' measured joints, and\n"
      "its distance to where the motion has it at the controller's phase, over the\n"
      "run and at its end. --arm is the follower, with the runtime's robot description.",
      std::move(options), 1, 1);
  if (!args.parse(arguments)) return 0;
  if (!args.given("--motion")) throw UsageError("--motion is required");
  if (!args.given("--arm")) throw UsageError("--arm (the follower) is required");
  const ArmSelection arm = read_arm_selection(args);
  if (arm.in_link0) throw UsageError("--frame: the motion and the run are in CURI's base frame");
  const std::string log = args.positionals().front();
  if (args.given("--output")) {
    require_distinct_outputs({{"RUN.csv", log}, {"--motion", args.value("--motion")}},
                             given_paths(args, {"--output"}));
  }
  const offline::DemonstrationSet motion = offline::read_demonstrations(args.value("--motion"));
  if (motion.dimension != 3) throw std::invalid_argument(args.value("--motion") + ": not 3-D");
  const Arm follower = arm.side == curi::Side::Left ? Arm::Left : Arm::Right;
  const Arm leader = other(follower);
  const auto& planned = motion.demos.front().arm;
  const offline::RunReview review =
      offline::review_run(log, planned[index(follower)].position, arm.chain);
  if (args.given("--json")) {
    nlohmann::json j;
    j["logged_cycles"] = review.logged_cycles;
    j["time_s"] = std::vector<double>(review.time.begin(), review.time.end());
    j["phase"] = std::vector<double>(review.phase.begin(), review.phase.end());
    j["distance_m"] = std::vector<double>(review.distance.begin(), review.distance.end());
    j["tracking_error_m"] =
        std::vector<double>(review.tracking_error.begin(), review.tracking_error.end());
    std::printf("%s\n", j.dump().c_str());
  } else {
    print_review(review, arm, log);
  }
  if (args.given("--output")) {
    const std::string svg = offline::render_svg(offline::review_figure(
        review, planned[index(leader)].position, "a robot run against its offline motion"));
    offline::write_file_atomically(args.value("--output"), [&](std::ostream& o) { o << svg; });
    std::cerr << "wrote " << args.value("--output") << "\n";
  }
  return 0;
}

}  // namespace birp::cli
