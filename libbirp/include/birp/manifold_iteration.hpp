#pragma once

#include <cmath>

#include <Eigen/Core>

namespace birp {

// When an iteration on a manifold stops: its update's norm is at most `tolerance`, or it has
// updated `max_iterations` times and reports NotConverged. The default tolerance is the square
// root of the machine epsilon (1.5e-8 in double, 3.5e-4 in float): the iterations converge
// linearly, and a smaller bound would chase round-off in ill-conditioned sums.
template <typename S>
struct ManifoldIteration {
  S tolerance = std::sqrt(Eigen::NumTraits<S>::epsilon());
  int max_iterations = 20;
};

}  // namespace birp
