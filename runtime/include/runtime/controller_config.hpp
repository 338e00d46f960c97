#pragma once

#include <array>
#include <cstddef>
#include <optional>
#include <string_view>

#include <birp/bimanual_model.hpp>
#include <birp/linear_algebra.hpp>

namespace birp::runtime {

enum class ControlMode : std::uint8_t {
  LeaderFollower,  // the follower arm follows the leader's pose from the bus
  Synergistic,     // both arms, each relative to the other's latest planned motion
  Tracking,        // both arms track pre-generated motions (no model evaluation)
};

// How much of the model's coordination the controller runs (docs/runtime.md, "Coordination"):
// in representation (the relative frames) and in control (the relative-motion cost of a model
// fitted with ctrl or all, in leader-follower mode). AsFitted refuses a mode the model cannot
// honour; the other two say explicitly what is left out.
enum class OnlineCoordination : std::uint8_t {
  AsFitted,        // all the model's coordination, or configure() refuses
  RelativeFrames,  // the relative frames only: a relative-motion model's cost is left out
  Independent,     // none: the relative frames' experts are left out too, each arm runs alone
};

// Their names in settings (birp-runtime's --coordination, the Python module), in that order.
inline constexpr std::array<std::string_view, 3> kOnlineCoordinationNames{
    "as-fitted", "relative-frames", "independent"};

[[nodiscard]] constexpr std::optional<OnlineCoordination> online_coordination(
    std::string_view name) {
  for (std::size_t i = 0; i < kOnlineCoordinationNames.size(); ++i) {
    if (name == kOnlineCoordinationNames[i]) return static_cast<OnlineCoordination>(i);
  }
  return std::nullopt;
}

// Everything the controller is told besides the model and the task. Defaults are CURI's
// (docs/runtime.md explains each).
template <typename S, int NJ>
struct ControllerConfig {
  ControlMode mode = ControlMode::LeaderFollower;
  Arm follower = Arm::Right;    // LeaderFollower: the commanded arm; the other one leads
  S control_period = S(0.001);  // s
  std::size_t horizon = 50;     // receding-horizon steps of the model's time step
  OnlineCoordination coordination = OnlineCoordination::AsFitted;
  // Recompute the Riccati quadratic part every cycle instead of once per phase-grid step: what a
  // model whose frames rotate every cycle needs, and the worst case a cycle budget must cover.
  bool refactorize_every_cycle = false;

  // Leader supervision.
  S stale_timeout = S(0.05);                  // s without a fresh pose before holding
  S max_leader_speed = S(2.0);                // m/s: a sample implying more is a jump
  std::size_t jump_confirmation = 5;          // consecutive consistent samples that confirm a jump
  S leader_velocity_time_constant = S(0.03);  // s, low-pass of the leader's velocity estimate

  // Motion limits.
  S hold_deceleration = S(2.0);     // m/s^2 when holding
  S joint_limit_margin = S(0.01);   // rad kept from every joint limit
  S joint_velocity_scale = S(0.5);  // fraction of each joint's velocity limit allowed
  S max_cartesian_speed = S(1.0);   // m/s of the commanded hand

  // Inverse kinematics per cycle (from the previous solution, so a few iterations suffice).
  int ik_iterations = 8;
  S ik_tolerance = S(1e-5);  // m
  S posture_gain = S(0.05);
  std::array<Vec<S, NJ>, 2> rest_posture{};  // null-space attractor per arm

  // Tracking mode: precision of the position and velocity errors.
  S tracking_position_precision = S(1e4);
  S tracking_velocity_precision = S(1e1);
};

}  // namespace birp::runtime
