#include <cstdio>
#include <offline/fitted_model.hpp>
#include <offline/model_figures.hpp>
#include <offline/paper_experiments.hpp>
#include <offline/synthetic_demonstrations.hpp>

#include <nlohmann/json.hpp>

namespace birp::offline {

namespace {

bool is_leader_follower(const std::string& experiment) {
  return experiment.rfind("leader_follower", 0) == 0;
}

Eigen::VectorXd meeting_point(int dimension) {
  Eigen::VectorXd meet(dimension);
  if (dimension == 2) {
    meet << 5, 5;
  } else {
    meet << 5, 8, 5;
  }
  return meet;
}

template <int D>
Status run(const PaperSettings& settings, const std::string& experiment, Coordination method,
           std::span<const Situation> situations, std::vector<SituationRun>& runs,
           ExperimentArtifacts* artifacts) {
  const DemonstrationSet demos = bezier_demonstrations(D);
  const bool leader_follower = is_leader_follower(experiment);
  // Leader-follower: the left arm leads with its start and end frames; the follower has no end
  // frame, only its start and (with coordination) the relative frame.
  const FrameLayout layout =
      leader_follower ? make_frame_layout("start,end",
                                          method == Coordination::None ? "start" : "start,relative",
                                          "", Coordination::None, settings.sigma_repr, demos)
                      : make_frame_layout("start,end", "start,end", "relative_start,relative_end",
                                          method, settings.sigma_repr, demos);
  FitOptions fit = settings.fit;
  fit.label = experiment + " " + to_string(method);
  FittedModel<D> fitted;
  if (const Status s = fit_validated_model<D>(demos, layout, fit, fitted); !is_ok(s)) return s;
  const OfflineModel<D>& model = fitted.model;
  GenerationOptions generation = settings.generation;
  generation.leader = Arm::Left;
  generation.mode = leader_follower ? GenerationMode::LeaderFollower : default_mode(model);
  runs.clear();
  for (const Situation& situation : situations) {
    Task task = mean_task(demos, layout.objects);
    const Eigen::VectorXd meet = situation.meet.size() == D ? situation.meet : meeting_point(D);
    task.end = {meet, meet};
    for (std::size_t a = 0; a < 2; ++a) {
      if (situation.start_shift[a].size() == D) task.start[a] += situation.start_shift[a];
    }
    GeneratedMotion<D> motion;
    if (const Status s =
            generate_motion<D>(model, to_task_parameters<D>(task), generation, {}, motion);
        !is_ok(s)) {
      return s;
    }
    SituationRun run{{}, {positions(motion, Arm::Left), positions(motion, Arm::Right)}};
    ExperimentResult& result = run.result;
    result.name = experiment;
    result.meet.assign(meet.data(), meet.data() + meet.size());
    result.method = method;
    result.metrics = measure_against_demonstrations(run.positions, meet, demos);
    result.iterations = motion.iterations;
    result.residual = motion.residual;
    result.converged = motion.converged;
    runs.push_back(std::move(run));
  }
  if (artifacts != nullptr) {
    artifacts->blob = std::move(fitted.blob);
    artifacts->positions = runs.front().positions;
    artifacts->frame_panels = frame_panels(model, demos, layout.objects);
    artifacts->demonstrations = demos;
  }
  return Status::Ok;
}

Status run_dimension(const PaperSettings& settings, const std::string& experiment,
                     Coordination method, std::span<const Situation> situations,
                     std::vector<SituationRun>& runs, ExperimentArtifacts* artifacts) {
  return experiment_dimension(experiment) == 2
             ? run<2>(settings, experiment, method, situations, runs, artifacts)
             : run<3>(settings, experiment, method, situations, runs, artifacts);
}

}  // namespace

int experiment_dimension(const std::string& experiment) {
  return experiment[experiment.size() - 2] - '0';  // "...2d" or "...3d"
}

PaperSettings default_paper_settings() {
  PaperSettings s;
  s.fit.samples = kBezierSamples;
  return s;
}

std::vector<Coordination> paper_methods(const std::string& experiment) {
  if (is_leader_follower(experiment)) return {Coordination::None, Coordination::Representation};
  return {Coordination::None, Coordination::Representation, Coordination::Control,
          Coordination::All};
}

Status run_experiment(const PaperSettings& settings, const std::string& experiment,
                      Coordination method, ExperimentResult& result,
                      ExperimentArtifacts* artifacts) {
  std::vector<SituationRun> runs;
  if (const Status s =
          run_dimension(settings, experiment, method, {&settings.situation, 1}, runs, artifacts);
      !is_ok(s)) {
    return s;
  }
  result = std::move(runs.front().result);
  return Status::Ok;
}

Status run_experiment_in(const PaperSettings& settings, const std::string& experiment,
                         Coordination method, std::span<const Situation> situations,
                         std::vector<SituationRun>& runs) {
  if (situations.empty()) return Status::InvalidArgument;
  return run_dimension(settings, experiment, method, situations, runs, nullptr);
}

Status run_paper_experiments(const PaperSettings& settings,
                             const std::function<void(const ExperimentResult&)>& progress,
                             PaperOutput& out) {
  out = {};
  for (const std::string& experiment : kPaperExperiments) {
    Figure figure;
    figure.title = experiment +
                   ": demonstrations, the model in its frames (relative "
                   "parameterization), generated motions (light: no coordination)";
    figure.legend = {{"left", kLeftColor, 1.0},
                     {"right", kRightColor, 1.0},
                     {"left, none", kLeftColor, 0.3},
                     {"right, none", kRightColor, 0.3}};
    std::vector<FigurePanel> motions;
    MotionPair baseline;
    for (const Coordination method : paper_methods(experiment)) {
      ExperimentResult result;
      ExperimentArtifacts artifacts;
      if (const Status s = run_experiment(settings, experiment, method, result, &artifacts);
          !is_ok(s)) {
        return s;
      }
      out.results.push_back(result);
      out.models.emplace_back(experiment + "_" + to_string(method), std::move(artifacts.blob));
      if (progress) progress(result);
      const Eigen::VectorXd meet = Eigen::Map<const Eigen::VectorXd>(
          result.meet.data(), static_cast<Eigen::Index>(result.meet.size()));
      if (method == Coordination::None) {
        baseline.positions = artifacts.positions;
        figure.panels.push_back(demonstrations_panel(artifacts.demonstrations, "demonstrations"));
        continue;
      }
      if (method == Coordination::Representation) {
        for (FigurePanel& p : artifacts.frame_panels)
          figure.panels.push_back(std::move(p));
      }
      motions.push_back(motion_panel(std::string(to_string(method)) + " vs none",
                                     MotionPair{artifacts.positions, {}}, &baseline, &meet));
    }
    for (FigurePanel& p : motions)
      figure.panels.push_back(std::move(p));
    figure.columns = is_leader_follower(experiment) ? 4 : 5;
    out.figures.emplace_back(experiment, std::move(figure));
  }
  return Status::Ok;
}

std::string paper_json(const std::vector<ExperimentResult>& results) {
  nlohmann::json experiments = nlohmann::json::array();
  for (const ExperimentResult& r : results) {
    experiments.push_back({{"name", r.name},
                           {"meet", r.meet},
                           {"method", to_string(r.method)},
                           {"final_gap", r.metrics.final_gap},
                           {"meet_error_left", r.metrics.meet_error_left},
                           {"meet_error_right", r.metrics.meet_error_right},
                           {"relative_rms", r.metrics.relative_rms},
                           {"iterations", r.iterations},
                           {"residual", r.residual},
                           {"converged", r.converged}});
  }
  return nlohmann::json{{"experiments", experiments}}.dump(1) + "\n";
}

std::string paper_table(const std::vector<ExperimentResult>& results) {
  std::string out =
      "experiment           method  final_gap  meet_err_l  meet_err_r  relative_rms  vs none  "
      "iterations\n";
  for (const ExperimentResult& r : results) {
    double none = 0.0;
    for (const ExperimentResult& n : results) {
      if (n.name == r.name && n.method == Coordination::None) none = n.metrics.relative_rms;
    }
    std::array<char, 160> line{};
    std::snprintf(line.data(), line.size(), "%-20s %-6s %10.4f %11.4f %11.4f %13.4f %8.3f %6d%s\n",
                  r.name.c_str(), to_string(r.method), r.metrics.final_gap,
                  r.metrics.meet_error_left, r.metrics.meet_error_right, r.metrics.relative_rms,
                  none > 0 ? r.metrics.relative_rms / none : 0.0, r.iterations,
                  r.converged ? "" : " (cap)");
    out += line.data();
  }
  return out;
}

}  // namespace birp::offline
