#include <cmath>
#include <offline/csv_table.hpp>
#include <offline/demonstration_file.hpp>
#include <offline/output_set.hpp>
#include <offline/phase_samples.hpp>
#include <offline/text_fields.hpp>
#include <offline/trajectory_file.hpp>
#include <stdexcept>

namespace birp::offline {

namespace {
const std::vector<std::string> kLeaderColumns{"time", "x", "y", "z", "qx", "qy", "qz", "qw"};
constexpr double kLeaderQuaternionTolerance = 1e-3;  // a CSV's printed digits

// The model's grid from the trajectory's first instant: t dt for t < samples.
std::vector<double> grid_times(const Trajectory& trajectory, double dt, int samples) {
  std::vector<double> query(static_cast<std::size_t>(samples));
  for (int t = 0; t < samples; ++t)
    query[static_cast<std::size_t>(t)] = trajectory.time.front() + t * dt;
  return query;
}
}  // namespace

void check_trajectory(const Trajectory& trajectory, const std::string& source, int first_line) {
  const std::vector<double>& time = trajectory.time;
  if (time.size() < 2) throw std::invalid_argument(source + ": fewer than 2 samples");
  if (trajectory.position.cols() != static_cast<Eigen::Index>(time.size())) {
    throw std::invalid_argument(source + ": " + std::to_string(trajectory.position.cols()) +
                                " positions for " + std::to_string(time.size()) + " times");
  }
  if (!trajectory.orientation.empty() && trajectory.orientation.size() != time.size()) {
    throw std::invalid_argument(source + ": " + std::to_string(trajectory.orientation.size()) +
                                " orientations for " + std::to_string(time.size()) + " times");
  }
  for (std::size_t t = 0; t < time.size(); ++t) {
    const std::string where = source + (first_line > 0 ? ":" : " sample ") +
                              std::to_string(t + static_cast<std::size_t>(std::max(first_line, 0)));
    if (!std::isfinite(time[t]) || (t > 0 && !(time[t] > time[t - 1]))) {
      throw std::invalid_argument(where + ": time is not finite and strictly increasing");
    }
    if (!trajectory.position.col(static_cast<Eigen::Index>(t)).allFinite()) {
      throw std::invalid_argument(where + ": non-finite position");
    }
    if (!trajectory.orientation.empty() &&
        !(std::abs(trajectory.orientation[t].norm() - 1.0) <= kLeaderQuaternionTolerance)) {
      throw std::invalid_argument(where + ": orientation is not a unit quaternion");
    }
  }
}

Trajectory read_leader_trajectory(const std::filesystem::path& path, Arm arm, int dimension) {
  Trajectory out;
  const std::string source = path.string();
  if (path.extension() == ".csv") {
    const Table table = read_csv_table(path);
    if (table.columns == kLeaderColumns) {
      if (dimension != 3 && dimension != 2) throw std::invalid_argument("dimension 2 or 3");
      out.time.assign(table.values.col(0).data(), table.values.col(0).data() + table.values.rows());
      out.position = table.values.middleCols(1, dimension).transpose();
      for (Eigen::Index t = 0; dimension == 3 && t < table.values.rows(); ++t) {
        const auto& row = table.values.row(t);
        out.orientation.emplace_back(row[7], row[4], row[5], row[6]);
      }
      check_trajectory(out, source, 2);
      for (Eigen::Quaterniond& q : out.orientation)
        q.normalize();
      return out;
    }
  }
  const DemonstrationSet set = read_demonstrations(path);
  if (set.dimension != dimension) {
    throw std::invalid_argument(source + ": " + std::to_string(set.dimension) +
                                "-D demonstrations for a " + std::to_string(dimension) +
                                "-D model");
  }
  out.time = set.demos.front().time;
  out.position = set.demos.front().arm[index(arm)].position;
  out.orientation = set.demos.front().arm[index(arm)].orientation;
  return out;
}

void write_leader_csv(const Trajectory& trajectory, const std::filesystem::path& path) {
  OutputSet outputs;
  stage_leader_csv(trajectory, path, outputs);
  outputs.commit();
}

void stage_leader_csv(const Trajectory& trajectory, const std::filesystem::path& path,
                      OutputSet& outputs) {
  Table table;
  table.columns = kLeaderColumns;
  const auto n = static_cast<Eigen::Index>(trajectory.time.size());
  table.values = Eigen::MatrixXd::Zero(n, 8);
  for (Eigen::Index t = 0; t < n; ++t) {
    table.values(t, 0) = trajectory.time[static_cast<std::size_t>(t)];
    table.values.block(t, 1, 1, trajectory.position.rows()) =
        trajectory.position.col(t).transpose();
    const Eigen::Quaterniond q = trajectory.orientation.empty()
                                     ? Eigen::Quaterniond::Identity()
                                     : trajectory.orientation[static_cast<std::size_t>(t)];
    table.values.block<1, 4>(t, 4) = q.coeffs().transpose();  // qx, qy, qz, qw
  }
  outputs.stage(path, [&](std::ostream& out) { write_csv_table(table, out); });
}

Eigen::MatrixXd leader_states(const Trajectory& trajectory, double dt, int samples) {
  const std::vector<double> query = grid_times(trajectory, dt, samples);
  return states_from_positions(interpolate_positions(trajectory.time, trajectory.position, query),
                               dt);
}

std::vector<PoseState<double>> leader_pose_states(const Trajectory& trajectory, double dt,
                                                  int samples) {
  if (trajectory.orientation.empty()) {
    throw std::invalid_argument(
        "the leader's trajectory has no orientations (a pose model needs them)");
  }
  const std::vector<double> query = grid_times(trajectory, dt, samples);
  const Eigen::MatrixXd states = leader_states(trajectory, dt, samples);
  const std::vector<Eigen::Quaterniond> q =
      interpolate_orientations(trajectory.time, trajectory.orientation, query);
  const Eigen::MatrixXd w = angular_velocities(q, dt);
  std::vector<PoseState<double>> out(static_cast<std::size_t>(samples));
  for (int t = 0; t < samples; ++t) {
    const auto i = static_cast<std::size_t>(t);
    out[i] = {states.col(t).head<3>(), q[i], states.col(t).tail<3>(), w.col(t)};
  }
  return out;
}

DemonstrationSet as_demonstrations(const std::array<Eigen::MatrixXd, 2>& positions, double dt) {
  DemonstrationSet set;
  set.dimension = static_cast<int>(positions[0].rows());
  Demonstration demo;
  for (Eigen::Index t = 0; t < positions[0].cols(); ++t)
    demo.time.push_back(static_cast<double>(t) * dt);
  demo.arm[0].position = positions[0];
  demo.arm[1].position = positions[1];
  set.demos.push_back(std::move(demo));
  return set;
}

}  // namespace birp::offline
