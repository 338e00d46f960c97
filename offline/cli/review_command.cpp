// birp review: what a robot run did against the offline motion it executed (each commanded arm's
// tool from the drives' measured joints, the motion at the controller's phase), in numbers and an
// SVG.
#include <cmath>
#include <cstdio>
#include <iostream>
#include <offline/demonstration_file.hpp>
#include <offline/figure.hpp>
#include <offline/json_array.hpp>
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

// `hand` heads the table when a run has two.
void print_review(const offline::RunReview& r, const std::string& hand) {
  const Eigen::Index n = r.distance.size();
  if (!hand.empty()) std::printf("%s\n", hand.c_str());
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

nlohmann::json review_json(const offline::RunReview& r) {
  return {{"time_s", offline::json_array(r.time)},
          {"phase", offline::json_array(r.phase)},
          {"distance_m", offline::json_array(r.distance)},
          {"tracking_error_m", offline::json_array(r.tracking_error)}};
}

void print_hands(const offline::HandsReview& hands) {
  const Eigen::VectorXd size = hands.error.cwiseAbs();
  std::printf(
      "the hands' distance against the plan's: RMS %.1f mm, max %.1f mm; at the end %.1f mm "
      "(%.1f mm apart, planned %.1f)\n",
      1000.0 * rms(hands.error), 1000.0 * size.maxCoeff(), 1000.0 * hands.error.tail(1)[0],
      1000.0 * hands.executed.tail(1)[0], 1000.0 * hands.planned.tail(1)[0]);
}

}  // namespace

int review_command(std::span<char* const> arguments) {
  std::vector<OptionSpec> options{
      {"--motion", "FILE", "the offline motion the run executed (birp generate's output)"},
      {"--output", "OUT.svg", "draw the executed paths against the planned ones", "", "-o"}};
  for (OptionSpec& o : arm_selection_options()) {
    if (o.name == "--arm") {
      o = {"--arm", "left|right|both",
           "the follower of a leader-follower run, or both arms of a "
           "synergistic one"};
    }
    options.push_back(std::move(o));
  }
  Arguments args(
      "birp review RUN.csv --motion MOTION.csv --arm left|right|both [options]",
      "A robot run (birp-runtime --log RUN.csv) against the offline motion it executed:\n"
      "each commanded arm's tool by forward kinematics of the drives' measured joints, and\n"
      "its distance to where the motion has it at the controller's phase, over the run and\n"
      "at its end; with both arms (a synergistic run), also the distance between the hands\n"
      "against the plan's. --arm names the arms, with the runtime's robot description.",
      std::move(options), 1, 1);
  if (!args.parse(arguments)) return 0;
  if (!args.given("--motion")) throw UsageError("--motion is required");
  if (!args.given("--arm")) throw UsageError("--arm (the follower, or both) is required");
  const std::string side = args.value("--arm");
  if (side != "left" && side != "right" && side != "both") {
    throw UsageError("--arm: '" + side + "' is not one of left, right, both");
  }
  const bool both = side == "both";
  // The command line is checked whole before any file is read.
  const std::vector<ArmSelection> arms =
      both ? std::vector{read_arm_selection(args, curi::Side::Left),
                         read_arm_selection(args, curi::Side::Right)}
           : std::vector{read_arm_selection(args)};
  if (arms.front().in_link0) {
    throw UsageError("--frame: the motion and the run are in CURI's base frame");
  }
  const std::string log = args.positionals().front();
  if (args.given("--output")) {
    require_distinct_outputs({{"RUN.csv", log}, {"--motion", args.value("--motion")}},
                             given_paths(args, {"--output"}));
  }
  const offline::DemonstrationSet motion = offline::read_demonstrations(args.value("--motion"));
  if (motion.dimension != 3) throw std::invalid_argument(args.value("--motion") + ": not 3-D");
  const auto& planned = motion.demos.front().arm;
  std::string svg;
  if (both) {
    const ArmSelection& left = arms[0];
    const ArmSelection& right = arms[1];
    const offline::RunReview l =
        offline::review_run(log, planned[0].position, left.chain, offline::LoggedArm::LeftOfTwo);
    const offline::RunReview r =
        offline::review_run(log, planned[1].position, right.chain, offline::LoggedArm::RightOfTwo);
    const offline::HandsReview hands = offline::review_hands(l, r);
    if (args.given("--json")) {
      const nlohmann::json j{{"logged_cycles", l.logged_cycles},
                             {"left", review_json(l)},
                             {"right", review_json(r)},
                             {"hand_distance_error_m", offline::json_array(hands.error)}};
      std::printf("%s\n", j.dump().c_str());
    } else {
      std::printf("%s: %zu cycles logged, %td commanded; both arms\n", log.c_str(), l.logged_cycles,
                  l.distance.size());
      print_review(l, left.description);
      print_review(r, right.description);
      print_hands(hands);
    }
    if (args.given("--output")) {
      svg = offline::render_svg(
          offline::review_figure(l, r, hands, "a synergistic robot run against its motion"));
    }
  } else {
    const ArmSelection& arm = arms.front();
    const Arm follower = arm.side == curi::Side::Left ? Arm::Left : Arm::Right;
    const offline::RunReview review =
        offline::review_run(log, planned[index(follower)].position, arm.chain);
    if (args.given("--json")) {
      nlohmann::json j = review_json(review);
      j["logged_cycles"] = review.logged_cycles;
      std::printf("%s\n", j.dump().c_str());
    } else {
      std::printf("%s: %zu cycles logged, %td commanded; the follower is the %s\n", log.c_str(),
                  review.logged_cycles, review.distance.size(), arm.description.c_str());
      print_review(review, "");
    }
    if (args.given("--output")) {
      svg = offline::render_svg(offline::review_figure(review,
                                                       planned[index(other(follower))].position,
                                                       "a robot run against its offline motion"));
    }
  }
  if (args.given("--output")) {
    offline::write_file_atomically(args.value("--output"), [&](std::ostream& o) { o << svg; });
    std::cerr << "wrote " << args.value("--output") << "\n";
  }
  return 0;
}

}  // namespace birp::cli
