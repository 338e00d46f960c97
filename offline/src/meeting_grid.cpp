#include <algorithm>
#include <cassert>
#include <cstdio>
#include <offline/json_array.hpp>
#include <offline/meeting_grid.hpp>
#include <offline/synthetic_demonstrations.hpp>
#include <offline/task.hpp>

#include <nlohmann/json.hpp>

namespace birp::offline {

namespace {

std::vector<Eigen::VectorXd> meeting_offsets(int dimension) {
  std::vector<Eigen::VectorXd> out{Eigen::VectorXd::Zero(dimension)};
  for (int axis = 0; axis < dimension; ++axis) {
    for (const double sign : {-1.0, 1.0}) {
      Eigen::VectorXd o = Eigen::VectorXd::Zero(dimension);
      o[axis] = sign;
      out.push_back(o);
    }
  }
  if (dimension == 2) {
    for (const double x : {-1.0, 1.0}) {
      for (const double y : {-1.0, 1.0})
        out.push_back(Eigen::Vector2d(x, y));
    }
  }
  return out;
}

struct Accumulator {
  GridSummary summary;
  void add(const Situation& situation, const SituationRun& run) {
    GridSummary& s = summary;
    const ExperimentResult& r = run.result;
    s.runs.push_back(
        {situation, r, {run.positions[0].rightCols(1), run.positions[1].rightCols(1)}});
    ++s.situations;
    s.mean.final_gap += r.metrics.final_gap;
    s.mean.meet_error_left += r.metrics.meet_error_left;
    s.mean.meet_error_right += r.metrics.meet_error_right;
    s.mean.relative_rms += r.metrics.relative_rms;
    s.worst_gap = std::max(s.worst_gap, r.metrics.final_gap);
    s.worst_meet_error =
        std::max({s.worst_meet_error, r.metrics.meet_error_left, r.metrics.meet_error_right});
    if (!r.converged) ++s.unconverged;
  }
  // `none`: the same situations' runs without coordination.
  GridSummary finish(const std::vector<GridRun>& none) {
    assert(none.size() == summary.runs.size());
    const auto n = static_cast<double>(summary.situations);
    summary.mean.final_gap /= n;
    summary.mean.meet_error_left /= n;
    summary.mean.meet_error_right /= n;
    summary.mean.relative_rms /= n;
    for (std::size_t i = 0; i < summary.runs.size(); ++i) {
      // Half a thousandth of the paper's units: two runs of one motion are not "further".
      constexpr double kTie = 5e-4;
      const MotionMetrics& m = summary.runs[i].result.metrics;
      const MotionMetrics& alone = none[i].result.metrics;
      if (m.meet_error_left > alone.meet_error_left + kTie ||
          m.meet_error_right > alone.meet_error_right + kTie) {
        ++summary.further_than_none;
      }
    }
    return summary;
  }
};

}  // namespace

std::vector<Situation> held_out_situations(int dimension) {
  const Task mean = mean_task(bezier_demonstrations(dimension), {});
  const Eigen::VectorXd met = (mean.end[0] + mean.end[1]) / 2.0;
  const Eigen::VectorXd zero = Eigen::VectorXd::Zero(dimension);
  const Eigen::VectorXd half = Eigen::VectorXd::Constant(dimension, 0.5);
  std::vector<Situation> out;
  for (const Eigen::VectorXd& offset : meeting_offsets(dimension)) {
    for (const std::array<Eigen::VectorXd, 2>& shift :
         {std::array{zero, zero}, std::array{half, zero}, std::array{zero, (-half).eval()}}) {
      out.push_back({met + offset, shift});
    }
  }
  return out;
}

Status run_meeting_grid(const PaperSettings& base,
                        const std::function<void(const GridSummary&)>& progress,
                        std::vector<GridSummary>& out) {
  out.clear();
  for (const std::string& experiment : kPaperExperiments) {
    const std::vector<Situation> situations = held_out_situations(experiment_dimension(experiment));
    std::vector<GridRun> none;
    // paper_methods lists None first: the others are counted against it.
    for (const Coordination method : paper_methods(experiment)) {
      Accumulator acc;
      acc.summary.experiment = experiment;
      acc.summary.method = method;
      std::vector<SituationRun> runs;
      if (const Status s = run_experiment_in(base, experiment, method, situations, runs);
          !is_ok(s)) {
        return s;
      }
      for (std::size_t i = 0; i < runs.size(); ++i)
        acc.add(situations[i], runs[i]);
      if (method == Coordination::None) none = acc.summary.runs;
      out.push_back(acc.finish(none));
      if (progress) progress(out.back());
    }
  }
  return Status::Ok;
}

Figure meeting_grid_figure(const std::vector<GridSummary>& rows, const std::string& experiment) {
  Figure figure;
  figure.title = experiment +
                 " on the held-out situations: each meeting point (black) and where each hand "
                 "ended";
  figure.legend = {{"left", kLeftColor, 1.0}, {"right", kRightColor, 1.0}};
  for (const GridSummary& row : rows) {
    if (row.experiment != experiment) continue;
    FigurePanel panel;
    panel.title = to_string(row.method);
    for (const GridRun& run : row.runs) {
      const Eigen::VectorXd& meet = run.situation.meet;
      panel.markers.push_back({meet, "#000000", ""});
      for (std::size_t hand = 0; hand < 2; ++hand) {
        Eigen::MatrixXd line(meet.size(), 2);
        line << meet, run.hand_end[hand];
        panel.curves.push_back({line, hand == 0 ? kLeftColor : kRightColor, 1.0, 0.8, false});
      }
    }
    figure.panels.push_back(std::move(panel));
  }
  figure.columns = static_cast<int>(figure.panels.size());
  return figure;
}

std::string meeting_grid_table(const std::vector<GridSummary>& rows) {
  std::string out =
      "experiment           method  situations  gap mean  gap max  meet_err_l  meet_err_r  "
      "meet_err max  relative_rms  further than none\n";
  for (const GridSummary& r : rows) {
    std::array<char, 200> line{};
    std::snprintf(line.data(), line.size(),
                  "%-20s %-6s %10d %9.3f %8.3f %11.3f %11.3f %13.3f %13.3f %18d%s\n",
                  r.experiment.c_str(), to_string(r.method), r.situations, r.mean.final_gap,
                  r.worst_gap, r.mean.meet_error_left, r.mean.meet_error_right, r.worst_meet_error,
                  r.mean.relative_rms, r.further_than_none, r.unconverged > 0 ? " (cap)" : "");
    out += line.data();
  }
  return out;
}

std::string meeting_grid_json(const std::vector<GridSummary>& rows) {
  nlohmann::json out = nlohmann::json::array();
  for (const GridSummary& r : rows) {
    nlohmann::json runs = nlohmann::json::array();
    for (const GridRun& run : r.runs) {
      const Situation& s = run.situation;
      const MotionMetrics& m = run.result.metrics;
      runs.push_back({{"meet", json_array(s.meet)},
                      {"start_shift", {json_array(s.start_shift[0]), json_array(s.start_shift[1])}},
                      {"final_gap", m.final_gap},
                      {"meet_error_left", m.meet_error_left},
                      {"meet_error_right", m.meet_error_right},
                      {"relative_rms", m.relative_rms},
                      {"iterations", run.result.iterations}});
    }
    out.push_back({{"name", r.experiment},
                   {"method", to_string(r.method)},
                   {"situations", r.situations},
                   {"mean_final_gap", r.mean.final_gap},
                   {"worst_final_gap", r.worst_gap},
                   {"mean_meet_error_left", r.mean.meet_error_left},
                   {"mean_meet_error_right", r.mean.meet_error_right},
                   {"worst_meet_error", r.worst_meet_error},
                   {"mean_relative_rms", r.mean.relative_rms},
                   {"further_than_none", r.further_than_none},
                   {"unconverged", r.unconverged},
                   {"runs", runs}});
  }
  return nlohmann::json{{"grid", out}}.dump(1) + "\n";
}

}  // namespace birp::offline
