// The compact configuration's float controller against the same controller in double: the same
// golden blob, task, arms and leader samples (made in double, rounded to float for the float
// one), the same cycles in leader-follower mode (with and without the relative-motion cost) and
// synergistic mode, compared cycle by cycle.

#include <algorithm>
#include <cmath>
#include <limits>
#include <utility>

#include <birp/serial_chain.hpp>

#include "checks.hpp"
#include "controller_run.hpp"

namespace birp::mcu {
namespace {

constexpr int K = runtime::kCompactComponents;
constexpr int P = runtime::kCompactFrames;
constexpr int N = runtime::kCompactHorizon;
constexpr int kCycles = 200;  // five phase-grid steps, as in the images

struct Differences {
  double reference = 0;  // m, the Cartesian reference's position
  double commanded = 0;  // m, the commanded position
  double hand = 0;       // m, the float joint targets' hand (FK in double) to the double command
  double magnitude = 0;  // m, the largest coordinate the double controller commanded or referenced
  bool tracking = true;
};

template <typename S>
[[nodiscard]] bool start(runtime::ControlMode mode, runtime::OnlineCoordination coordination) {
  auto& controller = g_controller<S, K, P, N>;
  Setup<S, K, P, N>& setup = g_setup<S, K, P, N>;
  if (!is_ok(setup.make())) return false;
  typename ImageController<S, K, P, N>::Config config = setup.config;
  config.mode = mode;
  config.follower = Arm::Left;
  config.coordination = coordination;
  if (!is_ok(controller.configure(kGoldenModelBlob, setup.task, config, setup.chains).status))
    return false;
  const bool coupled = coordination == runtime::OnlineCoordination::AsFitted;
  return controller.coupled(Arm::Left) == coupled && is_ok(controller.start(setup.input));
}

[[nodiscard]] double max_abs(const Vec<double, 3>& v) {
  return v.cwiseAbs().maxCoeff();
}

void compare(runtime::ControlMode mode, runtime::OnlineCoordination coordination, Differences& d) {
  if (!start<float>(mode, coordination) || !start<double>(mode, coordination)) {
    d.tracking = false;
    return;
  }
  const auto& chains = g_setup<double, K, P, N>.chains;
  runtime::CycleInput<double, kJoints> in = g_setup<double, K, P, N>.input;
  runtime::CycleInput<float, kJoints> in_float = g_setup<float, K, P, N>.input;
  const Vec<double, 3> centre =
      g_setup<double, K, P, N>.task.start[index(Arm::Right)].origin.head<3>();
  for (int i = 1; i <= kCycles; ++i) {
    const double now = static_cast<double>(i) * g_setup<double, K, P, N>.config.control_period;
    in.now = now;
    in.leader = {true, static_cast<std::uint32_t>(i), now, now,
                 centre + 0.05 * Vec<double, 3>(std::sin(now), std::cos(now) - 1, 0)};
    in_float.now = static_cast<float>(now);
    in_float.leader = {true, in.leader.sequence, static_cast<float>(now), static_cast<float>(now),
                       in.leader.position.cast<float>()};
    const auto out = g_controller<double, K, P, N>.cycle(in);
    const auto out_float = g_controller<float, K, P, N>.cycle(in_float);
    if (out.status != runtime::CycleStatus::Tracking ||
        out_float.status != runtime::CycleStatus::Tracking) {
      d.tracking = false;
      return;
    }
    for (const Arm a : {Arm::Left, Arm::Right}) {
      const auto& c = out.arm[index(a)];
      const auto& f = out_float.arm[index(a)];
      if (!c.active) continue;
      const Vec<double, 3> commanded = c.commanded.head<3>();
      d.reference = std::max(d.reference,
                             max_abs(c.reference.head<3>() - f.reference.head<3>().cast<double>()));
      d.commanded =
          std::max(d.commanded, max_abs(commanded - f.commanded.head<3>().cast<double>()));
      RigidTransform<double> hand;
      const Vec<double, kJoints> joints = f.joint_targets.cast<double>();
      if (!is_ok(forward_kinematics(chains[index(a)], joints, hand))) {
        d.tracking = false;
        return;
      }
      d.hand = std::max(d.hand, max_abs(hand.translation - commanded));
      d.magnitude = std::max({d.magnitude, max_abs(commanded), max_abs(c.reference.head<3>())});
    }
  }
}

}  // namespace

// Tolerances from the arithmetic, not from the measurement. u = 2^-24 is float's unit roundoff.
// A cycle evaluates the reference (the product of experts) at each of the horizon's H steps and
// runs the Riccati linear pass over them: chains of H steps of n = 6-term inner products, which
// the worst-case bound puts within H n u |value| (gamma_{Hn}, rounding errors adding up). The
// commanded state is an integrator's: each cycle's error stays in it (the feedback damps it, it
// does not cancel it), so after k cycles it is at most k times one cycle's, on positions of size
// M plus what velocities of at most max_cartesian_speed add over the run's k cycles:
//   commanded:  k H n u (M + v_max k dt)
//   reference:  H n u M in leader-follower mode (it sees the leader, rounded once, and no state);
//               in synergistic mode it is relative to the other arm's commanded state and
//               inherits the command's tolerance.
// The float joint targets put the hand (forward kinematics in double) within the IK's stopping
// tolerance of the float command, and so within that plus the command's of the double one.
void check_controller_precision(Checker& checker) {
  const runtime::ControllerConfig<double, kJoints> config;
  const double u = std::numeric_limits<float>::epsilon() / 2;
  const double chain = static_cast<double>(config.horizon) * 6 * u;
  using runtime::ControlMode;
  using runtime::OnlineCoordination;
  const std::pair<ControlMode, OnlineCoordination> runs[] = {
      {ControlMode::LeaderFollower, OnlineCoordination::RelativeFrames},
      {ControlMode::LeaderFollower, OnlineCoordination::AsFitted},  // coupled to the leader
      {ControlMode::Synergistic, OnlineCoordination::RelativeFrames}};
  for (const auto& [mode, coordination] : runs) {
    Differences d;
    compare(mode, coordination, d);
    const bool synergistic = mode == ControlMode::Synergistic;
    print(synergistic ? "synergistic"
                      : (coordination == OnlineCoordination::AsFitted
                             ? "leader-follower, coupled by the relative-motion cost"
                             : "leader-follower"));
    print(": positions up to ");
    print_scientific(d.magnitude);
    print(" m\n");
    checker.holds("both controllers track every cycle", d.tracking);
    const double commanded =
        kCycles * chain *
        (d.magnitude + config.max_cartesian_speed * kCycles * config.control_period);
    checker.at_most("reference position, |float - double| (m)", d.reference,
                    synergistic ? commanded : chain * d.magnitude);
    checker.at_most("commanded position, |float - double| (m)", d.commanded, commanded);
    checker.at_most("hand at the float joint targets - double command (m)", d.hand,
                    commanded + config.ik_tolerance);
  }
}

}  // namespace birp::mcu
