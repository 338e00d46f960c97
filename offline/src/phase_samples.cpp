#include <algorithm>
#include <offline/phase_samples.hpp>
#include <stdexcept>

#include <birp/unit_quaternion.hpp>

namespace birp::offline {

namespace {

// Where query time t falls: sample i and the fraction a of the way to sample i + 1 (a = 0 with
// a single sample). `i` carries over from the previous, earlier, query.
struct Bracket {
  std::size_t i = 0;
  double a = 0.0;
};

Bracket bracket(const std::vector<double>& time, double query, std::size_t from) {
  const double t = std::clamp(query, time.front(), time.back());
  std::size_t i = t < time[from] ? 0 : from;
  while (i + 2 < time.size() && time[i + 1] < t)
    ++i;
  return {i, time.size() < 2 ? 0.0 : (t - time[i]) / (time[i + 1] - time[i])};
}

// The samples the central difference at sample t of n takes, one-sided at the ends, and the
// number of steps between them.
struct Neighbours {
  Eigen::Index before = 0;
  Eigen::Index after = 0;
  [[nodiscard]] double steps() const { return static_cast<double>(after - before); }
};

Neighbours neighbours(Eigen::Index t, Eigen::Index n) {
  return {t == 0 ? 0 : t - 1, t + 1 == n ? t : t + 1};
}

}  // namespace

Eigen::MatrixXd interpolate_positions(const std::vector<double>& time,
                                      const Eigen::MatrixXd& positions,
                                      const std::vector<double>& query) {
  Eigen::MatrixXd out(positions.rows(), static_cast<Eigen::Index>(query.size()));
  Bracket b;
  for (std::size_t q = 0; q < query.size(); ++q) {
    b = bracket(time, query[q], b.i);
    const auto c = static_cast<Eigen::Index>(b.i);
    out.col(static_cast<Eigen::Index>(q)) =
        time.size() < 2 ? positions.col(0).eval()
                        : ((1 - b.a) * positions.col(c) + b.a * positions.col(c + 1)).eval();
  }
  return out;
}

std::vector<Eigen::Quaterniond> interpolate_orientations(
    const std::vector<double>& time, const std::vector<Eigen::Quaterniond>& orientations,
    const std::vector<double>& query) {
  std::vector<Eigen::Quaterniond> out;
  out.reserve(query.size());
  Bracket b;
  for (const double t : query) {
    b = bracket(time, t, b.i);
    const Eigen::Quaterniond q =
        time.size() < 2 ? orientations[0]
                        : orientations[b.i].slerp(b.a, orientations[b.i + 1]);  // shortest arc
    out.push_back(out.empty() ? in_hemisphere_of<double>(q, Eigen::Quaterniond::Identity())
                              : in_hemisphere_of<double>(q, out.back()));
  }
  return out;
}

Eigen::MatrixXd angular_velocities(const std::vector<Eigen::Quaterniond>& orientations, double dt) {
  const auto n = static_cast<Eigen::Index>(orientations.size());
  Eigen::MatrixXd out(3, n);
  for (Eigen::Index t = 0; t < n; ++t) {
    const Neighbours m = neighbours(t, n);
    const auto& qa = orientations[static_cast<std::size_t>(m.before)];
    const auto& qb = orientations[static_cast<std::size_t>(m.after)];
    out.col(t) = m.after == m.before ? Eigen::Vector3d::Zero()
                                     : (log_at<double>(qa, qb) / (m.steps() * dt)).eval();
  }
  return out;
}

Eigen::MatrixXd states_from_positions(const Eigen::MatrixXd& positions, double dt) {
  const Eigen::Index d = positions.rows();
  const Eigen::Index n = positions.cols();
  Eigen::MatrixXd states(2 * d, n);
  states.topRows(d) = positions;
  for (Eigen::Index t = 0; t < n; ++t) {
    const Neighbours m = neighbours(t, n);
    states.col(t).tail(d) = (positions.col(m.after) - positions.col(m.before)) / (m.steps() * dt);
  }
  return states;
}

PhaseSamples resample_demonstrations(const DemonstrationSet& set, int samples) {
  if (samples < 2) throw std::invalid_argument("the phase grid needs at least 2 samples");
  PhaseSamples out;
  out.dimension = set.dimension;
  out.samples = samples;
  for (const Demonstration& demo : set.demos) {
    const double duration = demo.duration();
    out.mean_duration += duration / static_cast<double>(set.demos.size());
    std::vector<double> query(static_cast<std::size_t>(samples));
    for (int t = 0; t < samples; ++t)
      query[static_cast<std::size_t>(t)] = demo.time.front() + duration * t / (samples - 1);
    const double dt = duration / (samples - 1);
    std::array<Eigen::MatrixXd, 2> states;
    for (std::size_t h = 0; h < 2; ++h)
      states[h] =
          states_from_positions(interpolate_positions(demo.time, demo.arm[h].position, query), dt);
    out.states.push_back(std::move(states));
    if (set.has_orientation) {
      std::array<std::vector<Eigen::Quaterniond>, 2> orientations;
      std::array<Eigen::MatrixXd, 2> rates;
      for (std::size_t h = 0; h < 2; ++h) {
        orientations[h] = interpolate_orientations(demo.time, demo.arm[h].orientation, query);
        rates[h] = angular_velocities(orientations[h], dt);
      }
      out.orientations.push_back(std::move(orientations));
      out.angular_velocities.push_back(std::move(rates));
    }
  }
  return out;
}

Eigen::MatrixXd mean_relative_position(const PhaseSamples& samples) {
  Eigen::MatrixXd mean = Eigen::MatrixXd::Zero(samples.dimension, samples.samples);
  for (const auto& demo : samples.states)
    mean += demo[0].topRows(samples.dimension) - demo[1].topRows(samples.dimension);
  return mean / static_cast<double>(samples.states.size());
}

}  // namespace birp::offline
