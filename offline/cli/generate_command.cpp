#include <cstdio>
#include <iostream>
#include <memory>
#include <offline/demonstration_file.hpp>
#include <offline/model_file.hpp>
#include <offline/motion_generation.hpp>
#include <offline/motion_metrics.hpp>
#include <offline/pose_task_motion.hpp>
#include <offline/task_motion.hpp>
#include <offline/text_fields.hpp>
#include <offline/trajectory_file.hpp>

#include "arguments.hpp"
#include "commands.hpp"
#include "distinct_paths.hpp"

namespace birp::cli {

namespace {

Arm parse_arm(const std::string& name, const std::string& option) {
  if (name == "left") return Arm::Left;
  if (name == "right") return Arm::Right;
  throw UsageError(option + ": '" + name + "' (left or right)");
}

// The task of --task, or (not for a pose model, which needs the hands' orientations) of the
// starts and ends alone; the given starts and ends override it.
offline::Task read_task(const Arguments& args, int dimension, bool poses) {
  offline::Task task;
  if (args.given("--task")) {
    task = offline::read_task(args.value("--task"));
    if (poses && !task.has_hand_orientation) {
      throw std::runtime_error(args.value("--task") + ": " + offline::kPoseTaskNeedsOrientations);
    }
  } else {
    if (poses) throw UsageError("a pose model needs --task (the hands' orientations)");
    task.dimension = dimension;
    for (const char* option : {"--start-left", "--start-right", "--end-left", "--end-right"}) {
      if (!args.given(option)) throw UsageError("give --task FILE, or all of the starts and ends");
    }
  }
  const std::array<std::array<const char*, 2>, 2> options{
      {{"--start-left", "--start-right"}, {"--end-left", "--end-right"}}};
  for (std::size_t h = 0; h < 2; ++h) {
    for (std::size_t which = 0; which < 2; ++which) {
      const char* option = options[which][h];
      if (!args.given(option)) continue;
      const std::vector<double> v =
          offline::parse_numbers(args.value(option), static_cast<std::size_t>(dimension), option);
      (which == 0 ? task.start : task.end)[h] =
          Eigen::Map<const Eigen::VectorXd>(v.data(), dimension);
    }
  }
  return task;
}

offline::GenerationOptions generation_options(const Arguments& args,
                                              offline::GenerationMode model_default) {
  offline::GenerationOptions generation;
  generation.mode =
      args.given("--mode") ? offline::parse_generation_mode(args.value("--mode")) : model_default;
  generation.leader = parse_arm(args.value("--leader"), "--leader");
  generation.tolerance = args.number("--tolerance");
  generation.max_iterations = args.integer("--max-iterations");
  generation.acceleration = args.integer("--acceleration");
  return generation;
}

// The generated motion (and --leader-csv's arm of it) written together or not at all.
void stage_and_commit(const Arguments& args, const offline::DemonstrationSet& generated,
                      Arm leader) {
  const offline::Demonstration& motion = generated.demos.front();
  const Eigen::Index last = motion.arm[0].position.cols() - 1;
  std::cerr << "final gap between the hands "
            << (motion.arm[0].position.col(last) - motion.arm[1].position.col(last)).norm() << "\n";
  offline::OutputSet outputs;
  offline::stage_demonstrations(generated, args.value("--output"), outputs);
  if (args.given("--leader-csv")) {
    const Arm arm = args.given("--leader-csv-arm")
                        ? parse_arm(args.value("--leader-csv-arm"), "--leader-csv-arm")
                        : leader;
    const offline::Trajectory trajectory{motion.time, motion.arm[index(arm)].position,
                                         motion.arm[index(arm)].orientation};
    offline::stage_leader_csv(trajectory, args.value("--leader-csv"), outputs);
  }
  outputs.commit();
}

// --leader-trajectory's motion, when given (leader-follower mode only).
bool read_leader(const Arguments& args, const offline::GenerationOptions& generation, int dimension,
                 offline::Trajectory& out) {
  if (!args.given("--leader-trajectory")) return false;
  if (generation.mode != offline::GenerationMode::LeaderFollower) {
    throw UsageError("--leader-trajectory needs --mode leader-follower");
  }
  out = offline::read_leader_trajectory(args.value("--leader-trajectory"), generation.leader,
                                        dimension);
  return true;
}

void report_iterations(offline::GenerationMode mode, int iterations, double residual,
                       bool converged) {
  if (mode == offline::GenerationMode::Synergistic || mode == offline::GenerationMode::All) {
    std::cerr << ", " << iterations << " iterations, residual " << offline::format_number(residual)
              << (converged ? " (converged)" : " (NOT converged: iteration cap)");
  }
  std::cerr << "\n";
}

template <int D>
int generate(const Arguments& args, const offline::ModelFile& file, const std::string& source) {
  const offline::OfflineModel<D> model = offline::load_model<D>(file, source);
  offline::Task task = read_task(args, D, false);
  const offline::GenerationOptions generation =
      generation_options(args, offline::default_mode(model));
  offline::Trajectory leader;
  read_leader(args, generation, D, leader);
  offline::GeneratedMotion<D> motion;
  if (const Status s = offline::generate_task_motion<D>(
          model, task, generation, args.given("--leader-trajectory") ? &leader : nullptr, motion);
      !is_ok(s)) {
    throw std::runtime_error(offline::describe_generation_failure(generation.mode, s));
  }
  std::cerr << "mode " << offline::to_string(generation.mode) << ": " << motion.states[0].size()
            << " steps of " << motion.time_step << " s";
  report_iterations(generation.mode, motion.iterations, motion.residual, motion.converged);
  const std::array<Eigen::MatrixXd, 2> generated{offline::positions(motion, Arm::Left),
                                                 offline::positions(motion, Arm::Right)};
  stage_and_commit(args, offline::as_demonstrations(generated, motion.time_step),
                   generation.leader);
  return motion.converged ? 0 : 3;
}

// A pose model's motions (offline/pose_task_motion.hpp): the hands' poses, written with their
// orientations.
int generate_poses(const Arguments& args, const offline::ModelFile& file,
                   const std::string& source) {
  auto model = std::make_unique<offline::OfflineBimanualPoseModel>();  // large: not on the stack
  offline::load_model(file, source, *model);
  offline::Task task = read_task(args, 3, true);
  const offline::GenerationOptions generation =
      generation_options(args, offline::default_mode(*model));
  if (const char* refusal = offline::pose_mode_refusal(generation.mode); refusal != nullptr) {
    throw UsageError("--mode " + std::string(offline::to_string(generation.mode)) + ": " + refusal);
  }
  if (args.given("--acceleration")) {
    throw UsageError(std::string("--acceleration: ") + offline::kPoseSweepsNotAccelerated);
  }
  offline::Trajectory leader;
  if (read_leader(args, generation, 3, leader)) {
    if (leader.orientation.empty()) {
      throw std::runtime_error(args.value("--leader-trajectory") + ": " +
                               offline::kPoseLeaderNeedsOrientations);
    }
  }
  offline::GeneratedPoseMotion motion;
  if (const Status s = offline::generate_pose_motion(
          *model, task, generation, args.given("--leader-trajectory") ? &leader : nullptr, motion);
      !is_ok(s)) {
    throw std::runtime_error(offline::describe_generation_failure(generation.mode, s));
  }
  std::cerr << "mode " << offline::to_string(generation.mode)
            << ", with orientation: " << motion.states[0].size() << " steps of " << motion.time_step
            << " s";
  report_iterations(generation.mode, motion.iterations, motion.residual, motion.converged);
  stage_and_commit(args, offline::as_demonstrations(motion), generation.leader);
  return motion.converged ? 0 : 3;
}

}  // namespace

int generate_command(std::span<char* const> arguments) {
  const offline::GenerationOptions defaults;
  Arguments args(
      "birp generate MODEL.birp (--task TASK.json | --start-left ... --end-right ...) -o OUT",
      "Generates both arms' motions for a new task (the task file birp fit wrote is a template;\n"
      "the options below override it) with libbirp's PhaseReference and Riccati tracking, from\n"
      "rest at the new starts. Modes: independent, leader-follower (--leader; the leader's\n"
      "motion is --leader-trajectory, or generated from its fixed frames), synergistic\n"
      "(iterated to --tolerance), coordinated, all; the default follows the model. Writes\n"
      "the canonical format; --leader-csv also writes one arm as birp-leader's CSV\n"
      "(time,x,y,z,qx,qy,qz,qw). A pose model (birp fit --orientation on) generates the hands'\n"
      "orientations too: it needs --task with the hands' orientations, its leader trajectory\n"
      "needs orientations, and its modes are independent, leader-follower and synergistic\n"
      "(not accelerated).\n"
      "Exit status 3 when the iteration cap stopped it.",
      {{"--task", "FILE", "task parameters (JSON, docs/demonstrations.md)"},
       {"--start-left", "X,Y[,Z]", "the left hand's start"},
       {"--start-right", "X,Y[,Z]", "the right hand's start"},
       {"--end-left", "X,Y[,Z]", "the left hand's end"},
       {"--end-right", "X,Y[,Z]", "the right hand's end"},
       {"--mode", "MODE", "independent, leader-follower, synergistic, coordinated or all"},
       {"--leader", "ARM", "the leading arm in leader-follower mode", "left"},
       {"--leader-trajectory", "FILE", "the leader's motion (leader CSV or demonstrations)"},
       {"--tolerance", "E", "synergistic/all: largest position change to stop at",
        offline::format_number(defaults.tolerance)},
       {"--max-iterations", "N", "synergistic/all: iteration cap",
        std::to_string(defaults.max_iterations)},
       {"--acceleration", "M",
        "synergistic/all: Anderson memory of the sweeps (0: plain, at most " +
            std::to_string(offline::kMaxGenerationAcceleration) + ")",
        std::to_string(defaults.acceleration)},
       {"--output", "OUT", "generated motions (.csv or .npy)", "", "-o"},
       {"--leader-csv", "FILE", "also write one arm's motion as a leader CSV"},
       {"--leader-csv-arm", "ARM", "the arm --leader-csv writes (default: --leader)"}},
      1, 1);
  if (!args.parse(arguments)) return 0;
  if (!args.given("--output")) throw UsageError("--output is required");
  const std::string source = args.positionals()[0];
  std::vector<NamedPath> inputs = given_paths(args, {"--task", "--leader-trajectory"});
  inputs.push_back({"MODEL", source});
  require_distinct_outputs(inputs, given_paths(args, {"--output", "--leader-csv"}));
  const offline::ModelFile file = offline::read_model_file(source);
  // Checked before any work, though only the output stage uses it.
  if (args.given("--leader-csv-arm"))
    (void)parse_arm(args.value("--leader-csv-arm"), "--leader-csv-arm");
  if (file.poses) return generate_poses(args, file, source);
  return file.dimension == 2 ? generate<2>(args, file, source) : generate<3>(args, file, source);
}

}  // namespace birp::cli
