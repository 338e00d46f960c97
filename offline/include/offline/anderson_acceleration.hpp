#pragma once

#include <cstddef>

#include <Eigen/Dense>

namespace birp::offline {

// Anderson acceleration (type II, Walker and Ni 2011) of a fixed-point iteration x <- F(x): the
// next iterate is the combination of the last few images F(x_j) whose residuals F(x_j) - x_j
// combine to the smallest one (least squares). On an affine F, which synergistic generation's
// sweep is (the targets are affine in the other arm's motion, the tracker linear in the
// targets), it is a Krylov method: it needs as many steps as the sweep has slow modes, not as
// many as its slowest mode needs. `memory` is how many differences it keeps; 0 is the plain
// iteration. The least squares go through the differences' Gram matrix, updated by one column
// per step (a QR of the differences every step cost more than the sweep itself).
class AndersonAcceleration {
 public:
  explicit AndersonAcceleration(std::size_t memory) : memory_(memory) {}

  // The iterate after x, given its image f = F(x).
  [[nodiscard]] Eigen::VectorXd next(const Eigen::VectorXd& x, const Eigen::VectorXd& f);

 private:
  std::size_t memory_;
  Eigen::MatrixXd residual_changes_;  // n x memory, a ring of columns
  Eigen::MatrixXd image_changes_;
  Eigen::MatrixXd gram_;  // residual_changes^T residual_changes
  Eigen::VectorXd previous_residual_;
  Eigen::VectorXd previous_image_;
  std::size_t changes_ = 0;  // differences recorded so far
};

}  // namespace birp::offline
