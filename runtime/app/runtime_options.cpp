#include "runtime_options.hpp"

#include <CLI/CLI.hpp>
#include <algorithm>
#include <cmath>
#include <cstdio>

#include "runtime_config.hpp"
#include "task_file.hpp"

namespace birp::runtime::app {

const char* const kUsage =
    R"(usage: birp-runtime [MODEL.birp] [--config FILE] [--follower-bus IF] [--leader-bus IF]
                    [--arm left|right] [task frames] [options]
       birp-runtime [MODEL.birp] --mode synergistic --left-bus IF --right-bus IF
                    [task frames] [options]

The robot loop (docs/runtime.md). Leader-follower (the default): brings the follower arm's
CiA 402 drives up on its bus and follows the leader's pose stream from the leader bus with the
model's leader-follower controller. Synergistic: brings both arms up, each on its own bus (14
drives do not fit one), and runs the model's synergistic controller, the arms coordinated every
cycle, no leader. One cycle per period (clock_nanosleep, absolute deadlines); a fault on either
arm quick-stops both; shuts down in order on SIGINT / SIGTERM, after --duration, or once the
motion is finished (--until-finished). The leader's poses are taken in both formats of
docs/leader-pose-protocol.md. Exit status 0 when the motion was finished; 3 when the run ended in
order without finishing it (no leader, a stale leader, stopped early: the summary says which); 1
on a fault or failure; 2 on bad input (usage, model blob, task, a bus configuration that does
not fit, an FD leader on a classic interface).

Settings come from the configuration file (--config, TOML; docs/runtime.md), then from the
command line over it: every option below but --config and --check has a key of the same name
there (dashes as underscores; --no-realtime is `realtime = false`; MODEL.birp is `model`), the
task frames go in a [task] table (--task is its `file`), the drives' node IDs, scaling and
limits in seven [[joints]] tables (the same on each driven arm's bus). MODEL.birp, the buses and
(leader-follower) --arm are required from one or the other.

Task frames (robot frame, m; those the commanded arms' models use are required):
  --task FILE.json     a task file as birp fit and birp generate write it (all of its frames;
                       the options below replace what it says)
  --start-left X,Y,Z   --start-right X,Y,Z   the hands' start frames
  --end-left X,Y,Z     --end-right X,Y,Z     the hands' end frames
  --object X,Y,Z[,QX,QY,QZ,QW]  an object frame, turned by the unit quaternion if one is
                       given; repeatable, in the model's object order

Options:
  --config FILE             read the settings from FILE first
  --check                   validate the settings, the model and the task, print the bus
                            load, and exit (0 when all is well) without opening a bus
  --mode leader-follower|synergistic
                            one follower arm and a leader stream (default), or both arms;
                            given here, the file's settings of the other mode are set aside
  --arm left|right          leader-follower: the arm that follows (the other one leads, from
                            the leader bus)
  --follower-bus IF         leader-follower: the follower's drives (may be the leader bus)
  --leader-bus IF           leader-follower: the leader's poses
  --left-bus IF             synergistic: the left arm's drives
  --right-bus IF            synergistic: the right arm's drives (another interface)
  --coordination as-fitted|relative-frames|independent
                            what the commanded arms run of the model's coordination: all of it
                            (default: the relative frames and a follower's relative-motion
                            cost; a relative-motion cost in synergistic mode, or arms that
                            would ignore each other, are refused), the relative frames only
                            (a relative-motion cost left out), or nothing (each arm on its own
                            frames, ignoring the other)
  --cycle-us US             control period, also the SYNC period (default 4000)
  --horizon N               receding-horizon steps (default 50, at most 100)
  --duration S              stop after S seconds of control (default: until a signal)
  --until-finished          stop once the motion is finished (the arm settled on its end;
                            --no-until-finished undoes it)
  --log FILE                CSV, one line per cycle, written after the loop
  --stale-ms MS             leader silence before decelerating and holding (default 50)
  --leader-rate HZ          the leader's pose rate, for the bus load when it shares the bus
                            (default 100)
  --leader-format classic|fd  what the leader sends: three classic frames per pose (default)
                            or one 48-byte CAN FD frame (the leader bus must have the FD MTU)
  --leader-base-id ID       first identifier of the leader-pose set (default 0x680)
  --bitrate B               the buses' bit rate (default 1000000)
  --heartbeat-ms MS         the drives' heartbeat period (default 100)
  --heartbeat-timeout-ms MS silence that faults a drive (default 200)
  --feedback-miss-limit N   consecutive cycles without feedback that fault a drive (default 10)
  --no-realtime             do not try mlockall and SCHED_FIFO (--realtime undoes it)
  --priority P              SCHED_FIFO priority (default 80)
  --help
)";

namespace {

// "A,B,C" into numbers by CLI11's own conversion; empty unless every field is a finite number.
std::vector<double> numbers(const std::string& text) {
  std::vector<double> out;
  for (const std::string& field : CLI::detail::split(text, ',')) {
    double v = 0.0;
    if (!CLI::detail::lexical_cast(CLI::detail::trim_copy(field), v) || !std::isfinite(v))
      return {};
    out.push_back(v);
  }
  return out;
}

// "X,Y,Z" into a position, for CLI11 (which reports the option's name with the message).
Vec<double, 3> parse_position(const std::string& text) {
  const std::vector<double> v = numbers(text);
  if (v.size() != 3) throw CLI::ValidationError("'" + text + "' is not X,Y,Z (three numbers in m)");
  return {v[0], v[1], v[2]};
}

// "X,Y,Z" or "X,Y,Z,QX,QY,QZ,QW".
ObjectFrame parse_object(const std::string& text) {
  const std::vector<double> v = numbers(text);
  ObjectFrame object;
  std::optional<Eigen::Quaterniond> orientation;
  if (v.size() == 7) orientation = unit_quaternion({v[3], v[4], v[5], v[6]});
  if (v.size() == 3 || orientation) {
    object.position = {v[0], v[1], v[2]};
    if (orientation) object.orientation = *orientation;
  } else {
    throw CLI::ValidationError("'" + text +
                               "' is not X,Y,Z or X,Y,Z,QX,QY,QZ,QW (m, and a unit quaternion)");
  }
  return object;
}

// Integral ranges as integers, so that the message reads "not in range 1 to 100".
CLI::Range range(Range r) {
  if (r.min == std::floor(r.min) && r.max == std::floor(r.max)) {
    return CLI::Range(static_cast<std::int64_t>(r.min), static_cast<std::int64_t>(r.max));
  }
  return CLI::Range(r.min, r.max);
}

// Each mode's buses and arm, required, and the other mode's refused: a setting that would be
// ignored is a mistake to report, not to run with.
bool buses_fit_mode(const RuntimeOptions& o) {
  const bool synergistic = o.mode == ControlMode::Synergistic;
  const auto& left = o.arm_bus[index(Arm::Left)];
  const auto& right = o.arm_bus[index(Arm::Right)];
  const char* problem = nullptr;
  if (o.model.empty()) {
    problem = "MODEL.birp is required";
  } else if (!synergistic && (o.follower_bus.empty() || o.leader_bus.empty() || !o.follower)) {
    problem = "--follower-bus, --leader-bus and --arm are required in leader-follower mode";
  } else if (!synergistic && (!left.empty() || !right.empty())) {
    problem = "--left-bus and --right-bus are for --mode synergistic";
  } else if (synergistic && (left.empty() || right.empty())) {
    problem = "--left-bus and --right-bus are required in synergistic mode";
  } else if (synergistic && left == right) {
    problem = "--left-bus and --right-bus must differ: each arm's drives need their own bus";
  } else if (synergistic && (!o.follower_bus.empty() || !o.leader_bus.empty() || o.follower)) {
    problem = "--arm, --follower-bus and --leader-bus are for leader-follower mode";
  }
  if (problem == nullptr) return true;
  std::fprintf(stderr, "error: %s (on the command line or in the configuration file)\n", problem);
  return false;
}

// A mode chosen on the command line sets aside the configuration file's settings of the other
// mode (the shipped file names leader-follower's buses); given in one source, they conflict.
void set_aside_other_mode(const CLI::App& app, RuntimeOptions& o) {
  if (o.mode == ControlMode::Synergistic) {
    if (app.count("--follower-bus") == 0) o.follower_bus.clear();
    if (app.count("--leader-bus") == 0) o.leader_bus.clear();
    if (app.count("--arm") == 0) o.follower.reset();
  } else {
    if (app.count("--left-bus") == 0) o.arm_bus[index(Arm::Left)].clear();
    if (app.count("--right-bus") == 0) o.arm_bus[index(Arm::Right)].clear();
  }
}

}  // namespace

ParseResult parse_runtime_options(int argc, const char* const* argv, RuntimeOptions& o) {
  CLI::App app("birp-runtime");
  app.set_help_flag();  // kUsage is the help
  // An option given twice: the later one counts, as with the file and the command line.
  app.option_defaults()->multi_option_policy(CLI::MultiOptionPolicy::TakeLast);
  bool help = false;
  app.add_flag("--help,-h", help);
  std::string file_error;
  // Defined first: CLI11 applies options in the order they are defined, so every other option
  // lands over what the file said.
  app.add_option("--config", o.config)
      ->multi_option_policy(CLI::MultiOptionPolicy::Throw)  // one file, not a merge of several
      ->each([&](const std::string& path) {
        if (!read_runtime_config(path, o, file_error)) throw CLI::ValidationError(file_error);
      });
  // Before the frames: those given on the command line replace the file's.
  app.add_option("--task")->each([&](const std::string& path) {
    if (!read_task_file(path, o, file_error)) throw CLI::ValidationError(file_error);
  });
  app.add_option("model", o.model);
  app.add_option("--mode")
      ->check(
          CLI::IsMember(std::vector<std::string>(kRobotModeNames.begin(), kRobotModeNames.end())))
      ->each([&](const std::string& name) { o.mode = *robot_mode(name); });
  app.add_option("--follower-bus", o.follower_bus);
  app.add_option("--leader-bus", o.leader_bus);
  app.add_option("--left-bus", o.arm_bus[index(Arm::Left)]);
  app.add_option("--right-bus", o.arm_bus[index(Arm::Right)]);
  app.add_option("--arm")
      ->check(CLI::IsMember({"left", "right"}))
      ->each([&](const std::string& arm) { o.follower = arm == "left" ? Arm::Left : Arm::Right; });
  app.add_option("--coordination")
      ->check(CLI::IsMember(std::vector<std::string>(kOnlineCoordinationNames.begin(),
                                                     kOnlineCoordinationNames.end())))
      ->each([&](const std::string& name) { o.coordination = *online_coordination(name); });
  const std::array<std::pair<const char*, std::optional<Vec<double, 3>>*>, 4> frames{
      {{"--start-left", &o.start[index(Arm::Left)]},
       {"--start-right", &o.start[index(Arm::Right)]},
       {"--end-left", &o.end[index(Arm::Left)]},
       {"--end-right", &o.end[index(Arm::Right)]}}};
  for (const auto& entry : frames) {
    std::optional<Vec<double, 3>>* frame = entry.second;  // a structured binding is not captured
    app.add_option(entry.first)->each([frame](const std::string& text) {
      *frame = parse_position(text);
    });
  }
  bool objects_given = false;
  app.add_option("--object")
      ->multi_option_policy(CLI::MultiOptionPolicy::TakeAll)
      ->each([&](const std::string& text) {
        if (!objects_given) o.objects.clear();  // the command line's list replaces the file's
        objects_given = true;
        o.objects.push_back(parse_object(text));
      });
  std::int64_t cycle_us = 0;
  app.add_option("--cycle-us", cycle_us)->check(range(kCycleUs));
  app.add_option("--horizon", o.horizon)->check(range(kHorizon));
  app.add_option("--duration", o.duration_s)->check(CLI::PositiveNumber);
  app.add_flag("--until-finished,!--no-until-finished", o.until_finished);
  app.add_flag("--check", o.check_only);
  app.add_option("--log", o.log);
  app.add_option("--stale-ms", o.stale_ms)->check(CLI::PositiveNumber);
  app.add_option("--leader-rate", o.leader_rate_hz)->check(CLI::PositiveNumber);
  app.add_option("--leader-format")
      ->check(CLI::IsMember({"classic", "fd"}))
      ->each([&](const std::string& format) {
        o.leader_format = format == "fd" ? drivers::FrameFormat::Fd : drivers::FrameFormat::Classic;
      });
  app.add_option("--leader-base-id", o.leader_base_id)->check(range(kLeaderBaseId));
  app.add_option("--bitrate", o.bitrate)->check(range(kBitrate));
  app.add_option("--heartbeat-ms", o.heartbeat_ms)->check(range(kHeartbeatMs));
  app.add_option("--heartbeat-timeout-ms", o.heartbeat_timeout_ms)->check(range(kHeartbeatMs));
  app.add_option("--feedback-miss-limit", o.feedback_miss_limit)->check(range(kFeedbackMissLimit));
  app.add_flag("!--no-realtime,--realtime", o.realtime);
  app.add_option("--priority", o.priority)->check(range(kPriority));
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    if (help) return ParseResult::Help;
    std::fprintf(stderr, "error: %s\n", file_error.empty() ? e.what() : file_error.c_str());
    return ParseResult::BadInput;
  }
  if (help) return ParseResult::Help;
  if (app.count("--cycle-us") > 0) o.cycle_ns = cycle_us * 1000;
  if (app.count("--mode") > 0) set_aside_other_mode(app, o);
  if (!buses_fit_mode(o)) return ParseResult::BadInput;
  if (o.heartbeat_timeout_ms <= o.heartbeat_ms) {
    std::fprintf(stderr, "error: --heartbeat-timeout-ms must exceed --heartbeat-ms\n");
    return ParseResult::BadInput;
  }
  return ParseResult::Run;
}

TaskParameters<double, 3> task_parameters(const RuntimeOptions& o) {
  TaskParameters<double, 3> task;
  for (const Arm a : {Arm::Left, Arm::Right}) {
    if (o.start[index(a)]) task.start[index(a)] = TaskFrame<double, 3>::at(*o.start[index(a)]);
    if (o.end[index(a)]) task.end[index(a)] = TaskFrame<double, 3>::at(*o.end[index(a)]);
  }
  task.object_count = std::min<std::size_t>(o.objects.size(), task.objects.size());
  for (std::size_t i = 0; i < task.object_count; ++i)
    task.objects[i] = TaskFrame<double, 3>::fixed(o.objects[i].orientation.toRotationMatrix(),
                                                  o.objects[i].position);
  return task;
}

}  // namespace birp::runtime::app
