// The robot loop's soak (issue 12): the CURI controller on the golden model, the simulated arm
// and a randomly moving, sometimes faulty leader for BIRP_SOAK_CYCLES cycles (default 50 000, so
// that the sanitizer stage stays fast; 10^6 by hand), seeded (BIRP_SOAK_SEED overrides the seed),
// the whole run inside one AllocationScope. Every cycle is checked where the loop shows it: the
// targets as they went onto the bus (the master's RPDOs, decoded on the drives' side), the joints
// measured, the loop's state and the status of the controlled cycle, the receiver's view; the
// rig's log is checked record by record while it lasts (its first 20 000 cycles). The receiver's
// counters must add up to what was injected, so that the run cannot pass vacuously. Compute times
// are printed, never asserted.
#include <algorithm>
#include <array>
#include <chrono>
#include <cinttypes>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <drivers/can_frame.hpp>
#include <drivers/cob_id.hpp>
#include <drivers/joint_scaling.hpp>
#include <drivers/leader_pose.hpp>
#include <drivers/leader_pose_receiver.hpp>
#include <memory>
#include <optional>
#include <random>
#include <runtime/cycle_io.hpp>
#include <runtime/cycle_record.hpp>
#include <runtime/robot_loop.hpp>
#include <string>

#include <gtest/gtest.h>

#include "../../support/allocation_counter.hpp"
#include "../../support/memory_can_bus.hpp"
#include "robot_loop_rig.hpp"

namespace birp::runtime {
namespace {

using testing::g_now;
using testing::LoopRig;
using Point = std::array<double, 3>;

constexpr std::uint64_t kDefaultCycles = 50'000;
// Fewer cycles would not leave room for one fault of every kind.
constexpr std::uint64_t kMinCycles = 5'000;
constexpr std::uint64_t kDefaultSeed = 0x50A6'2024'0012'0001;
constexpr std::uint64_t kSlotCycles = 5;  // the leader sends at 50 Hz, as the rig's circle does
constexpr double kSlotSeconds = 0.02;
// No fault starts in the run's last cycles, so that every one has ended (and been counted).
constexpr std::uint64_t kQuietTailCycles = 250;
// The leader's hand wanders within this ball in front of the robot, around the rig's circle.
constexpr Point kCentre{0.6, 0.0, 1.0};
constexpr double kWorkspaceRadius = 0.12;

std::uint64_t env_or(const char* name, std::uint64_t fallback) {
  const char* text = std::getenv(name);
  if (text == nullptr || *text == '\0') return fallback;
  char* end = nullptr;
  const std::uint64_t value = std::strtoull(text, &end, 0);
  return end != nullptr && *end == '\0' ? value : fallback;
}

// Real time for the loop's and the controller's own timing (the cycles run on g_now).
std::int64_t loop_clock_ns() {
  return std::chrono::duration_cast<std::chrono::nanoseconds>(
             std::chrono::steady_clock::now().time_since_epoch())
      .count();
}
std::uint64_t controller_clock_ns() {
  return static_cast<std::uint64_t>(loop_clock_ns());
}

double distance(const Point& a, const Point& b) {
  return std::hypot(a[0] - b[0], a[1] - b[1], a[2] - b[2]);
}

enum class Fault : std::uint8_t {
  Silence,          // 3..20 samples not sent (60..400 ms): the stream goes stale, then resumes;
                    // half the time the sender rebooted (its counter and its clock restart)
  Duplicate,        // a sample sent twice
  Late,             // a sample from 1..8 samples ago sent again after the newest (reordered)
  Gap,              // the sequence jumps by 2..100
  Jump,             // the position jumps implausibly: a glitch of 1..8 samples, or for good
  DroppedFragment,  // one of a sample's three frames lost
  Malformed,        // a malformed frame of the set among a sample's frames
};
constexpr std::size_t kFaultKinds = 7;

const char* fault_name(Fault fault) {
  switch (fault) {
    case Fault::Silence:
      return "silences";
    case Fault::Duplicate:
      return "duplicates";
    case Fault::Late:
      return "late samples";
    case Fault::Gap:
      return "sequence gaps";
    case Fault::Jump:
      return "implausible jumps";
    case Fault::DroppedFragment:
      return "dropped fragments";
    case Fault::Malformed:
      return "malformed frames";
  }
  return "?";
}

// What the leader did, for the receiver's counters to be checked against.
struct Injected {
  std::array<std::uint64_t, kFaultKinds> faults{};
  std::uint64_t restarts = 0;            // silences after which the sender rebooted
  std::uint64_t missed = 0;              // sequence numbers skipped by the gaps
  std::uint64_t glitches = 0;            // jumps that came back (after 1..8 samples)
  std::uint64_t confirmed_glitches = 0;  // of them, long enough to be confirmed (>= 5 samples)
  std::uint64_t teleports = 0;           // jumps for good
  std::uint64_t frames = 0;              // frames sent on the leader set
  std::uint64_t complete = 0;            // samples all three frames of which were sent
  std::uint64_t send_failures = 0;       // frames the bus or the encoder refused (none expected)

  [[nodiscard]] std::uint64_t count(Fault fault) const {
    return faults[static_cast<std::size_t>(fault)];
  }
};

// The leader: a hand wandering smoothly and at random within the workspace ball (a random goal
// every 0.5..3 s, followed through two first-order lags, so it stays inside the ball and below
// 0.8 m/s), its pose sent every kSlotCycles cycles in the classic format, with a fault now and
// then: one at a time, 10..40 clean samples apart, the first seven one of each kind in a random
// order, then any.
class SoakLeader {
 public:
  SoakLeader(std::mt19937_64& rng, birp::testing::MemoryCanBus& bus) : rng_(rng), bus_(bus) {
    hand_ = kCentre;
    stage_ = kCentre;
    goal_ = kCentre;
    sequence_ = static_cast<std::uint32_t>(rng_());
    for (std::size_t k = 0; k < kFaultKinds; ++k)
      round_[k] = static_cast<Fault>(k);
    std::shuffle(round_.begin(), round_.end(), rng_);
  }

  // One sample period, at `now_ns`: the hand moves, then its pose is sent unless a fault says
  // otherwise. No new fault starts unless `faults_allowed`.
  void slot(std::int64_t now_ns, bool faults_allowed) {
    move();
    ++slots_;
    if (silence_left_ == 0 && glitch_left_ == 0) start_fault(faults_allowed);
    if (silence_left_ > 0) {
      ++sequence_;  // the sender counts on: its samples are lost on the way
      if (--silence_left_ == 0) {
        if (restart_) {  // the sender rebooted: a new counter, its clock from 10 ms again
          sequence_ = static_cast<std::uint32_t>(rng_());
          clock_offset_us_ =
              10'000 - (now_ns + static_cast<std::int64_t>(kSlotCycles) * 4'000'000) / 1000;
        }
        history_count_ = 0;
      }
      return;
    }
    silent_ = false;
    drivers::LeaderPoseMessage message;
    message.pose.position = hand_;
    if (glitch_left_ > 0) {
      for (std::size_t i = 0; i < 3; ++i)
        message.pose.position[i] += glitch_offset_[i];
      --glitch_left_;
    }
    const double angle = 0.4 * std::sin(0.05 * static_cast<double>(slots_) * kSlotSeconds);
    message.pose.orientation = {0.0, 0.0, std::sin(0.5 * angle), std::cos(0.5 * angle)};
    if (fault_now_ == Fault::Gap) {
      const std::uint32_t step = uniform_u32(2, 100);
      sequence_ += step - 1;
      injected_.missed += step - 1;
    }
    message.sequence = sequence_++;
    // The sender's clock, with the jitter of its sampling (always increasing: 20 +- 3 ms apart).
    const std::int64_t jitter = static_cast<std::int64_t>(uniform_u32(0, 3000)) - 1500;
    message.timestamp_us = static_cast<std::uint64_t>(now_ns / 1000 + clock_offset_us_ + jitter);
    const bool drop = fault_now_ == Fault::DroppedFragment;
    const bool malformed = fault_now_ == Fault::Malformed;
    send(message, drop ? static_cast<int>(uniform_u32(0, 2)) : -1,
         malformed ? static_cast<int>(uniform_u32(0, 3)) : -1);
    if (fault_now_ == Fault::Duplicate) send(message, -1, -1);
    if (fault_now_ == Fault::Late) {
      const std::uint32_t back = uniform_u32(1, std::min<std::uint32_t>(8, history_count_));
      send(history_[(history_head_ + kHistory - back) % kHistory], -1, -1);
    }
    history_[history_head_] = message;
    history_head_ = (history_head_ + 1) % kHistory;
    history_count_ = std::min<std::uint32_t>(history_count_ + 1, kHistory);
    fault_now_.reset();
  }

  // From a silence's first silent slot until the first sample after it has been sent.
  [[nodiscard]] bool in_silence() const { return silent_; }
  [[nodiscard]] const Injected& injected() const { return injected_; }

 private:
  static constexpr std::uint32_t kHistory = 8;

  std::uint32_t uniform_u32(std::uint32_t lo, std::uint32_t hi) {
    return std::uniform_int_distribution<std::uint32_t>(lo, hi)(rng_);
  }
  double uniform(double lo, double hi) {
    return std::uniform_real_distribution<double>(lo, hi)(rng_);
  }

  // Uniform in the ball of `radius` around the origin.
  Point random_offset(double radius) {
    Point p{};
    do {
      for (double& x : p)
        x = uniform(-1.0, 1.0);
    } while (p[0] * p[0] + p[1] * p[1] + p[2] * p[2] > 1.0);
    for (double& x : p)
      x *= radius;
    return p;
  }
  Point random_point(double radius) {
    const Point offset = random_offset(radius);
    return {kCentre[0] + offset[0], kCentre[1] + offset[1], kCentre[2] + offset[2]};
  }

  void move() {
    if (goal_slots_-- == 0) {
      goal_ = random_point(kWorkspaceRadius);
      goal_slots_ = uniform_u32(25, 150);
    }
    constexpr double kStage = kSlotSeconds / 0.6;
    constexpr double kHand = kSlotSeconds / 0.3;
    for (std::size_t i = 0; i < 3; ++i) {
      stage_[i] += kStage * (goal_[i] - stage_[i]);
      hand_[i] += kHand * (stage_[i] - hand_[i]);
    }
  }

  Fault next_kind() {
    if (faults_started_ < kFaultKinds) return round_[faults_started_];
    return static_cast<Fault>(uniform_u32(0, kFaultKinds - 1));
  }

  void start_fault(bool faults_allowed) {
    if (!faults_allowed) return;
    if (cooldown_ > 0) {
      --cooldown_;
      return;
    }
    Fault kind = next_kind();
    if (kind == Fault::Late && history_count_ == 0) return;  // nothing sent yet to be late with
    ++faults_started_;
    ++injected_.faults[static_cast<std::size_t>(kind)];
    cooldown_ = uniform_u32(10, 40);
    switch (kind) {
      case Fault::Silence:
        silence_left_ = uniform_u32(3, 20);
        silent_ = true;
        restart_ = uniform_u32(0, 1) == 1;
        if (restart_) ++injected_.restarts;
        break;
      case Fault::Jump:
        if (uniform_u32(0, 1) == 1) {
          glitch_left_ = uniform_u32(1, 8);
          ++injected_.glitches;
          if (glitch_left_ >= 5) ++injected_.confirmed_glitches;
          // 10..25 cm off in a random direction: 5..12.5 m/s over one sample.
          Point direction = random_offset(1.0);
          double norm = distance(direction, {});
          while (norm < 0.1) {
            direction = random_offset(1.0);
            norm = distance(direction, {});
          }
          const double size = uniform(0.1, 0.25);
          for (std::size_t i = 0; i < 3; ++i)
            glitch_offset_[i] = size * direction[i] / norm;
        } else {
          // For good: the hand is somewhere else, at least 6 cm away (3 m/s over one sample).
          Point there = random_point(kWorkspaceRadius);
          while (distance(there, hand_) < 0.06)
            there = random_point(kWorkspaceRadius);
          hand_ = there;
          stage_ = there;
          goal_ = there;
          ++injected_.teleports;
        }
        break;
      default:
        fault_now_ = kind;
        break;
    }
  }

  // The three frames of a sample, without part `drop` (-1: none), and a malformed frame of the
  // set before frame `malformed_at` (3: after the last; -1: none).
  void send(const drivers::LeaderPoseMessage& message, int drop, int malformed_at) {
    std::array<drivers::CanFrame, 3> frames{};
    if (!is_ok(drivers::encode_leader_pose(message, drivers::kLeaderPoseDefaultBaseId, frames))) {
      ++injected_.send_failures;
      return;
    }
    for (int i = 0; i <= 3; ++i) {
      if (i == malformed_at) transmit(malformed(frames));
      if (i < 3 && i != drop) transmit(frames[static_cast<std::size_t>(i)]);
    }
    if (drop < 0) ++injected_.complete;
  }

  void transmit(const drivers::CanFrame& frame) {
    if (is_ok(bus_.send(frame))) {
      ++injected_.frames;
    } else {
      ++injected_.send_failures;
    }
  }

  // One of the ways a frame of the set can be malformed (docs/leader-pose-protocol.md), made
  // from a sample's good frames.
  drivers::CanFrame malformed(const std::array<drivers::CanFrame, 3>& frames) {
    drivers::CanFrame frame = frames[uniform_u32(0, 2)];
    const auto part = static_cast<std::uint8_t>(frame.id - drivers::kLeaderPoseDefaultBaseId);
    switch (uniform_u32(0, 7)) {
      case 0:  // short
        frame.length = 7;
        break;
      case 1:  // another version
        frame.data[0] = static_cast<std::uint8_t>(0x20U | part);
        break;
      case 2:  // a part that does not match the identifier
        frame.data[0] = static_cast<std::uint8_t>(0x10U | ((part + 1U) % 3U));
        break;
      case 3:  // -32768 in the orientation, never produced
        frame = frames[1];
        frame.data[2] = 0x00;
        frame.data[3] = 0x80;
        break;
      case 4:  // a vector part too long for a rotation
        frame = frames[1];
        frame.data[2] = 0xFF;
        frame.data[3] = 0x7F;
        frame.data[4] = 0xFF;
        frame.data[5] = 0x7F;
        break;
      case 5:  // a remote frame
        frame.remote = true;
        break;
      case 6:  // an FD frame on a classic identifier
        frame.fd = true;
        break;
      default:  // an FD pose of another version
        frame = drivers::CanFrame{};
        frame.id = drivers::kLeaderPoseDefaultBaseId + 3;
        frame.fd = true;
        frame.length = drivers::kLeaderPoseFdLength;
        frame.data[0] = 0x2F;
        break;
    }
    return frame;
  }

  std::mt19937_64& rng_;
  birp::testing::MemoryCanBus& bus_;
  Point hand_{};
  Point stage_{};
  Point goal_{};
  std::uint32_t goal_slots_ = 0;
  std::uint64_t slots_ = 0;
  std::uint32_t sequence_ = 0;
  std::int64_t clock_offset_us_ = 0;  // of the sender's clock from ours, changed by a reboot
  std::array<drivers::LeaderPoseMessage, kHistory> history_{};
  std::uint32_t history_head_ = 0;
  std::uint32_t history_count_ = 0;
  std::array<Fault, kFaultKinds> round_{};
  std::size_t faults_started_ = 0;
  std::uint32_t cooldown_ = 25;  // the controller starts tracking first
  std::optional<Fault> fault_now_;
  std::uint32_t silence_left_ = 0;
  bool silent_ = false;
  bool restart_ = false;
  std::uint32_t glitch_left_ = 0;
  Point glitch_offset_{};
  Injected injected_;
};

// A property of every cycle: failures counted and the first kept for the report (a gtest
// failure inside the run would allocate, and a million of them would drown the report).
struct Check {
  explicit Check(const char* description) : what(description) {}

  const char* what;
  std::uint64_t failures = 0;
  std::uint64_t first_cycle = 0;
  int joint = -1;
  double value = 0.0;
  double bound = 0.0;

  void fail(std::uint64_t cycle, int j = -1, double v = 0.0, double b = 0.0) {
    if (failures++ > 0) return;
    first_cycle = cycle;
    joint = j;
    value = v;
    bound = b;
  }
  [[nodiscard]] std::string report(std::uint64_t seed) const {
    std::array<char, 320> text{};
    std::snprintf(text.data(), text.size(),
                  "%s: %" PRIu64 " cycles, the first at soak cycle %" PRIu64
                  " (joint %d (0: none), value %.9g, bound %.9g; seed %#" PRIx64 ")",
                  what, failures, first_cycle, joint + 1, value, bound, seed);
    return text.data();
  }
};

TEST(RobotLoopSoak, ARandomlyMovingSometimesFaultyLeaderNeitherAllocatesNorLeavesTheLimits) {
  const std::uint64_t requested = env_or("BIRP_SOAK_CYCLES", kDefaultCycles);
  const std::uint64_t cycles = std::max(requested, kMinCycles);
  const std::uint64_t seed = env_or("BIRP_SOAK_SEED", kDefaultSeed);
  std::printf("soak: %" PRIu64 " cycles (BIRP_SOAK_CYCLES, at least %" PRIu64 "), seed %#" PRIx64
              " (BIRP_SOAK_SEED)\n",
              cycles, kMinCycles, seed);
  std::fflush(stdout);
  RecordProperty("cycles", std::to_string(cycles));
  RecordProperty("seed", std::to_string(seed));

  auto rig = std::make_unique<LoopRig>(LoopRig::arm_at_ready(), loop_clock_ns);
  rig->fixture.controller->set_clock(controller_clock_ns);
  ASSERT_TRUE(rig->start_controlling()) << drivers::to_string(rig->loop.arm(Arm::Left).phase());

  // What every target must keep to: the arm's joint limits less the controller's margin, and a
  // step per cycle of at most the velocity scale x the joint's velocity limit x the period. A
  // target is compared as it went onto the bus, to the drives' resolution.
  struct Joint {
    std::uint32_t rpdo_id = 0;
    drivers::JointScaling scaling;
    double lower = 0.0;  // rad, the arm's limit
    double upper = 0.0;
    double max_step = 0.0;    // rad per cycle
    double resolution = 0.0;  // rad per increment
  };
  constexpr std::size_t kJoints = curi::kArmJoints;
  const drivers::SimulatedArmConfig arm = LoopRig::arm_at_ready();
  const double margin = rig->fixture.config.joint_limit_margin;
  std::array<Joint, kJoints> joints{};
  for (std::size_t j = 0; j < kJoints; ++j) {
    joints[j].rpdo_id =
        drivers::cob_id(drivers::FunctionCode::Rpdo1, rig->config.joints[j].node_id);
    joints[j].scaling = rig->config.joints[j].scaling;
    joints[j].lower = arm.joints[j].min_position;
    joints[j].upper = arm.joints[j].max_position;
    joints[j].max_step = rig->fixture.config.joint_velocity_scale *
                         rig->fixture.config.control_period * arm.joints[j].max_velocity;
    joints[j].resolution = 1.0 / drivers::counts_per_joint_radian(joints[j].scaling);
  }
  // The master's RPDOs of a cycle, as the drives receive them.
  struct Wire {
    std::array<double, kJoints> targets{};
    std::uint32_t seen = 0;  // bit per joint
  };
  Wire wire;
  const auto on_drive_frame = [&wire, &joints](const drivers::CanFrame& frame) {
    if (frame.extended || frame.fd || frame.remote || frame.length != 6) return;
    for (std::size_t j = 0; j < kJoints; ++j) {
      if (frame.id != joints[j].rpdo_id) continue;
      std::uint32_t raw = 0;
      for (unsigned b = 0; b < 4; ++b)
        raw |= static_cast<std::uint32_t>(frame.data[2 + b]) << (8U * b);
      wire.targets[j] = drivers::to_radians(joints[j].scaling, static_cast<std::int32_t>(raw));
      wire.seen |= 1U << j;
    }
  };

  Check loop_left_control{"the loop left Controlling (or failed)"};
  Check uncontrolled{"a cycle in which the controller did not run"};
  Check rpdos_missing{"a cycle without an RPDO for every joint"};
  Check outside_limits{"a target outside the joint limits less the margin"};
  Check over_step{"a target step over the per-cycle limit"};
  Check measured_outside{"a measured joint non-finite or outside the limits less the margin"};
  Check non_finite_status{"a cycle held on a non-finite value or not started"};
  Check waiting_again{"waiting for the leader after its first pose"};
  Check stale_not_held{"a stale leader stream the controller did not hold on"};
  Check silence_not_held{"a silence the controller did not hold through"};
  Check silence_not_resumed{"a silence after which the arm did not resume within 10 cycles"};
  Check log_non_finite{"a logged record with a non-finite value"};
  Check log_not_wire{"a logged target other than the one sent"};
  Check log_status{"a logged status other than the statistics'"};

  std::mt19937_64 rng(seed);
  SoakLeader leader(rng, rig->leader_sender);
  const drivers::LeaderPoseReceiver& receiver = rig->loop.leader();
  const LoopStatistics& statistics = rig->loop.statistics();
  const std::uint64_t samples_before = statistics.samples();
  std::array<double, kJoints> previous{};
  bool have_previous = false;
  std::uint64_t hold_episodes = 0;
  std::uint64_t observed_jumps = 0;  // implausible steps in the poses the receiver took
  std::uint64_t logged_checked = 0;
  double max_step_ratio = 0.0;                    // of a target step to its limit
  double closest_to_limit = 1e9;                  // rad, of a target to the arm's limit
  std::array<std::uint64_t, kJoints> on_limit{};  // cycles with the target on its limit less margin
  CycleStatus last = CycleStatus::NotStarted;
  bool silence_held = false;
  std::uint64_t resume_cycle = 0;
  bool resume_pending = false;
  bool was_in_silence = false;
  std::uint64_t poses_seen = 0;
  std::uint64_t resyncs_seen = 0;
  drivers::LeaderPoseSample last_pose{};

  const auto wall_begin = std::chrono::steady_clock::now();
  const birp::testing::AllocationScope scope;
  for (std::uint64_t k = 0; k < cycles; ++k) {
    rig->advance();
    if (k % kSlotCycles == 0) leader.slot(g_now, k + kQuietTailCycles < cycles);
    const std::uint64_t samples = statistics.samples();
    const std::size_t logged = rig->loop.logged();
    wire.seen = 0;
    rig->run_cycle(on_drive_frame);

    if (rig->loop.state() != LoopState::Controlling || rig->loop.failure() != LoopFailure::None) {
      loop_left_control.fail(k, -1, static_cast<double>(rig->loop.state()),
                             static_cast<double>(rig->loop.failure()));
      break;
    }
    if (statistics.samples() != samples + 1) uncontrolled.fail(k);
    const CycleStatus status = statistics.last_status();
    if (status == CycleStatus::HoldingNonFinite || status == CycleStatus::NotStarted)
      non_finite_status.fail(k, -1, static_cast<double>(status));
    if (status == CycleStatus::HoldingStaleLeader && last != CycleStatus::HoldingStaleLeader)
      ++hold_episodes;
    last = status;

    // The targets on the bus: within the limits less the margin, steps within their limit.
    if (wire.seen != (1U << kJoints) - 1U) {
      rpdos_missing.fail(k, -1, static_cast<double>(wire.seen));
      have_previous = false;
    } else {
      for (std::size_t j = 0; j < kJoints; ++j) {
        const Joint& joint = joints[j];
        const double q = wire.targets[j];
        const double tolerance = 2.0 * joint.resolution;
        const int jj = static_cast<int>(j);
        if (!(q >= joint.lower + margin - tolerance)) outside_limits.fail(k, jj, q, joint.lower);
        if (!(q <= joint.upper - margin + tolerance)) outside_limits.fail(k, jj, q, joint.upper);
        closest_to_limit = std::min({closest_to_limit, q - joint.lower, joint.upper - q});
        if (std::min(q - joint.lower, joint.upper - q) < margin + tolerance) ++on_limit[j];
        if (have_previous) {
          const double step = std::abs(q - previous[j]);
          max_step_ratio = std::max(max_step_ratio, step / joint.max_step);
          if (!(step <= joint.max_step + tolerance)) over_step.fail(k, jj, step, joint.max_step);
        }
        previous[j] = q;
      }
      have_previous = true;
    }
    for (std::size_t j = 0; j < kJoints; ++j) {
      const double q = rig->loop.arm(Arm::Left).joint(j).position;
      const double tolerance = 2.0 * joints[j].resolution;
      const double lower = joints[j].lower + margin - tolerance;
      const double upper = joints[j].upper - margin + tolerance;
      if (!(q >= lower && q <= upper))
        measured_outside.fail(k, static_cast<int>(j), q, q < lower ? lower : upper);
    }

    // The leader as the receiver saw it, and the documented reactions to it.
    const drivers::LeaderPoseCounters& counters = receiver.counters();
    if (counters.poses > 0 && status == CycleStatus::WaitingForLeader) waiting_again.fail(k);
    if (receiver.state(g_now) == drivers::LeaderStreamState::Stale &&
        status != CycleStatus::HoldingStaleLeader) {
      stale_not_held.fail(k, -1, static_cast<double>(status));
    }
    if (counters.poses != poses_seen) {
      const drivers::LeaderPoseSample& pose = receiver.latest();
      // Across a resync the sender's clock may have restarted: no step to judge.
      if (poses_seen > 0 && counters.resyncs == resyncs_seen) {
        const double dt = 1e-6 * (static_cast<double>(pose.timestamp_us) -
                                  static_cast<double>(last_pose.timestamp_us));
        if (distance(pose.pose.position, last_pose.pose.position) >
            rig->fixture.config.max_leader_speed * dt) {
          ++observed_jumps;
        }
      }
      poses_seen = counters.poses;
      resyncs_seen = counters.resyncs;
      last_pose = pose;
    }
    const bool in_silence = leader.in_silence();
    if (in_silence && !was_in_silence) silence_held = false;
    if (in_silence && status == CycleStatus::HoldingStaleLeader) silence_held = true;
    if (was_in_silence && !in_silence) {
      // The first sample after the silence arrived this cycle.
      if (!silence_held) silence_not_held.fail(k);
      silence_held = false;
      resume_pending = true;
      resume_cycle = k;
    }
    was_in_silence = in_silence;
    if (resume_pending) {
      if (status == CycleStatus::Tracking || status == CycleStatus::Finished) {
        resume_pending = false;
      } else if (k - resume_cycle >= 10) {
        silence_not_resumed.fail(resume_cycle, -1, static_cast<double>(status));
        resume_pending = false;
      }
    }

    // The log while it lasts: every value finite, the targets the ones sent.
    if (rig->loop.logged() == logged + 1) {
      const CycleRecord& record = rig->log[logged];
      const ArmRecord& follower = record.arm[index(Arm::Left)];
      ++logged_checked;
      bool finite = std::isfinite(record.phase);
      for (const double x : record.leader)
        finite = finite && std::isfinite(x);
      for (const double x : follower.reference)
        finite = finite && std::isfinite(x);
      for (const double x : follower.commanded)
        finite = finite && std::isfinite(x);
      for (const double x : follower.targets)
        finite = finite && std::isfinite(x);
      for (const double x : follower.measured)
        finite = finite && std::isfinite(x);
      if (!finite) log_non_finite.fail(k);
      if (record.status != status) log_status.fail(k, -1, static_cast<double>(record.status));
      for (std::size_t j = 0; j < kJoints && wire.seen == (1U << kJoints) - 1U; ++j) {
        if (!(std::abs(follower.targets[j] - wire.targets[j]) <= 1.5 * joints[j].resolution))
          log_not_wire.fail(k, static_cast<int>(j), follower.targets[j], wire.targets[j]);
      }
    }
  }
  const auto wall_end = std::chrono::steady_clock::now();
  const drivers::LeaderPoseCounters counters = receiver.counters();
  const std::uint64_t controlled = statistics.samples() - samples_before;
  const std::array<double, kJoints> last_targets = wire.targets;
  std::array<double, kJoints> last_measured{};
  for (std::size_t j = 0; j < kJoints; ++j)
    last_measured[j] = rig->loop.arm(Arm::Left).joint(j).position;
  // The orderly end, still inside the scope: the shutdown's cycles do not allocate either.
  rig->loop.request_shutdown();
  const bool shut_down = rig->run_until(LoopState::Done, 500, false);
  const std::size_t allocations = scope.allocations();

  // The report (informational: times are the benchmarks' business, never asserted).
  const Injected& injected = leader.injected();
  const double wall = std::chrono::duration<double>(wall_end - wall_begin).count();
  std::printf("soak: %" PRIu64
              " cycles (%.0f s of robot time at 4 ms) in %.1f s wall, seed %#" PRIx64
              "; %zu allocations\n",
              cycles, 0.004 * static_cast<double>(cycles), wall, seed, allocations);
  std::printf("soak: statuses");
  for (std::size_t s = 0; s < LoopStatistics::kStatuses; ++s) {
    const auto st = static_cast<CycleStatus>(s);
    std::printf("%s %s %" PRIu64, s == 0 ? "" : ",", to_string(st), statistics.count(st));
  }
  std::printf("; %" PRIu64 " hold episodes\n", hold_episodes);
  std::printf("soak: leader %" PRIu64 " frames, %" PRIu64 " poses, %" PRIu64 " malformed, %" PRIu64
              " missed in %" PRIu64 " gaps, %" PRIu64 " late or duplicate, %" PRIu64
              " incomplete, %" PRIu64 " resyncs; %" PRIu64 " implausible steps taken\n",
              counters.frames, counters.poses, counters.malformed, counters.missed, counters.gaps,
              counters.late_or_duplicate, counters.incomplete, counters.resyncs, observed_jumps);
  std::printf("soak: injected");
  for (std::size_t f = 0; f < kFaultKinds; ++f) {
    std::printf("%s %s %" PRIu64, f == 0 ? "" : ",", fault_name(static_cast<Fault>(f)),
                injected.faults[f]);
  }
  std::printf(" (%" PRIu64 " restarts; %" PRIu64 " glitches, %" PRIu64
              " of them confirmed, %" PRIu64 " teleports)\n",
              injected.restarts, injected.glitches, injected.confirmed_glitches,
              injected.teleports);
  std::printf(
      "soak: controller compute median %.0f us (1 us bins), max %.1f us; whole cycle max "
      "%.1f us; largest target step %.2f of its limit; closest target %.4f rad from a "
      "limit; %" PRIu64 " records logged and checked (%" PRIu64 " not logged)\n",
      1e-3 * static_cast<double>(statistics.median_ns()),
      1e-3 * static_cast<double>(statistics.max_ns()),
      1e-3 * static_cast<double>(statistics.max_loop_ns()), max_step_ratio, closest_to_limit,
      logged_checked, rig->loop.unlogged());
  std::printf("soak: cycles with a target on its limit (less the margin), joints 1..7:");
  for (const std::uint64_t n : on_limit)
    std::printf(" %" PRIu64, n);
  std::printf("\n");
  std::fflush(stdout);

  EXPECT_EQ(allocations, 0U) << "seed " << seed;
  for (const Check* check :
       {&loop_left_control, &uncontrolled, &rpdos_missing, &outside_limits, &over_step,
        &measured_outside, &non_finite_status, &waiting_again, &stale_not_held, &silence_not_held,
        &silence_not_resumed, &log_non_finite, &log_not_wire, &log_status}) {
    EXPECT_EQ(check->failures, 0U) << check->report(seed);
  }
  EXPECT_EQ(controlled, cycles);
  EXPECT_GT(logged_checked, 0U);
  // The orderly end.
  EXPECT_TRUE(shut_down) << to_string(rig->loop.state());
  EXPECT_EQ(rig->loop.failure(), LoopFailure::None) << to_string(rig->loop.failure());
  EXPECT_EQ(rig->loop.arm(Arm::Left).phase(), drivers::ArmPhase::Off);
  // The drives followed: where the joints ended is where they were sent, to a cycle's step.
  for (std::size_t j = 0; j < kJoints; ++j)
    EXPECT_NEAR(last_measured[j], last_targets[j], 0.01) << "joint " << j + 1;

  // Not vacuous: every kind of fault happened, and the receiver counted exactly what was done.
  EXPECT_EQ(injected.send_failures, 0U);
  for (std::size_t f = 0; f < kFaultKinds; ++f)
    EXPECT_GT(injected.faults[f], 0U) << fault_name(static_cast<Fault>(f));
  EXPECT_EQ(counters.frames, injected.frames);
  EXPECT_EQ(counters.malformed, injected.count(Fault::Malformed));
  EXPECT_EQ(counters.incomplete, injected.count(Fault::DroppedFragment));
  EXPECT_EQ(counters.late_or_duplicate,
            injected.count(Fault::Duplicate) + injected.count(Fault::Late));
  EXPECT_EQ(counters.gaps, injected.count(Fault::Gap) + injected.count(Fault::DroppedFragment));
  EXPECT_EQ(counters.missed, injected.missed + injected.count(Fault::DroppedFragment));
  EXPECT_EQ(counters.resyncs, injected.count(Fault::Silence));
  EXPECT_EQ(counters.poses, injected.complete - counters.late_or_duplicate);
  // A glitch jumps there and back, a teleport once, and nothing else moves faster than the
  // controller's plausible speed: the receiver passed each jump on (it does not judge positions),
  // so the controller had them to reject; the silences (and the jumps) held it.
  EXPECT_EQ(observed_jumps, 2 * injected.glitches + injected.teleports);
  EXPECT_GE(hold_episodes, injected.count(Fault::Silence));
  // The arm tracked (or had finished the motion and stayed on it) for most of the run.
  const std::uint64_t tracking =
      statistics.count(CycleStatus::Tracking) + statistics.count(CycleStatus::Finished);
  EXPECT_GT(tracking, controlled / 2) << "seed " << seed;
}

}  // namespace
}  // namespace birp::runtime
