// The robot side of the pouring task, in-process (no bus): the blob that birp_offline fitted,
// the CURI controller commanding a simulated right arm, the leader (the cup hand) replaying the
// motion `birp generate` made for a cup served where no demonstration went.
#include <algorithm>
#include <cmath>
#include <memory>
#include <vector>

#include <gtest/gtest.h>

#include "pouring_task.hpp"

namespace birp::integration {
namespace {

using runtime::CuriController;

// A CSP drive's position loop seen from the controller: each joint follows its target as a
// first-order lag (time constant 5 ms) and is read back one control period late.
class SimulatedFollowerArm {
 public:
  SimulatedFollowerArm(const Vec<double, 7>& q, double period)
      : q_(q), gain_(1.0 - std::exp(-period / 0.005)) {}
  void command(const Vec<double, 7>& target) { q_ += gain_ * (target - q_); }
  [[nodiscard]] const Vec<double, 7>& measured() const { return q_; }

 private:
  Vec<double, 7> q_;
  double gain_;
};

struct ClosedLoopRun {
  Vec3 hand = Vec3::Zero();             // the follower's hand at the end (forward kinematics)
  Vec3 leader_end = Vec3::Zero();       // the leader's last pose
  double period = 0.0;                  // s, the control period
  std::vector<Vec3> commanded;          // the follower's commanded position from t = 0, per cycle
  std::size_t not_tracking_cycles = 0;  // cycles whose status was neither Tracking nor Finished
  std::size_t limited_cycles = 0;       // IK unreachable or a joint limit clipped the targets
};

// The leader's poses arrive at 250 Hz (the bus's rate, drivers/README.md), stamped when sent;
// the controller runs at its 1 kHz for the task and half a second more.
ClosedLoopRun run_closed_loop(const PouringTask& pouring,
                              runtime::OnlineCoordination coordination) {
  auto controller = std::make_unique<CuriController>();
  runtime::CuriChains chains{};
  EXPECT_EQ(runtime::make_curi_chains({}, chains), Status::Ok);
  runtime::ControllerConfig<double, 7> config = runtime::curi_default_config();
  config.follower = Arm::Right;
  config.horizon = 100;
  config.coordination = coordination;
  const BlobReport report =
      controller->configure(pouring.blob, pouring.runtime_task(), config, chains);
  EXPECT_EQ(report.status, Status::Ok) << report.field;

  const Vec3 start = pouring.task.start[index(Arm::Right)].origin.head<3>();
  SimulatedFollowerArm arm(joints_at(chains, start), config.control_period);
  runtime::CycleInput<double, 7> input{};
  input.joints[index(Arm::Right)] = {true, arm.measured()};
  EXPECT_EQ(controller->start(input), Status::Ok);

  ClosedLoopRun run;
  run.period = config.control_period;
  run.commanded.push_back(start);
  const auto cycles = static_cast<std::size_t>((pouring.duration() + 0.5) / config.control_period);
  std::uint32_t sequence = 0;
  for (std::size_t k = 1; k <= cycles; ++k) {
    const double now = static_cast<double>(k) * config.control_period;
    input.now = now;
    if (k % 4 == 1) {
      const Vec<double, 6> leader = sample_at(pouring.leader(), pouring.motion.time_step, now);
      input.leader = {true, ++sequence, now, now, leader.head<3>()};
    }
    input.joints[index(Arm::Right)] = {true, arm.measured()};
    const runtime::CycleOutput<double, 3, 7> out = controller->cycle(input);
    if (out.status != runtime::CycleStatus::Tracking &&
        out.status != runtime::CycleStatus::Finished) {
      ++run.not_tracking_cycles;
    }
    if (out.events.ik_unreachable || out.events.joint_limited) ++run.limited_cycles;
    const runtime::ArmCommand<double, 3, 7>& command = out.arm[index(Arm::Right)];
    arm.command(command.joint_targets);
    run.commanded.emplace_back(command.commanded.head<3>());
  }
  RigidTransform<double> hand;
  EXPECT_EQ(forward_kinematics(chains[index(Arm::Right)], arm.measured(), hand), Status::Ok);
  run.hand = hand.translation;
  run.leader_end = pouring.leader().back().head<3>();
  return run;
}

// Where the follower should end: at the leader as the demonstrations served it.
double meet_error(const PouringTask& pouring, const ClosedLoopRun& run) {
  return (run.hand - (run.leader_end + pouring.served_offset)).norm();
}

TEST(PouringClosedLoop, TheFollowerMeetsTheMovedLeaderOnlyWithTheRelativeFrame) {
  const PouringTask& pouring = pouring_task();
  ASSERT_LT(pouring.offset_spread, 1e-9) << "the synthetic task serves at one fixed offset";
  const ClosedLoopRun with = run_closed_loop(pouring, runtime::OnlineCoordination::AsFitted);
  const ClosedLoopRun without = run_closed_loop(pouring, runtime::OnlineCoordination::Independent);
  const double error_with = meet_error(pouring, with);
  const double error_without = meet_error(pouring, without);
  RecordProperty("meet_error_with_relative_m", std::to_string(error_with));
  RecordProperty("meet_error_without_relative_m", std::to_string(error_without));
  std::printf(
      "meet error: %.4f m with the relative frame, %.4f m without (cup moved %.3f m); "
      "cycles with clipped joint targets: %zu, %zu\n",
      error_with, error_without, pouring.cup_moved_by.norm(), with.limited_cycles,
      without.limited_cycles);
  EXPECT_EQ(with.not_tracking_cycles, 0U);
  EXPECT_EQ(without.not_tracking_cycles, 0U);
  // With the relative frame: within 2 cm, a pouring spout's margin over a cup's 7-8 cm opening.
  EXPECT_LT(error_with, 0.02);
  // Without it the follower serves where the demonstrations' cups were on average, off by about
  // the distance the cup moved.
  EXPECT_GT(error_without, 0.5 * pouring.cup_moved_by.norm());
  EXPECT_GT(error_without, 5.0 * error_with);
}

// The controller's receding-horizon plan against `birp generate` for the same model and task,
// with the leader on the offline leader motion: the commanded positions along the task (sampled
// on the model's phase grid) and where they end.
TEST(PouringClosedLoop, TheRecedingHorizonFollowsTheOfflineMotion) {
  const PouringTask& pouring = pouring_task();
  const ClosedLoopRun run = run_closed_loop(pouring, runtime::OnlineCoordination::AsFitted);
  double largest = 0.0;
  double squares = 0.0;
  const std::size_t T = pouring.follower().size();
  for (std::size_t t = 0; t < T; ++t) {
    const double at = pouring.motion.time_step * static_cast<double>(t);
    const auto cycle =
        std::min(run.commanded.size() - 1, static_cast<std::size_t>(std::lround(at / run.period)));
    const double gap = (run.commanded[cycle] - pouring.follower()[t].head<3>()).norm();
    largest = std::max(largest, gap);
    squares += gap * gap;
  }
  const double rms = std::sqrt(squares / static_cast<double>(T));
  const double final_gap = (run.commanded.back() - pouring.follower().back().head<3>()).norm();
  std::printf("runtime vs birp generate: rms %.4f m, largest %.4f m, final %.4f m\n", rms, largest,
              final_gap);
  // The runtime re-plans every millisecond from its own commanded state with the leader
  // extrapolated at constant velocity, where `birp generate` knows the leader's whole future; and
  // near the end the model's tight velocity precision damps late corrections (docs/runtime.md).
  // Measured here: rms 7 mm, largest 11 mm, final 5 mm; the bounds leave about 40 % margin and
  // are far below the 10 cm by which leaving out the relative frame misses.
  EXPECT_LT(rms, 0.01);
  EXPECT_LT(largest, 0.016);
  EXPECT_LT(final_gap, 0.008);
}

}  // namespace
}  // namespace birp::integration
