#include <cmath>
#include <offline/motion_metrics.hpp>
#include <offline/phase_samples.hpp>

namespace birp::offline {

MotionMetrics measure_motion(const Eigen::MatrixXd& left, const Eigen::MatrixXd& right,
                             const Eigen::VectorXd& meet,
                             const Eigen::MatrixXd& demonstrated_relative) {
  const Eigen::Index last = left.cols() - 1;
  MotionMetrics m;
  m.final_gap = (left.col(last) - right.col(last)).norm();
  m.meet_error_left = (left.col(last) - meet).norm();
  m.meet_error_right = (right.col(last) - meet).norm();
  const Eigen::MatrixXd error = (left - right) - demonstrated_relative;
  m.relative_rms = std::sqrt(error.colwise().squaredNorm().mean());
  return m;
}

MotionMetrics measure_against_demonstrations(const std::array<Eigen::MatrixXd, 2>& positions,
                                             const Eigen::VectorXd& meet,
                                             const DemonstrationSet& demos) {
  const auto samples = static_cast<int>(positions[0].cols());
  return measure_motion(positions[0], positions[1], meet,
                        mean_relative_position(resample_demonstrations(demos, samples)));
}

}  // namespace birp::offline
