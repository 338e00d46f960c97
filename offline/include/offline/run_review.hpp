#pragma once

#include <filesystem>
#include <offline/figure.hpp>
#include <string>

#include <Eigen/Core>

#include <birp/curi_arms.hpp>

namespace birp::offline {

// A robot run (birp-runtime --log, docs/runtime.md) against the offline motion it executes:
// where an arm's tool was, by forward kinematics of the drives' measured joints, and where the
// motion has it at the controller's phase of the same cycle (and where the controller's
// reference had it: in leader-follower, the plan as the live leader moved it). Only the cycles
// the controller commanded (tracking or finished) count.
struct RunReview {
  std::size_t logged_cycles = 0;
  Eigen::VectorXd time;            // s since the first commanded cycle
  Eigen::VectorXd phase;           // 0..1
  Eigen::MatrixXd executed;        // 3 x n, m, CURI's base frame
  Eigen::MatrixXd planned;         // 3 x n
  Eigen::VectorXd distance;        // m, |executed - planned|
  Eigen::MatrixXd reference;       // 3 x n, where the controller wanted the tool that cycle
  Eigen::VectorXd tracking_error;  // m, |executed - reference|
  Eigen::MatrixXd leader;          // 3 x n, the leader position the runtime had; 3 x 0 when
                                   // both arms were commanded (synergistic: no leader)
};

// Which arm of which log: the follower of a leader-follower log (one arm, unprefixed columns)
// or one arm of a synergistic log (both arms, columns prefixed left_ and right_).
enum class LoggedArm { Follower, LeftOfTwo, RightOfTwo };

// `planned` is that arm's positions of the motion (3 x T, on the phase grid: sample k at
// phase k / (T - 1)). Throws std::invalid_argument naming the file and the column for a log
// without the runtime's columns (for that arm), or without a commanded cycle.
[[nodiscard]] RunReview review_run(const std::filesystem::path& log, const Eigen::MatrixXd& planned,
                                   const SerialChain<double, curi::kArmJoints>& arm,
                                   LoggedArm which = LoggedArm::Follower);

// Both hands of a synergistic run: the distance between them as executed against the plan's at
// the same cycles (what box carrying must hold).
struct HandsReview {
  Eigen::VectorXd executed;  // m, |left - right| executed
  Eigen::VectorXd planned;   // m, the same in the motion at the controller's phase
  Eigen::VectorXd error;     // m, executed - planned
};
[[nodiscard]] HandsReview review_hands(const RunReview& left, const RunReview& right);

// The executed path beside the planned one (and the leader's), and the distance over the phase.
[[nodiscard]] Figure review_figure(const RunReview& review, const Eigen::MatrixXd& planned_leader,
                                   const std::string& title);
// Both hands' paths, each hand's distance to the plan and the hands' distance error over the
// phase.
[[nodiscard]] Figure review_figure(const RunReview& left, const RunReview& right,
                                   const HandsReview& hands, const std::string& title);

}  // namespace birp::offline
