#pragma once

#include <array>
#include <cstddef>
#include <functional>
#include <offline/figure.hpp>
#include <offline/frame_layout.hpp>
#include <offline/model_fitting.hpp>
#include <offline/motion_generation.hpp>
#include <offline/motion_metrics.hpp>
#include <span>
#include <string>
#include <utility>
#include <vector>

namespace birp::offline {

// The paper's synthetic experiments (method.md section 9, issue 3's `birp paper`): the Bezier
// demonstrations in 2-D and 3-D, fitted with each coordination method, generated for a new
// meeting point, and a leader-follower case whose follower has no end frame.
// A new situation: where the arms are to meet, and how far each arm's start is moved from the
// demonstrations' mean start.
struct Situation {
  Eigen::VectorXd meet;                        // empty: the paper's, (5, 5) or (5, 8, 5)
  std::array<Eigen::VectorXd, 2> start_shift;  // per arm; empty: not moved
};

struct PaperSettings {
  FitOptions fit;  // EM, phase grid, tracking parameters (sigma_ctrl among them)
  double sigma_repr = kDefaultSigmaRepr;
  GenerationOptions generation;  // tolerance and iteration cap; the mode follows the method
  Situation situation;           // the one run_experiment generates for
};

// The defaults of `birp fit` on the Bezier curves' own grid (T = 50).
[[nodiscard]] PaperSettings default_paper_settings();

struct ExperimentResult {
  std::string name;  // bezier2d, bezier3d, leader_follower_2d, leader_follower_3d
  std::vector<double> meet;
  Coordination method = Coordination::None;
  MotionMetrics metrics;
  int iterations = 1;
  double residual = 0.0;
  bool converged = true;
};

inline const std::vector<std::string> kPaperExperiments{"bezier2d", "bezier3d",
                                                        "leader_follower_2d", "leader_follower_3d"};
// 2 or 3, from the experiment's name.
[[nodiscard]] int experiment_dimension(const std::string& experiment);
// The methods each experiment is run with.
[[nodiscard]] std::vector<Coordination> paper_methods(const std::string& experiment);

// One experiment with one method: fit, write the blob and read it back through libbirp's
// validator (so that generation starts from the numbers the robot would), generate, measure.
// `blob`, `motion` and `model_figure` are filled when not null.
struct ExperimentArtifacts {
  std::vector<std::byte> blob;
  std::array<Eigen::MatrixXd, 2> positions;  // D x T per arm
  std::vector<FigurePanel> frame_panels;     // the model in its frames
  DemonstrationSet demonstrations;
};
[[nodiscard]] Status run_experiment(const PaperSettings& settings, const std::string& experiment,
                                    Coordination method, ExperimentResult& result,
                                    ExperimentArtifacts* artifacts = nullptr);

// The same model, fitted once, generated for each of `situations` (settings.situation unused).
struct SituationRun {
  ExperimentResult result;
  std::array<Eigen::MatrixXd, 2> positions;  // D x T per arm
};
[[nodiscard]] Status run_experiment_in(const PaperSettings& settings, const std::string& experiment,
                                       Coordination method, std::span<const Situation> situations,
                                       std::vector<SituationRun>& runs);

struct PaperOutput {
  std::vector<ExperimentResult> results;
  std::vector<std::pair<std::string, Figure>> figures;                 // file stem, figure
  std::vector<std::pair<std::string, std::vector<std::byte>>> models;  // file stem, blob
};

// Every experiment and method; `progress` after each.
[[nodiscard]] Status run_paper_experiments(
    const PaperSettings& settings, const std::function<void(const ExperimentResult&)>& progress,
    PaperOutput& out);

// {"experiments": [{"name": ..., "meet": [...], "method": ..., "final_gap": ..., ...}, ...]}
[[nodiscard]] std::string paper_json(const std::vector<ExperimentResult>& results);
// A fixed-width table, one row per result, with relative_rms as a ratio to `none`.
[[nodiscard]] std::string paper_table(const std::vector<ExperimentResult>& results);

}  // namespace birp::offline
