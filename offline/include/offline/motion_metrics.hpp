#pragma once

#include <array>
#include <offline/demonstration.hpp>
#include <offline/motion_generation.hpp>

#include <Eigen/Core>

namespace birp::offline {

// What the paper's synthetic experiments measure (issue 3, `birp paper`).
struct MotionMetrics {
  double final_gap = 0.0;         // |x_left(T) - x_right(T)|
  double meet_error_left = 0.0;   // |x_left(T) - meet|
  double meet_error_right = 0.0;  // |x_right(T) - meet|
  // sqrt(mean_t |(x_left - x_right)(s_t) - c(s_t)|^2), c the demonstrations' mean left - right
  // displacement at the same phase.
  double relative_rms = 0.0;
};

// left, right, demonstrated_relative: D x T positions; meet: D.
[[nodiscard]] MotionMetrics measure_motion(const Eigen::MatrixXd& left,
                                           const Eigen::MatrixXd& right,
                                           const Eigen::VectorXd& meet,
                                           const Eigen::MatrixXd& demonstrated_relative);

// measure_motion against the demonstrations' mean left - right displacement resampled on the
// motion's own grid (both arms' positions D x T): what `birp paper` reports.
[[nodiscard]] MotionMetrics measure_against_demonstrations(
    const std::array<Eigen::MatrixXd, 2>& positions, const Eigen::VectorXd& meet,
    const DemonstrationSet& demos);

// One arm's positions, D x T.
template <int D>
[[nodiscard]] Eigen::MatrixXd positions(const GeneratedMotion<D>& motion, Arm arm) {
  const auto& states = motion.states[index(arm)];
  Eigen::MatrixXd out(D, static_cast<Eigen::Index>(states.size()));
  for (std::size_t t = 0; t < states.size(); ++t)
    out.col(static_cast<Eigen::Index>(t)) = states[t].template head<D>();
  return out;
}

}  // namespace birp::offline
