#pragma once

#include <array>
#include <offline/demonstration.hpp>
#include <vector>

#include <Eigen/Core>
#include <Eigen/Geometry>

namespace birp::offline {

// Demonstrations on a common phase grid (method.md section 1): every demonstration resampled to
// T samples at s_t = t / (T - 1) over its own duration, velocities by central differences with
// its own time step (one-sided at the ends).
struct PhaseSamples {
  int dimension = 3;
  int samples = 0;                                     // T
  double mean_duration = 0.0;                          // s
  std::vector<std::array<Eigen::MatrixXd, 2>> states;  // [demo][arm]: 2D x T, [x; xdot]
  // With orientation (DemonstrationSet::has_orientation), [demo][arm]: the hand's orientation at
  // each sample (slerp, signs continuous along the track) and its angular velocity in its own
  // axes, as birp::PoseState holds it (3 x T, central differences of the rotation). Empty
  // without.
  std::vector<std::array<std::vector<Eigen::Quaterniond>, 2>> orientations;
  std::vector<std::array<Eigen::MatrixXd, 2>> angular_velocities;

  [[nodiscard]] bool has_orientation() const { return !orientations.empty(); }
};

// Throws std::invalid_argument for samples < 2.
[[nodiscard]] PhaseSamples resample_demonstrations(const DemonstrationSet& set, int samples);

// Positions at the query times by linear interpolation, held constant outside [time.front(),
// time.back()]. positions: D x n, time strictly increasing.
[[nodiscard]] Eigen::MatrixXd interpolate_positions(const std::vector<double>& time,
                                                    const Eigen::MatrixXd& positions,
                                                    const std::vector<double>& query);

// Orientations at the query times by slerp between the neighbouring samples, held constant
// outside [time.front(), time.back()]. The result's signs are continuous (each in the previous
// one's hemisphere), whatever the input's.
[[nodiscard]] std::vector<Eigen::Quaterniond> interpolate_orientations(
    const std::vector<double>& time, const std::vector<Eigen::Quaterniond>& orientations,
    const std::vector<double>& query);

// Angular velocities in the body's own axes (3 x T) of orientations sampled every dt: the
// rotation from one neighbour to the other, q_a^-1 q_b, as a rotation vector over the time
// between them.
[[nodiscard]] Eigen::MatrixXd angular_velocities(
    const std::vector<Eigen::Quaterniond>& orientations, double dt);

// [x; xdot] (2D x T) from positions sampled every dt.
[[nodiscard]] Eigen::MatrixXd states_from_positions(const Eigen::MatrixXd& positions, double dt);

// The demonstrations' mean left - right position at each phase sample: D x T.
[[nodiscard]] Eigen::MatrixXd mean_relative_position(const PhaseSamples& samples);

}  // namespace birp::offline
