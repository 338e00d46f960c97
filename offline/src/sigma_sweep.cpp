#include <cstdio>
#include <map>
#include <offline/sigma_sweep.hpp>

#include <nlohmann/json.hpp>

namespace birp::offline {

Status run_sigma_sweep(const PaperSettings& base, const std::vector<double>& sigma_repr,
                       const std::vector<double>& sigma_ctrl,
                       const std::function<void(const SweepRow&)>& progress,
                       std::vector<SweepRow>& rows) {
  rows.clear();
  std::map<std::string, double> none;
  for (const std::string& experiment : kPaperExperiments) {
    ExperimentResult r;
    if (const Status s = run_experiment(base, experiment, Coordination::None, r); !is_ok(s))
      return s;
    none[experiment] = r.metrics.relative_rms;
  }
  const auto sweep = [&](const char* parameter, const std::vector<double>& values,
                         Coordination method, bool leader_follower) -> Status {
    for (const std::string& experiment : kPaperExperiments) {
      if ((experiment.rfind("leader_follower", 0) == 0) && !leader_follower) continue;
      for (const double value : values) {
        PaperSettings settings = base;
        (method == Coordination::Control ? settings.fit.tracking.sigma_ctrl : settings.sigma_repr) =
            value;
        SweepRow row{parameter, value, {}, 0.0};
        if (const Status s = run_experiment(settings, experiment, method, row.result); !is_ok(s)) {
          return s;
        }
        row.relative_rms_ratio = row.result.metrics.relative_rms / none[experiment];
        rows.push_back(row);
        if (progress) progress(row);
      }
    }
    return Status::Ok;
  };
  if (const Status s = sweep("sigma_repr", sigma_repr, Coordination::Representation, true);
      !is_ok(s)) {
    return s;
  }
  return sweep("sigma_ctrl", sigma_ctrl, Coordination::Control, false);
}

std::string sweep_table(const std::vector<SweepRow>& rows) {
  std::string out =
      "parameter   value     experiment          final_gap  meet_err_l  meet_err_r  "
      "relative_rms  vs none  iterations\n";
  for (const SweepRow& row : rows) {
    const ExperimentResult& r = row.result;
    std::array<char, 200> line{};
    std::snprintf(line.data(), line.size(),
                  "%-10s %7.4g    %-18s %10.4f %11.4f %11.4f %13.4f %8.3f %6d%s\n",
                  row.parameter.c_str(), row.value, r.name.c_str(), r.metrics.final_gap,
                  r.metrics.meet_error_left, r.metrics.meet_error_right, r.metrics.relative_rms,
                  row.relative_rms_ratio, r.iterations, r.converged ? "" : " (cap)");
    out += line.data();
  }
  return out;
}

std::string sweep_json(const std::vector<SweepRow>& rows) {
  nlohmann::json out = nlohmann::json::array();
  for (const SweepRow& row : rows) {
    const ExperimentResult& r = row.result;
    out.push_back({{"parameter", row.parameter},
                   {"value", row.value},
                   {"name", r.name},
                   {"method", to_string(r.method)},
                   {"final_gap", r.metrics.final_gap},
                   {"meet_error_left", r.metrics.meet_error_left},
                   {"meet_error_right", r.metrics.meet_error_right},
                   {"relative_rms", r.metrics.relative_rms},
                   {"relative_rms_ratio", row.relative_rms_ratio},
                   {"iterations", r.iterations},
                   {"converged", r.converged}});
  }
  return nlohmann::json{{"sweep", out}}.dump(1) + "\n";
}

}  // namespace birp::offline
