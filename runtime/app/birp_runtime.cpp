// birp-runtime: the robot loop (docs/runtime.md). Validates everything before touching a bus,
// then brings the commanded arms up (the follower, or both), controls them every period and
// shuts down in order.
#include <cstdio>
#include <drivers/bounded_file.hpp>
#include <drivers/bus_load.hpp>
#include <drivers/leader_pose.hpp>
#include <drivers/monotonic_clock.hpp>
#include <drivers/socket_can_bus.hpp>
#include <drivers/stop_request.hpp>
#include <linux/can.h>
#include <memory>
#include <runtime/robot_loop.hpp>
#include <runtime/run_outcome.hpp>
#include <string>
#include <string_view>
#include <vector>

#include "cycle_log_csv.hpp"
#include "realtime_setup.hpp"
#include "runtime_options.hpp"

namespace {

using namespace birp;
using namespace birp::runtime;
using app::RuntimeOptions;

constexpr int kExitFault = 1;
constexpr int kExitBadInput = 2;
constexpr int kExitNotFinished = 3;
constexpr std::int64_t kBringUpTimeoutNs = 30'000'000'000;

std::uint64_t controller_clock() {
  return static_cast<std::uint64_t>(drivers::monotonic_now_ns());
}

// Far above any blob of the robot's capacities (the pouring demo's is 3.4 KB): a bound, so that a
// device or a huge file given as the model is refused instead of read without end.
constexpr std::size_t kMaxModelBytes = std::size_t{1} << 20U;

bool read_model_file(const std::string& path, std::vector<std::byte>& bytes) {
  std::string text;
  std::string error;
  if (!drivers::read_bounded_file(path.c_str(), kMaxModelBytes, text, error)) {
    std::fprintf(stderr, "error: cannot read the model blob: %s\n", error.c_str());
    return false;
  }
  bytes.resize(text.size());
  for (std::size_t i = 0; i < text.size(); ++i)
    bytes[i] = static_cast<std::byte>(text[i]);
  return true;
}

const char* arm_name(Arm a) {
  return a == Arm::Left ? "left" : "right";
}

const char* mode_name(const RuntimeOptions& o) {
  return app::kRobotModeNames[o.mode == ControlMode::Synergistic ? 1 : 0].data();
}

// The arms the run commands: the follower, or both (what the controller commands once
// configured; the task's frames are checked also when configure() refused).
bool commands(const RuntimeOptions& o, Arm a) {
  return o.mode == ControlMode::Synergistic || a == *o.follower;
}

// The frames an arm's model uses must all be given: a default frame at the origin would
// silently move the task.
bool task_covers_arm(const CuriController::Model::Phase& model, Arm f, const RuntimeOptions& o) {
  bool ok = true;
  const auto require = [&](bool given, const char* option, const char* arm) {
    if (!given)
      std::fprintf(stderr, "error: the model uses this frame: give --%s-%s\n", option, arm);
    ok = ok && given;
  };
  for (std::size_t j = 0; j < model.frames; ++j) {
    switch (model.frame[j].kind) {
      case FrameKind::Start:
        require(o.start[index(f)].has_value(), "start", arm_name(f));
        break;
      case FrameKind::End:
        require(o.end[index(f)].has_value(), "end", arm_name(f));
        break;
      case FrameKind::RelativeStart:
        require(o.start[0].has_value(), "start", "left");
        require(o.start[1].has_value(), "start", "right");
        break;
      case FrameKind::RelativeEnd:
        require(o.end[0].has_value(), "end", "left");
        require(o.end[1].has_value(), "end", "right");
        break;
      case FrameKind::Object:
        if (const auto object = static_cast<std::size_t>(model.frame[j].object);
            object >= o.objects.size()) {
          std::fprintf(stderr, "error: the model uses object %zu: give %zu --object frames\n",
                       object, object + 1);
          ok = false;
        }
        break;
      case FrameKind::Relative:
        break;
    }
  }
  return ok;
}

// The commanded arms' models and, where a follower runs it, the relative-motion model (its
// relative_start and relative_end need both arms' starts and ends).
bool task_covers_model(const CuriController& controller, const RuntimeOptions& o) {
  bool ok = true;
  for (const Arm f : {Arm::Left, Arm::Right}) {
    if (!commands(o, f)) continue;
    ok = task_covers_arm(controller.model().of(f), f, o) && ok;
    if (controller.coupled(f)) ok = task_covers_arm(controller.model().relative, f, o) && ok;
  }
  return ok;
}

// Validates the blob and binds the commanded arms' models to the task: nothing has touched a bus
// yet.
bool configure_controller(const RuntimeOptions& o, CuriController& controller) {
  std::vector<std::byte> blob;
  if (!read_model_file(o.model, blob)) return false;
  if (o.objects.size() > TaskParameters<double, 3>::kMaxObjects) {
    std::fprintf(stderr, "error: at most %d --object frames\n",
                 TaskParameters<double, 3>::kMaxObjects);
    return false;
  }
  CuriChains chains;
  if (const Status s = make_curi_chains({}, chains); !is_ok(s)) {
    std::fprintf(stderr, "error: CURI's arm chains: %s\n", to_string(s));
    return false;
  }
  // The configured limits, within the description's (checked when read), on both chains: an
  // arm the mode does not command ignores its chain.
  for (auto& chain : chains) {
    for (int j = 0; o.joints && j < curi::kArmJoints; ++j) {
      chain.lower[j] = (*o.joints)[static_cast<std::size_t>(j)].lower;
      chain.upper[j] = (*o.joints)[static_cast<std::size_t>(j)].upper;
    }
  }
  ControllerConfig<double, curi::kArmJoints> config = curi_default_config();
  config.mode = o.mode;
  if (o.follower) config.follower = *o.follower;
  config.coordination = o.coordination;
  config.control_period = 1e-9 * static_cast<double>(o.cycle_ns);
  config.horizon = o.horizon;
  config.stale_timeout = 1e-3 * o.stale_ms;
  // The blob alone first, so that a corrupt one is told apart from a task that does not fit it.
  auto model = std::make_unique<CuriController::Model>();
  if (const BlobReport r = read_model_blob<double, 3, kCuriComponents, kCuriFrames>(blob, *model);
      !is_ok(r.status)) {
    std::fprintf(stderr, "error: %s is not a valid model blob: %s at byte %zu (%s)\n",
                 o.model.c_str(), to_string(r.status), r.offset, r.field);
    if (r.status == Status::DimensionMismatch && r.offset == blob::kStateOffset) {
      std::fprintf(stderr,
                   "this runtime runs position models: fit with birp fit --orientation off\n");
    }
    return false;
  }
  const BlobReport report = controller.configure(blob, task_parameters(o), config, chains);
  if (!is_ok(report.status)) {
    std::fprintf(stderr,
                 "error: the model (coordination %s) does not fit this task or configuration "
                 "(%s, --coordination %s): %s (%s)\n",
                 coordination_name(*model), mode_name(o),
                 kOnlineCoordinationNames[static_cast<std::size_t>(o.coordination)].data(),
                 to_string(report.status), report.field);
  }
  return task_covers_model(controller, o) && is_ok(report.status);
}

drivers::ArmConfig arm_config(const RuntimeOptions& o) {
  drivers::ArmConfig config = drivers::curi_arm_config();
  if (o.joints) {
    for (std::size_t j = 0; j < o.joints->size(); ++j) {
      config.joints[j].node_id = (*o.joints)[j].node_id;
      config.joints[j].scaling = (*o.joints)[j].scaling;
    }
  }
  config.cycle_period_ns = o.cycle_ns;
  config.nominal_bitrate = o.bitrate;
  config.heartbeat_period_ms = o.heartbeat_ms;
  config.heartbeat_timeout_ms = o.heartbeat_timeout_ms;
  config.feedback_miss_limit = o.feedback_miss_limit;
  return config;
}

// An arm's cyclic traffic on `bus`, plus the leader's poses when they share it (three classic
// frames of 8 bytes, or one FD frame of 48 without bit rate switch, per pose; worst-case
// stuffing).
bool bus_fits(const RuntimeOptions& o, const drivers::ArmConfig& config, const std::string& bus) {
  drivers::BusLoad load;
  const drivers::Status s = drivers::ArmMaster::check(config, load);
  if (s == drivers::Status::InvalidArgument) {
    std::fprintf(stderr, "error: the arm configuration is not a bus configuration\n");
    return false;
  }
  double leader = 0.0;
  if (o.mode == ControlMode::LeaderFollower && o.leader_bus == bus) {
    const bool fd = o.leader_format == drivers::FrameFormat::Fd;
    const drivers::FrameBits bits =
        drivers::frame_bits(o.leader_format, false, fd ? drivers::kLeaderPoseFdLength : 8);
    leader = (fd ? 1.0 : 3.0) * o.leader_rate_hz * bits.nominal_max / o.bitrate;
  }
  const double total = load.load_max + leader;
  std::printf("bus load on %s: %u frames per %lld us cycle, %.1f %% (worst case %.1f %%)",
              bus.c_str(), load.frames_per_cycle, static_cast<long long>(o.cycle_ns / 1000),
              100.0 * load.load_min, 100.0 * load.load_max);
  if (leader > 0.0) {
    std::printf(" + leader %.1f %% at %.0f Hz (%s)", 100.0 * leader, o.leader_rate_hz,
                o.leader_format == drivers::FrameFormat::Fd ? "FD" : "classic");
  }
  std::printf(" of %u bit/s; limit %.0f %%\n", o.bitrate, 100.0 * config.max_bus_load);
  if (s == drivers::Status::DoesNotFit || total > config.max_bus_load) {
    std::fflush(stdout);  // the numbers above first
    std::fprintf(stderr,
                 "error: this configuration does not fit the bus: worst case %.1f %% > %.0f %% "
                 "(lengthen --cycle-us or raise --bitrate)\n",
                 100.0 * total, 100.0 * config.max_bus_load);
    return false;
  }
  return true;
}

// The bus each commanded arm's drives are on.
const std::string& arm_bus(const RuntimeOptions& o, Arm a) {
  return o.mode == ControlMode::Synergistic ? o.arm_bus[index(a)] : o.follower_bus;
}

// The drives the bring-up enabled, once the loop controls (per arm when there are two).
void print_drives(const RuntimeOptions& o, const drivers::ArmConfig& config, Arm a) {
  const bool both = o.mode == ControlMode::Synergistic;
  std::printf("drives%s%s%s%s: %zu in operation enabled, cyclic synchronous position, nodes",
              both ? " of the " : "", both ? arm_name(a) : "", both ? " arm on " : "",
              both ? arm_bus(o, a).c_str() : "", config.joint_count);
  for (std::size_t j = 0; j < config.joint_count; ++j)
    std::printf("%s %u", j == 0 ? "" : ",", static_cast<unsigned>(config.joints[j].node_id));
  std::printf("\n");
}

// Every counter of docs/leader-pose-protocol.md, and what the run achieved (run_outcome.hpp).
void print_summary(const RobotLoop& loop, const RuntimeOptions& o, std::uint64_t control_cycles,
                   const RunAssessment& outcome) {
  const LoopStatistics& st = loop.statistics();
  std::printf("summary: %llu cycles (%llu controlled) of %lld us, %llu overruns\n",
              static_cast<unsigned long long>(loop.cycles()),
              static_cast<unsigned long long>(control_cycles),
              static_cast<long long>(o.cycle_ns / 1000),
              static_cast<unsigned long long>(st.overruns()));
  std::printf(
      "summary: controller compute median %.0f us (1 us bins), max %.1f us; whole cycle "
      "max %.1f us\n",
      1e-3 * static_cast<double>(st.median_ns()), 1e-3 * static_cast<double>(st.max_ns()),
      1e-3 * static_cast<double>(st.max_loop_ns()));
  std::printf("summary: statuses");
  for (const CycleStatus s :
       {CycleStatus::Tracking, CycleStatus::Finished, CycleStatus::WaitingForLeader,
        CycleStatus::HoldingStaleLeader, CycleStatus::HoldingNonFinite}) {
    std::printf("%s %s %llu", s == CycleStatus::Tracking ? "" : ",", to_string(s),
                static_cast<unsigned long long>(st.count(s)));
  }
  std::printf("\n");
  if (loop.has_leader()) {
    const drivers::LeaderPoseCounters& lc = loop.leader().counters();
    std::printf(
        "summary: leader on %s: %llu frames, %llu poses, %llu malformed, %llu missed in %llu "
        "gaps, %llu late or duplicate, %llu incomplete, %llu resyncs\n",
        o.leader_bus.c_str(), static_cast<unsigned long long>(lc.frames),
        static_cast<unsigned long long>(lc.poses), static_cast<unsigned long long>(lc.malformed),
        static_cast<unsigned long long>(lc.missed), static_cast<unsigned long long>(lc.gaps),
        static_cast<unsigned long long>(lc.late_or_duplicate),
        static_cast<unsigned long long>(lc.incomplete),
        static_cast<unsigned long long>(lc.resyncs));
  }
  const bool both = loop.drives(Arm::Left) && loop.drives(Arm::Right);
  for (const Arm a : {Arm::Left, Arm::Right}) {
    if (!loop.drives(a)) continue;
    const drivers::ArmCounters& ac = loop.arm(a).counters();
    std::printf(
        "summary: %s%sarm %s; %llu frames read, %llu foreign, %llu malformed, %llu not sent\n",
        both ? arm_name(a) : "", both ? " " : "", to_string(loop.arm(a).phase()),
        static_cast<unsigned long long>(ac.frames), static_cast<unsigned long long>(ac.foreign),
        static_cast<unsigned long long>(ac.malformed),
        static_cast<unsigned long long>(ac.tx_failures));
  }
  if (loop.failure() != LoopFailure::None) {
    std::printf("summary: FAILED: %s", to_string(loop.failure()));
    for (const Arm a : {Arm::Left, Arm::Right}) {
      const drivers::ArmFault& fault = loop.arm(a).fault();
      if (!loop.drives(a) || fault.kind == drivers::FaultKind::None) continue;
      const char* side = both ? arm_name(a) : "";
      const char* space = both ? " " : "";
      if (fault.joint < 0) std::printf(" (%s on the %s%sbus)", to_string(fault.kind), side, space);
      if (fault.joint >= 0)
        std::printf(" (%s at %s%sjoint %d)", to_string(fault.kind), side, space, fault.joint + 1);
    }
    if (loop.failure() == LoopFailure::ControllerStartFailed)
      std::printf(" (%s)", to_string(loop.start_status()));
    std::printf("\n");
  } else if (outcome.outcome == RunOutcome::Failed) {
    std::printf("summary: FAILED: %s\n", outcome.reason);
  } else if (outcome.outcome == RunOutcome::NotFinished) {
    std::printf("summary: not finished: %s\n", outcome.reason);
  } else {
    std::printf("summary: finished\n");
  }
}

// Both leader formats are received (CAN_RAW_FD_FRAMES); an FD leader needs the FD MTU as well.
bool open_leader_bus(drivers::SocketCanBus& bus, const RuntimeOptions& o) {
  if (!drivers::open_or_report(bus, o.leader_bus.c_str(), true)) return false;
  int mtu = 0;
  if (o.leader_format == drivers::FrameFormat::Fd &&
      (!is_ok(bus.interface_mtu(mtu)) || mtu != CANFD_MTU)) {
    std::fprintf(stderr,
                 "error: --leader-format fd, but %s is not a CAN FD interface (MTU %d, not %d): "
                 "the leader's frames could not arrive\n",
                 o.leader_bus.c_str(), mtu, static_cast<int>(CANFD_MTU));
    return false;
  }
  return true;
}

// The buses the mode needs, opened: the follower's and the leader's, or each arm's.
struct Buses {
  std::array<drivers::SocketCanBus, 2> arm;  // leader-follower: the follower's is arm[0]
  drivers::SocketCanBus leader;
};

int open_buses(const RuntimeOptions& o, Buses& buses) {
  if (o.mode == ControlMode::Synergistic) {
    for (const Arm a : {Arm::Left, Arm::Right}) {
      if (!drivers::open_or_report(buses.arm[index(a)], arm_bus(o, a).c_str(), false))
        return kExitFault;
    }
    return 0;
  }
  if (!drivers::open_or_report(buses.arm[0], o.follower_bus.c_str(), false)) return kExitFault;
  if (!open_leader_bus(buses.leader, o)) return buses.leader.is_open() ? kExitBadInput : kExitFault;
  return 0;
}

std::unique_ptr<RobotLoop> make_loop(const RuntimeOptions& o, CuriController& controller,
                                     Buses& buses) {
  if (o.mode == ControlMode::Synergistic) {
    return std::make_unique<RobotLoop>(controller, ArmBuses{buses.arm[0], buses.arm[1]},
                                       drivers::monotonic_now_ns);
  }
  return std::make_unique<RobotLoop>(controller, buses.arm[0], buses.leader,
                                     drivers::monotonic_now_ns);
}

// Every commanded arm's phase, for the line printed at each change of state.
void print_state(const RobotLoop& loop) {
  const bool both = loop.drives(Arm::Left) && loop.drives(Arm::Right);
  std::printf("state: %s (", to_string(loop.state()));
  const char* separator = "";
  for (const Arm a : {Arm::Left, Arm::Right}) {
    if (!loop.drives(a)) continue;
    std::printf("%s%s%sarm %s", separator, both ? arm_name(a) : "", both ? " " : "",
                to_string(loop.arm(a).phase()));
    separator = ", ";
  }
  std::printf(")\n");
}

// Paced by absolute deadlines; after an overrun the schedule restarts from now rather than
// running back-to-back cycles no drive could answer.
int run(const RuntimeOptions& o) {
  auto controller = std::make_unique<CuriController>();
  controller->set_clock(controller_clock);
  if (!configure_controller(o, *controller)) return kExitBadInput;
  const drivers::ArmConfig config = arm_config(o);
  LoopSetup setup;
  for (const Arm a : {Arm::Left, Arm::Right}) {
    if (!commands(o, a)) continue;
    if (!bus_fits(o, config, arm_bus(o, a))) return kExitBadInput;
    setup.arm[index(a)] = config;
  }
  if (o.check_only) {
    std::printf("check: the settings, the model and the task are valid; no bus was opened\n");
    return 0;
  }

  const double rate = 1e9 / static_cast<double>(o.cycle_ns);
  const double logged_s = o.duration_s > 0.0 ? o.duration_s + 60.0 : 600.0;
  std::vector<CycleRecord> log(o.log.empty() ? 0 : static_cast<std::size_t>(logged_s * rate));
  auto buses = std::make_unique<Buses>();
  if (const int status = open_buses(o, *buses); status != 0) return status;
  if (o.realtime) (void)app::enter_realtime(o.priority);
  drivers::install_stop_handlers();

  const std::unique_ptr<RobotLoop> loop = make_loop(o, *controller, *buses);
  std::int64_t next = drivers::monotonic_now_ns();
  setup.leader_base_id = o.leader_base_id;
  setup.log = log;
  if (const drivers::Status s = loop->start(setup, next); !is_ok(s)) {
    std::fprintf(stderr, "error: the arm master refused to start: %s\n", to_string(s));
    return kExitFault;
  }
  if (o.mode == ControlMode::Synergistic) {
    std::printf("bringing up both arms: the left arm on %s, the right arm on %s\n",
                arm_bus(o, Arm::Left).c_str(), arm_bus(o, Arm::Right).c_str());
  } else {
    std::printf("bringing up the %s arm on %s, leader on %s\n", arm_name(*o.follower),
                o.follower_bus.c_str(), o.leader_bus.c_str());
  }
  std::fflush(stdout);
  const std::int64_t begin = next;
  std::int64_t control_start = 0;
  std::uint64_t control_cycles = 0;
  StopCause cause = StopCause::None;
  while (loop->state() != LoopState::Done) {
    const std::int64_t now = drivers::monotonic_now_ns();
    const bool timed_out = control_start == 0 && now - begin > kBringUpTimeoutNs;
    const bool elapsed = control_start != 0 && o.duration_s > 0.0 &&
                         1e-9 * static_cast<double>(now - control_start) >= o.duration_s;
    const bool finished = o.until_finished && loop->statistics().count(CycleStatus::Finished) > 0;
    if (cause == StopCause::None) {
      if (drivers::stop_requested()) cause = StopCause::Signal;
      if (elapsed) cause = StopCause::Duration;
      if (finished) cause = StopCause::Finished;
      if (timed_out) cause = StopCause::BringUpTimeout;
      if (cause == StopCause::BringUpTimeout)
        std::fprintf(stderr, "error: the drives did not come up within 30 s\n");
      if (cause == StopCause::Finished) std::printf("the motion is finished: shutting down\n");
      if (cause != StopCause::None) loop->request_shutdown();
    }
    const LoopState before = loop->state();
    loop->cycle(now);
    if (loop->state() == LoopState::Controlling) ++control_cycles;
    if (before != loop->state()) {
      if (loop->state() == LoopState::Controlling) control_start = now;
      // Once per change of state, never in steady cycling.
      print_state(*loop);
      for (const Arm a : {Arm::Left, Arm::Right}) {
        if (loop->state() == LoopState::Controlling && loop->drives(a)) print_drives(o, config, a);
      }
      std::fflush(stdout);
    }
    next += o.cycle_ns;
    if (drivers::monotonic_now_ns() > next) {
      loop->add_overrun();
      next = drivers::monotonic_now_ns() + o.cycle_ns;
    }
    drivers::sleep_until_ns(next);
  }
  const RunAssessment outcome = assess_run(*loop, cause);
  print_summary(*loop, o, control_cycles, outcome);
  if (!o.log.empty()) {
    const app::CycleLogColumns columns{loop->has_leader(),
                                       {loop->drives(Arm::Left), loop->drives(Arm::Right)}};
    if (!app::write_cycle_log_csv(o.log, {log.data(), loop->logged()}, columns)) return kExitFault;
    std::printf("log: %zu cycles in %s%s\n", loop->logged(), o.log.c_str(),
                loop->unlogged() > 0 ? " (the buffer filled: later cycles not logged)" : "");
  }
  switch (outcome.outcome) {
    case RunOutcome::Finished:
      return 0;
    case RunOutcome::NotFinished:
      return kExitNotFinished;
    case RunOutcome::Failed:
      break;
  }
  return kExitFault;
}

}  // namespace

int main(int argc, char** argv) {
  RuntimeOptions options;
  switch (app::parse_runtime_options(argc, argv, options)) {
    case app::ParseResult::Help:
      std::fputs(app::kUsage, stdout);
      return 0;
    case app::ParseResult::BadInput:
      std::fprintf(stderr, "(birp-runtime --help for the options)\n");
      return kExitBadInput;
    case app::ParseResult::Run:
      break;
  }
  return run(options);
}
