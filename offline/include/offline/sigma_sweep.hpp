#pragma once

#include <functional>
#include <offline/paper_experiments.hpp>
#include <string>
#include <vector>

namespace birp::offline {

// The sweep the defaults of sigma_repr and sigma_ctrl were chosen by (docs/method-notes.md):
// the paper's experiments with `repr` over sigma_repr (synergistic and leader-follower) and with
// `ctrl` over sigma_ctrl, every other setting at its default; `none` once per experiment for the
// ratios.
struct SweepRow {
  std::string parameter;  // "sigma_repr" or "sigma_ctrl"
  double value = 0.0;
  ExperimentResult result;
  double relative_rms_ratio = 0.0;  // to `none` in the same experiment
};

[[nodiscard]] Status run_sigma_sweep(const PaperSettings& base,
                                     const std::vector<double>& sigma_repr,
                                     const std::vector<double>& sigma_ctrl,
                                     const std::function<void(const SweepRow&)>& progress,
                                     std::vector<SweepRow>& rows);

[[nodiscard]] std::string sweep_table(const std::vector<SweepRow>& rows);
[[nodiscard]] std::string sweep_json(const std::vector<SweepRow>& rows);

}  // namespace birp::offline
