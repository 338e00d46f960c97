#pragma once

#include <array>
#include <offline/demonstration.hpp>
#include <vector>

#include <Eigen/Core>

namespace birp::offline {

// Demonstrations on a common phase grid (method.md section 1): every demonstration resampled to
// T samples at s_t = t / (T - 1) over its own duration, velocities by central differences with
// its own time step (one-sided at the ends).
struct PhaseSamples {
  int dimension = 3;
  int samples = 0;                                     // T
  double mean_duration = 0.0;                          // s
  std::vector<std::array<Eigen::MatrixXd, 2>> states;  // [demo][arm]: 2D x T, [x; xdot]
};

// Throws std::invalid_argument for samples < 2.
[[nodiscard]] PhaseSamples resample_demonstrations(const DemonstrationSet& set, int samples);

// Positions at the query times by linear interpolation, held constant outside [time.front(),
// time.back()]. positions: D x n, time strictly increasing.
[[nodiscard]] Eigen::MatrixXd interpolate_positions(const std::vector<double>& time,
                                                    const Eigen::MatrixXd& positions,
                                                    const std::vector<double>& query);

// [x; xdot] (2D x T) from positions sampled every dt.
[[nodiscard]] Eigen::MatrixXd states_from_positions(const Eigen::MatrixXd& positions, double dt);

// The demonstrations' mean left - right position at each phase sample: D x T.
[[nodiscard]] Eigen::MatrixXd mean_relative_position(const PhaseSamples& samples);

}  // namespace birp::offline
