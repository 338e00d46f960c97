// `birp fit` and `birp generate` (coordination in control) against the dense batch formulation
// of the same generation (tests/support/batch_tracking.hpp on the stacked two-arm system: the
// (T - 1) 2D square normal matrix of the paper's U, 2786 x 2786 at D = 7, T = 200, as the
// authors' code builds it). D = 7 instantiates libbirp and offline/ at the Panda's joint count.
#include <cmath>
#include <numbers>
#include <offline/fitted_model.hpp>
#include <offline/model_fitting.hpp>
#include <offline/motion_generation.hpp>
#include <offline/synthetic_demonstrations.hpp>
#include <vector>

#include <benchmark/benchmark.h>

#include "batch_tracking.hpp"

namespace birp::offline {
namespace {

// Three demonstrations of smooth D-dimensional motions (sums of sines with per-demonstration
// phases and amplitudes) that end together, T samples over 2 s.
template <int D>
DemonstrationSet smooth_demonstrations(int samples) {
  DemonstrationSet set;
  set.dimension = D;
  for (int i = 0; i < 3; ++i) {
    Demonstration demo;
    demo.id = i;
    for (int t = 0; t < samples; ++t)
      demo.time.push_back(2.0 * t / (samples - 1));
    for (std::size_t h = 0; h < 2; ++h) {
      Eigen::MatrixXd p(D, samples);
      for (int t = 0; t < samples; ++t) {
        const double s = static_cast<double>(t) / (samples - 1);
        for (int a = 0; a < D; ++a) {
          const double start = (h == 0 ? -1.0 : 1.0) * (1 + 0.1 * a) + 0.2 * i;
          p(a, t) = (1 - s) * start + 0.3 * std::sin(3 * s + a + i + static_cast<double>(h)) *
                                          std::sin(std::numbers::pi * s);
        }
      }
      demo.arm[h].position = p;
    }
    set.demos.push_back(std::move(demo));
  }
  return set;
}

template <int D>
struct Workload {
  DemonstrationSet demos;
  FrameLayout layout;
  FitOptions options;
  OfflineModel<D> model;
  OfflineTask<D> task;

  explicit Workload(int samples) : demos(smooth_demonstrations<D>(samples)) {
    layout = make_frame_layout("start,end", "start,end", "relative_start,relative_end",
                               Coordination::Control, kDefaultSigmaRepr, demos);
    options.samples = samples;
    FitReport report;
    if (!is_ok(fit_bimanual_model<D>(demos, layout, options, model, report))) std::abort();
    Task t = mean_task(demos, layout.objects);
    t.end[0] = t.end[1] = t.end[0] + Eigen::VectorXd::Constant(D, 0.1);
    task = to_task_parameters<D>(t);
  }
};

template <int D>
void Fit(benchmark::State& state) {
  const int samples = static_cast<int>(state.range(0));
  const Workload<D> w(samples);
  for (auto _ : state) {
    OfflineModel<D> model;
    FitReport report;
    benchmark::DoNotOptimize(fit_bimanual_model<D>(w.demos, w.layout, w.options, model, report));
  }
}

// What `birp fit bezier2d.npy --coordination M --samples 50` does in-process, on exactly the
// paper's 2-D demonstrations (3 per arm, 50 samples, K = 5): EM for the arms (and the
// relative-motion model with ctrl and all), encoding, and the robot's validation of the blob.
// The authors' Python EM takes about 0.14 s on the same data.
void FitPaper2D(benchmark::State& state, Coordination method) {
  const DemonstrationSet demos = bezier_demonstrations(2);
  const FrameLayout layout = make_frame_layout(
      "start,end", "start,end", "relative_start,relative_end", method, kDefaultSigmaRepr, demos);
  FitOptions options;
  options.samples = kBezierSamples;
  for (auto _ : state) {
    FittedModel<2> fitted;
    if (!is_ok(fit_validated_model<2>(demos, layout, options, fitted))) state.SkipWithError("fit");
    benchmark::DoNotOptimize(fitted.blob.data());
  }
}

// `birp paper`'s synergistic generation: both arms over start, end and relative frames, fitted
// on the paper's 2-D demonstrations, to its new meeting point (5, 5), Gauss-Seidel sweeps to the
// default tolerance with Anderson memory `acceleration` (0: the plain sweeps).
void GenerateSynergisticPaper2D(benchmark::State& state) {
  const DemonstrationSet demos = bezier_demonstrations(2);
  const FrameLayout layout =
      make_frame_layout("start,end", "start,end", "relative_start,relative_end",
                        Coordination::Representation, kDefaultSigmaRepr, demos);
  FitOptions fit;
  fit.samples = kBezierSamples;
  OfflineModel<2> model;
  FitReport report;
  if (!is_ok(fit_bimanual_model<2>(demos, layout, fit, model, report))) std::abort();
  Task task = mean_task(demos, layout.objects);
  const Eigen::Vector2d meet(5, 5);
  task.end = {meet, meet};
  const OfflineTask<2> bound = to_task_parameters<2>(task);
  GenerationOptions options;
  options.mode = GenerationMode::Synergistic;
  options.acceleration = static_cast<int>(state.range(0));
  MotionGenerator<2> generator;
  GeneratedMotion<2> motion;
  for (auto _ : state) {
    if (!is_ok(generator.generate(model, bound, options, {}, motion))) state.SkipWithError("gen");
  }
  state.counters["sweeps"] = motion.iterations;
}

// What `birp generate` does: bind the models to the task, the per-step products of experts, the
// Riccati recursions. Generations in `mode` with one MotionGenerator kept, as a caller generating
// many motions does. Leader-follower is given the leader's motion, so that it times one arm's pass.
template <int D>
void keep_generating(benchmark::State& state, GenerationMode mode) {
  const Workload<D> w(static_cast<int>(state.range(0)));
  MotionGenerator<D> generator;
  GeneratedMotion<D> motion;
  GenerationOptions options;
  std::vector<Vec<double, 2 * D>> leader;
  if (mode == GenerationMode::LeaderFollower) {
    options.mode = GenerationMode::Independent;
    if (!is_ok(generator.generate(w.model, w.task, options, {}, motion))) std::abort();
    leader = motion.states[index(options.leader)];
  }
  options.mode = mode;
  for (auto _ : state)
    benchmark::DoNotOptimize(generator.generate(w.model, w.task, options, leader, motion));
}

// Coordinated control: both arms in one stacked 4D-state Riccati problem.
template <int D>
void GenerateRiccati(benchmark::State& state) {
  keep_generating<D>(state, GenerationMode::Coordinated);
}

// One arm: the follower's 2D-state pass behind a given leader motion.
template <int D>
void GenerateFollower(benchmark::State& state) {
  keep_generating<D>(state, GenerationMode::LeaderFollower);
}

// Both arms independent, each its own 2D-state pass.
template <int D>
void GenerateIndependent(benchmark::State& state) {
  keep_generating<D>(state, GenerationMode::Independent);
}

// One `birp generate` (coordinated): storage allocated and faulted in each time.
template <int D>
void GenerateRiccatiOnce(benchmark::State& state) {
  const Workload<D> w(static_cast<int>(state.range(0)));
  GenerationOptions options;
  options.mode = GenerationMode::Coordinated;
  for (auto _ : state) {
    GeneratedMotion<D> motion;
    benchmark::DoNotOptimize(generate_motion<D>(w.model, w.task, options, {}, motion));
  }
}

// The same targets, then the dense batch solution of the stacked problem.
template <int D>
void GenerateDense(benchmark::State& state) {
  constexpr int N = 2 * D;
  const Workload<D> w(static_cast<int>(state.range(0)));
  LinearSystem<double, N, D> arm;
  (void)make_double_integrator<double, D>(w.model.timing.time_step, arm);
  const auto system = stack_systems(arm, arm);
  for (auto _ : state) {
    std::array<PhaseTargets<D>, 2> targets;
    PhaseTargets<D> relative;
    std::array<std::vector<Vec<double, N>>, 3> mean;
    for (std::size_t h = 0; h < 2; ++h) {
      const Arm a = h == 0 ? Arm::Left : Arm::Right;
      (void)targets[h].bind(w.model.of(a), w.task, a, w.model);
      (void)targets[h].means({}, mean[h]);
    }
    (void)relative.bind(w.model.relative, w.task, Arm::Left, w.model);
    (void)relative.means({}, mean[2]);
    testing::BatchTrackingProblem p;
    p.A = system.A;
    p.B = system.B;
    p.R = w.model.tracking.control_cost * Eigen::MatrixXd::Identity(2 * D, 2 * D);
    for (std::size_t t = 0; t < mean[0].size(); ++t) {
      Mat<double, 2 * N, 2 * N> q;
      Vec<double, 2 * N> info;
      const auto& ql = targets[0].precisions()[t];
      const auto& qr = targets[1].precisions()[t];
      const auto& qc = relative.precisions()[t];
      (void)coordinated_tracking_target<double, N>(
          ql, Vec<double, N>(ql * mean[0][t]), qr, Vec<double, N>(qr * mean[1][t]), qc,
          Vec<double, N>(qc * mean[2][t]), w.model.tracking.sigma_ctrl, q, info);
      p.Q.emplace_back(q);
      p.q.emplace_back(info);
    }
    p.x0 = Eigen::VectorXd::Zero(2 * N);
    p.x0.head(D) = w.task.start[0].origin.template head<D>();
    p.x0.segment(N, D) = w.task.start[1].origin.template head<D>();
    benchmark::DoNotOptimize(testing::solve_batch_tracking(p));
  }
  state.counters["dense_n"] = static_cast<double>((state.range(0) - 1) * 2 * D);
}

BENCHMARK_CAPTURE(FitPaper2D, none, Coordination::None)->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(FitPaper2D, repr, Coordination::Representation)->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(FitPaper2D, ctrl, Coordination::Control)->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(FitPaper2D, all, Coordination::All)->Unit(benchmark::kMillisecond);
BENCHMARK(GenerateSynergisticPaper2D)
    ->Arg(0)
    ->Arg(kDefaultGenerationAcceleration)
    ->Unit(benchmark::kMillisecond);
BENCHMARK_TEMPLATE(Fit, 3)->Arg(200)->Arg(1000)->Unit(benchmark::kMillisecond);
BENCHMARK_TEMPLATE(Fit, 7)->Arg(200)->Arg(1000)->Unit(benchmark::kMillisecond);
BENCHMARK_TEMPLATE(GenerateRiccati, 3)->Arg(200)->Arg(1000)->Unit(benchmark::kMillisecond);
BENCHMARK_TEMPLATE(GenerateRiccati, 7)->Arg(200)->Arg(1000)->Unit(benchmark::kMillisecond);
BENCHMARK_TEMPLATE(GenerateRiccatiOnce, 3)->Arg(200)->Arg(1000)->Unit(benchmark::kMillisecond);
BENCHMARK_TEMPLATE(GenerateRiccatiOnce, 7)->Arg(200)->Arg(1000)->Unit(benchmark::kMillisecond);
BENCHMARK_TEMPLATE(GenerateFollower, 7)->Arg(200)->Arg(1000)->Unit(benchmark::kMillisecond);
BENCHMARK_TEMPLATE(GenerateIndependent, 7)->Arg(200)->Arg(1000)->Unit(benchmark::kMillisecond);
BENCHMARK_TEMPLATE(GenerateDense, 3)->Arg(200)->Unit(benchmark::kMillisecond);
BENCHMARK_TEMPLATE(GenerateDense, 7)->Arg(200)->Unit(benchmark::kMillisecond)->Iterations(1);
// The dense normal matrix at T = 1000 is 5994^2 (D = 3, 0.3 GB, its lifted Su 0.6 GB) and
// 13986^2 (D = 7, 1.6 GB and 3.1 GB, and about 5.5e12 flops to form): D = 3 runs once; D = 7
// is left out on a shared 2-core machine (docs: the benchmark report).
BENCHMARK_TEMPLATE(GenerateDense, 3)->Arg(1000)->Unit(benchmark::kMillisecond)->Iterations(1);

}  // namespace
}  // namespace birp::offline
