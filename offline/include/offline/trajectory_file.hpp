#pragma once

#include <filesystem>
#include <offline/demonstration.hpp>
#include <offline/output_set.hpp>
#include <vector>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include <birp/bimanual_model.hpp>
#include <birp/pose_state.hpp>

namespace birp::offline {

// One body's motion: positions, and for a pose model orientations, over time.
struct Trajectory {
  std::vector<double> time;                     // s, strictly increasing
  Eigen::MatrixXd position;                     // D x n
  std::vector<Eigen::Quaterniond> orientation;  // n unit quaternions, or empty (positions only)
};

// Throws std::invalid_argument, naming `source` and the sample (the line, counting from
// `first_line`, when first_line > 0), unless there are at least 2 samples, as many positions as
// times, finite strictly increasing times and finite positions, and (when there are any) as many
// unit quaternions (to 1e-3) as times.
void check_trajectory(const Trajectory& trajectory, const std::string& source, int first_line = 0);

// The leader's motion for `birp generate --leader-trajectory`: a leader CSV (header
// `time,x,y,z,qx,qy,qz,qw`, what birp-leader streams) or a canonical demonstration file (the
// `arm` of its first demonstration). Orientations are kept when `dimension` is 3 and the file
// has them. Throws std::invalid_argument naming the file and line.
[[nodiscard]] Trajectory read_leader_trajectory(const std::filesystem::path& path, Arm arm,
                                                int dimension);

// The leader CSV birp-leader reads: `time,x,y,z,qx,qy,qz,qw`, SI, robot frame. Positions of a 2-D
// model get z = 0; without orientations the orientation is the identity. Atomic.
void write_leader_csv(const Trajectory& trajectory, const std::filesystem::path& path);
// The same as one of a command's outputs, written when `outputs` is committed.
void stage_leader_csv(const Trajectory& trajectory, const std::filesystem::path& path,
                      OutputSet& outputs);

// The leader's states on a model's grid: positions at t dt (t < samples), held at the last
// one after the file ends (the runtime clamps the phase the same way), velocities by central
// differences: 2D x samples.
[[nodiscard]] Eigen::MatrixXd leader_states(const Trajectory& trajectory, double dt, int samples);

// The leader's poses on a model's grid as leader_states takes its positions, orientations by
// slerp (held likewise) and angular velocities in body axes by central differences.
// std::invalid_argument when the trajectory has no orientations.
[[nodiscard]] std::vector<PoseState<double>> leader_pose_states(const Trajectory& trajectory,
                                                                double dt, int samples);

// Both arms' generated motions as one canonical demonstration (id 0, t dt, no objects).
[[nodiscard]] DemonstrationSet as_demonstrations(const std::array<Eigen::MatrixXd, 2>& positions,
                                                 double dt);

}  // namespace birp::offline
