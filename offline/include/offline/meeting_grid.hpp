#pragma once

#include <array>
#include <functional>
#include <offline/figure.hpp>
#include <offline/paper_experiments.hpp>
#include <string>
#include <vector>

namespace birp::offline {

// New situations for the paper's experiments, held out from the paper's own (5, 5) and
// (5, 8, 5): the demonstrations' mean meeting point itself, moved by one unit along each axis
// and, in 2-D, by (+-1, +-1); for each, the mean starts, the left start moved by +0.5 and the
// right start moved by -0.5 on every axis. docs/method-notes.md, "The meeting point".
[[nodiscard]] std::vector<Situation> held_out_situations(int dimension);

// One experiment and method in one situation: what it measured and where each hand ended.
struct GridRun {
  Situation situation;
  ExperimentResult result;
  std::array<Eigen::VectorXd, 2> hand_end;
};

// One experiment and method over every situation.
struct GridSummary {
  std::string experiment;
  Coordination method = Coordination::None;
  int situations = 0;
  MotionMetrics mean;  // each metric averaged over the situations
  double worst_gap = 0.0;
  double worst_meet_error = 0.0;  // the largest of either hand's, over the situations
  // Situations where a hand ends further from the meeting point than it does with `none`.
  int further_than_none = 0;
  int unconverged = 0;        // synergistic iterations stopped by the cap
  std::vector<GridRun> runs;  // one per situation, in held_out_situations' order
};

// Every experiment of `birp paper` with each of its methods on every situation; `progress`
// after each experiment and method.
[[nodiscard]] Status run_meeting_grid(const PaperSettings& base,
                                      const std::function<void(const GridSummary&)>& progress,
                                      std::vector<GridSummary>& out);

// One panel per method of `experiment`: each situation's meeting point and a line from it to
// where each hand ended.
[[nodiscard]] Figure meeting_grid_figure(const std::vector<GridSummary>& rows,
                                         const std::string& experiment);

[[nodiscard]] std::string meeting_grid_table(const std::vector<GridSummary>& rows);
[[nodiscard]] std::string meeting_grid_json(const std::vector<GridSummary>& rows);

}  // namespace birp::offline
