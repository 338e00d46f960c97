#pragma once

#include <array>
#include <cstdint>

#include <birp/bimanual_model.hpp>
#include <birp/linear_algebra.hpp>

namespace birp::runtime {

// The newest leader pose as the bus delivered it. `sequence` tells new samples from repeats;
// `stamp` is the sender's clock (for the velocity estimate), `received` the controller's clock
// when it arrived (for staleness).
template <typename S>
struct LeaderPose {
  bool valid = false;  // false until a pose has arrived
  std::uint32_t sequence = 0;
  S stamp = S(0);     // s
  S received = S(0);  // s
  Vec<S, 3> position = Vec<S, 3>::Zero();
};

// One arm's measured joints (from the drives' feedback).
template <typename S, int NJ>
struct JointFeedback {
  bool valid = false;
  Vec<S, NJ> position = Vec<S, NJ>::Zero();  // rad
};

template <typename S, int NJ>
struct CycleInput {
  S now = S(0);  // s, the controller's monotonic clock
  LeaderPose<S> leader{};
  std::array<JointFeedback<S, NJ>, 2> joints{};  // indexed by index(Arm)
};

// The cycle's outcome, most severe first among those that apply.
enum class CycleStatus : std::uint8_t {
  Tracking = 0,        // following the reference
  Finished,            // the phase reached 1 and the arm settled on the final reference
  WaitingForLeader,    // no leader pose yet: holding the start
  HoldingStaleLeader,  // no fresh leader pose within the timeout: decelerating and holding
  HoldingNonFinite,    // a non-finite input or intermediate: the last safe targets are held
  NotStarted,          // configure() and start() have not both succeeded
};

[[nodiscard]] const char* to_string(CycleStatus status);

// What happened this cycle besides the status (several may be set at once).
struct CycleEvents {
  bool leader_sample_accepted = false;
  bool leader_jump_rejected = false;  // a sample implied a speed above the limit
  bool leader_non_finite_rejected = false;
  bool leader_out_of_order_rejected = false;
  bool feedback_non_finite = false;
  bool ik_unreachable = false;       // the closest feasible targets were commanded
  bool joint_limited = false;        // a position, velocity or step limit clipped the targets
  bool quadratic_refreshed = false;  // the Riccati quadratic part was recomputed this cycle
};

template <typename S, int D, int NJ>
struct ArmCommand {
  bool active = false;  // whether this cycle commands this arm
  Vec<S, NJ> joint_targets = Vec<S, NJ>::Zero();
  Vec<S, 2 * D> reference = Vec<S, 2 * D>::Zero();  // the Cartesian reference at the current phase
  Vec<S, 2 * D> commanded = Vec<S, 2 * D>::Zero();  // the commanded Cartesian state, next period
};

template <typename S, int D, int NJ>
struct CycleOutput {
  CycleStatus status = CycleStatus::NotStarted;
  CycleEvents events{};
  S phase = S(0);
  std::array<ArmCommand<S, D, NJ>, 2> arm{};  // indexed by index(Arm)
  std::uint64_t compute_ns = 0;               // this cycle's compute time (0 without a clock)
};

}  // namespace birp::runtime
