#include <algorithm>
#include <offline/phase_samples.hpp>
#include <stdexcept>

namespace birp::offline {

Eigen::MatrixXd interpolate_positions(const std::vector<double>& time,
                                      const Eigen::MatrixXd& positions,
                                      const std::vector<double>& query) {
  Eigen::MatrixXd out(positions.rows(), static_cast<Eigen::Index>(query.size()));
  std::size_t i = 0;
  for (std::size_t q = 0; q < query.size(); ++q) {
    const double t = std::clamp(query[q], time.front(), time.back());
    if (t < time[i]) i = 0;
    while (i + 2 < time.size() && time[i + 1] < t)
      ++i;
    const double a = time.size() < 2 ? 0.0 : (t - time[i]) / (time[i + 1] - time[i]);
    const auto c = static_cast<Eigen::Index>(i);
    out.col(static_cast<Eigen::Index>(q)) =
        time.size() < 2 ? positions.col(0).eval()
                        : ((1 - a) * positions.col(c) + a * positions.col(c + 1)).eval();
  }
  return out;
}

Eigen::MatrixXd states_from_positions(const Eigen::MatrixXd& positions, double dt) {
  const Eigen::Index d = positions.rows();
  const Eigen::Index n = positions.cols();
  Eigen::MatrixXd states(2 * d, n);
  states.topRows(d) = positions;
  for (Eigen::Index t = 0; t < n; ++t) {
    const Eigen::Index a = t == 0 ? 0 : t - 1;
    const Eigen::Index b = t + 1 == n ? t : t + 1;
    states.col(t).tail(d) =
        (positions.col(b) - positions.col(a)) / (static_cast<double>(b - a) * dt);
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
