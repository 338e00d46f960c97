#include "runtime_options.hpp"

#include <cstdio>
#include <string_view>
#include <tool_support.hpp>

namespace birp::runtime::app {

namespace tools = drivers::tools;

const char* const kUsage =
    R"(usage: birp-runtime MODEL.birp --follower-bus IF --leader-bus IF --arm left|right
                    [task frames] [options]

The robot loop (docs/runtime.md): brings the follower arm's CiA 402 drives up on its bus,
follows the leader's pose stream from the leader bus with the model's leader-follower
controller, one cycle per period (clock_nanosleep, absolute deadlines), and shuts down in order
on SIGINT / SIGTERM, after --duration, or once the motion is finished (--until-finished). The
leader's poses are taken in both formats of docs/leader-pose-protocol.md. Exit status 0 when the
motion was finished; 3 when the run ended in order without finishing it (no leader, a stale
leader, stopped early: the summary says which); 1 on a fault or failure; 2 on bad input (usage,
model blob, task, a bus configuration that does not fit, an FD leader on a classic interface).

Task frames (robot frame, m; those the follower's model uses are required):
  --start-left X,Y,Z   --start-right X,Y,Z   the hands' start frames
  --end-left X,Y,Z     --end-right X,Y,Z     the hands' end frames
  --object X,Y,Z       an object frame, repeatable, in the model's object order

Options:
  --arm left|right          the arm that follows (the other one leads, from the leader bus)
  --cycle-us US             control period, also the SYNC period (default 4000)
  --horizon N               receding-horizon steps (default 50, at most 100)
  --duration S              stop after S seconds of control (default: until a signal)
  --until-finished          stop once the motion is finished (the arm settled on its end)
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
  --no-realtime             do not try mlockall and SCHED_FIFO
  --priority P              SCHED_FIFO priority (default 80)
  --help
)";

namespace {

bool parse_vector(std::string_view text, Vec<double, 3>& v) {
  std::array<double, 3> values{};
  if (!tools::parse_csv_numbers(text, values)) return false;
  v = Vec<double, 3>(values[0], values[1], values[2]);
  return true;
}

template <typename T>
bool parse_bounded(std::string_view text, std::uint64_t min, std::uint64_t max, T& out) {
  std::uint64_t value = 0;
  if (!tools::parse_unsigned(text, value) || value < min || value > max) return false;
  out = static_cast<T>(value);
  return true;
}

bool parse_option(std::string_view arg, const char* value, RuntimeOptions& o) {
  Vec<double, 3> v;
  if (arg == "--follower-bus") {
    o.follower_bus = value;
  } else if (arg == "--leader-bus") {
    o.leader_bus = value;
  } else if (arg == "--arm") {
    const std::string_view arm = value;
    if (arm != "left" && arm != "right") return false;
    o.follower = arm == "left" ? Arm::Left : Arm::Right;
  } else if (arg == "--start-left" || arg == "--start-right" || arg == "--end-left" ||
             arg == "--end-right") {
    if (!parse_vector(value, v)) return false;
    const Arm arm = arg.ends_with("left") ? Arm::Left : Arm::Right;
    (arg.starts_with("--start") ? o.start : o.end)[index(arm)] = v;
  } else if (arg == "--object") {
    if (!parse_vector(value, v)) return false;
    o.objects.push_back(v);
  } else if (arg == "--cycle-us") {
    std::uint64_t us = 0;
    if (!parse_bounded(value, 100, 1'000'000, us)) return false;
    o.cycle_ns = static_cast<std::int64_t>(us) * 1000;
  } else if (arg == "--horizon") {
    return parse_bounded(value, 1, 100, o.horizon);
  } else if (arg == "--duration") {
    return tools::parse_double(value, o.duration_s) && o.duration_s > 0.0;
  } else if (arg == "--log") {
    o.log = value;
  } else if (arg == "--stale-ms") {
    return tools::parse_double(value, o.stale_ms) && o.stale_ms > 0.0;
  } else if (arg == "--leader-rate") {
    return tools::parse_double(value, o.leader_rate_hz) && o.leader_rate_hz > 0.0;
  } else if (arg == "--leader-format") {
    const std::string_view format = value;
    if (format != "classic" && format != "fd") return false;
    o.leader_format = format == "fd" ? drivers::FrameFormat::Fd : drivers::FrameFormat::Classic;
  } else if (arg == "--leader-base-id") {
    return parse_bounded(value, 0, 0x7FC, o.leader_base_id);
  } else if (arg == "--bitrate") {
    return parse_bounded(value, 10'000, 8'000'000, o.bitrate);
  } else if (arg == "--heartbeat-ms") {
    return parse_bounded(value, 1, 60'000, o.heartbeat_ms);
  } else if (arg == "--heartbeat-timeout-ms") {
    return parse_bounded(value, 1, 60'000, o.heartbeat_timeout_ms);
  } else if (arg == "--feedback-miss-limit") {
    return parse_bounded(value, 1, 100'000, o.feedback_miss_limit);
  } else if (arg == "--priority") {
    return parse_bounded(value, 1, 99, o.priority);
  } else {
    return false;
  }
  return true;
}

}  // namespace

bool parse_runtime_options(int argc, char** argv, RuntimeOptions& o) {
  for (int i = 1; i < argc; ++i) {
    const std::string_view arg = argv[i];
    if (arg == "--no-realtime") {
      o.realtime = false;
    } else if (arg == "--until-finished") {
      o.until_finished = true;
    } else if (!arg.starts_with("--")) {
      if (!o.model.empty()) {
        std::fprintf(stderr, "error: more than one model blob: %s\n", argv[i]);
        return false;
      }
      o.model = argv[i];
    } else if (i + 1 >= argc || !parse_option(arg, argv[i + 1], o)) {
      std::fprintf(stderr, "error: bad or incomplete option %s\n", argv[i]);
      return false;
    } else {
      ++i;
    }
  }
  if (o.model.empty() || o.follower_bus.empty() || o.leader_bus.empty() || !o.follower) {
    std::fprintf(stderr,
                 "error: MODEL.birp, --follower-bus, --leader-bus and --arm are required\n");
    return false;
  }
  if (o.heartbeat_timeout_ms <= o.heartbeat_ms) {
    std::fprintf(stderr, "error: --heartbeat-timeout-ms must exceed --heartbeat-ms\n");
    return false;
  }
  return true;
}

}  // namespace birp::runtime::app
