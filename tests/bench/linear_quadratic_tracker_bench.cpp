#include <vector>

#include <benchmark/benchmark.h>

#include <birp/linear_quadratic_tracker.hpp>

#include "allocation_counter.hpp"
#include "random_problems.hpp"

namespace birp {
namespace {

constexpr int kMaxHorizon = 200;

// A D-axis double integrator (state 2D) over a horizon given as the benchmark argument.
// D = 3 is one arm (state 6), D = 6 the coordinated pair of arms (state 12).
template <int D>
struct TrackingWorkload {
  static constexpr int Nx = 2 * D;
  LinearSystem<double, Nx, D> system;
  Mat<double, D, D> R = 1e-2 * Mat<double, D, D>::Identity();
  std::vector<Mat<double, Nx, Nx>> Q;
  std::vector<Vec<double, Nx>> q;
  FixedHorizonTracker<double, Nx, D, kMaxHorizon> tracker;

  explicit TrackingWorkload(std::size_t horizon) {
    testing::Rng rng(72);
    (void)make_double_integrator<double, D>(0.01, system);
    for (std::size_t t = 0; t < horizon; ++t) {
      Q.push_back(testing::random_spd<double, Nx>(rng, 0.1, 100.0));
      q.push_back(testing::random_matrix<double, Nx, 1>(rng));
    }
  }
};

// Quadratic and linear parts: what a cycle costs when a frame rotated.
template <int D>
void RiccatiFullPass(benchmark::State& state) {
  TrackingWorkload<D> w(static_cast<std::size_t>(state.range(0)));
  const testing::AllocationScope allocations;
  for (auto _ : state) {
    benchmark::DoNotOptimize(w.tracker.factorize(w.system, w.R, w.Q));
    benchmark::DoNotOptimize(w.tracker.update_targets(w.q));
    benchmark::ClobberMemory();
  }
  state.counters["allocs"] = static_cast<double>(allocations.allocations());
}

// Linear part only (cached quadratic part): what a cycle costs while only targets move.
template <int D>
void RiccatiLinearTermsOnly(benchmark::State& state) {
  TrackingWorkload<D> w(static_cast<std::size_t>(state.range(0)));
  if (!is_ok(w.tracker.factorize(w.system, w.R, w.Q))) state.SkipWithError("factorize failed");
  const testing::AllocationScope allocations;
  for (auto _ : state) {
    benchmark::DoNotOptimize(w.tracker.update_targets(w.q));
    benchmark::ClobberMemory();
  }
  state.counters["allocs"] = static_cast<double>(allocations.allocations());
}

BENCHMARK_TEMPLATE(RiccatiFullPass, 3)->Arg(50)->Arg(100)->Arg(200);
BENCHMARK_TEMPLATE(RiccatiFullPass, 6)->Arg(50)->Arg(100)->Arg(200);
BENCHMARK_TEMPLATE(RiccatiLinearTermsOnly, 3)->Arg(50)->Arg(100)->Arg(200);
BENCHMARK_TEMPLATE(RiccatiLinearTermsOnly, 6)->Arg(50)->Arg(100)->Arg(200);

}  // namespace
}  // namespace birp
