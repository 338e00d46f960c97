#include <algorithm>
#include <offline/anderson_acceleration.hpp>

namespace birp::offline {

Eigen::VectorXd AndersonAcceleration::next(const Eigen::VectorXd& x, const Eigen::VectorXd& f) {
  const Eigen::VectorXd residual = f - x;
  const auto m = static_cast<Eigen::Index>(memory_);
  if (m == 0) return f;
  if (previous_image_.size() != f.size()) {  // the first step, or another problem's size
    residual_changes_.resize(f.size(), m);
    image_changes_.resize(f.size(), m);
    gram_.resize(m, m);
    changes_ = 0;
  } else {
    const auto slot = static_cast<Eigen::Index>(changes_ % memory_);
    residual_changes_.col(slot) = residual - previous_residual_;
    image_changes_.col(slot) = f - previous_image_;
    ++changes_;
    const auto used = static_cast<Eigen::Index>(std::min(changes_, memory_));
    for (Eigen::Index j = 0; j < used; ++j) {
      gram_(slot, j) = gram_(j, slot) = residual_changes_.col(slot).dot(residual_changes_.col(j));
    }
  }
  previous_residual_ = residual;
  previous_image_ = f;
  const auto used = static_cast<Eigen::Index>(std::min(changes_, memory_));
  if (used == 0) return f;
  // Near the fixed point the differences become dependent: a small ridge keeps the solve sound
  // (the step is only a proposal; the sweeps' residual decides convergence).
  Eigen::MatrixXd normal = gram_.topLeftCorner(used, used);
  normal.diagonal().array() += 1e-10 * normal.trace() / static_cast<double>(used);
  const Eigen::VectorXd gamma =
      normal.ldlt().solve(residual_changes_.leftCols(used).transpose() * residual);
  if (!gamma.allFinite()) return f;
  return f - image_changes_.leftCols(used) * gamma;
}

}  // namespace birp::offline
