#include <array>

#include <benchmark/benchmark.h>

#include <birp/product_of_experts.hpp>

#include "allocation_counter.hpp"
#include "random_problems.hpp"

namespace birp {
namespace {

// K components, each the product of P = 3 frame experts over the 2D-dimensional state: what a
// model evaluates at one phase. "Full" refactorises every component's precision (a frame
// rotated); "MeansOnly" reuses the cached factorisation (frames only translated).
template <int D, int K>
struct Workload {
  static constexpr int N = 2 * D;
  static constexpr int P = 3;
  std::array<std::array<Mat<double, N, N>, kSlots<P>>, kSlots<K>> precisions;
  std::array<std::array<Vec<double, N>, kSlots<P>>, kSlots<K>> means;
  std::array<double, kSlots<P>> weights{1.0, 1.0, 7.0};
  std::array<ProductOfExperts<double, N, P>, kSlots<K>> products;

  Workload() {
    testing::Rng rng(71);
    for (std::size_t k = 0; k < kSlots<K>; ++k) {
      for (std::size_t j = 0; j < kSlots<P>; ++j) {
        precisions[k][j] = testing::random_spd<double, N>(rng, 0.1, 10.0);
        means[k][j] = testing::random_matrix<double, N, 1>(rng);
      }
    }
  }
};

template <int D, int K>
void ProductOfExpertsFull(benchmark::State& state) {
  Workload<D, K> w;
  Vec<double, 2 * D> mean;
  const testing::AllocationScope allocations;
  for (auto _ : state) {
    for (std::size_t k = 0; k < kSlots<K>; ++k) {
      benchmark::DoNotOptimize(w.products[k].set_precisions(w.precisions[k], w.weights));
      benchmark::DoNotOptimize(w.products[k].mean(w.means[k], mean));
    }
    benchmark::ClobberMemory();
  }
  state.counters["allocs"] = static_cast<double>(allocations.allocations());
}

template <int D, int K>
void ProductOfExpertsMeansOnly(benchmark::State& state) {
  Workload<D, K> w;
  for (std::size_t k = 0; k < kSlots<K>; ++k) {
    if (!is_ok(w.products[k].set_precisions(w.precisions[k], w.weights)))
      state.SkipWithError("bad");
  }
  Vec<double, 2 * D> mean;
  const testing::AllocationScope allocations;
  for (auto _ : state) {
    for (std::size_t k = 0; k < kSlots<K>; ++k)
      benchmark::DoNotOptimize(w.products[k].mean(w.means[k], mean));
    benchmark::ClobberMemory();
  }
  state.counters["allocs"] = static_cast<double>(allocations.allocations());
}

BENCHMARK_TEMPLATE(ProductOfExpertsFull, 3, 6);
BENCHMARK_TEMPLATE(ProductOfExpertsFull, 3, 8);
BENCHMARK_TEMPLATE(ProductOfExpertsFull, 6, 6);
BENCHMARK_TEMPLATE(ProductOfExpertsFull, 6, 8);
BENCHMARK_TEMPLATE(ProductOfExpertsMeansOnly, 3, 6);
BENCHMARK_TEMPLATE(ProductOfExpertsMeansOnly, 3, 8);
BENCHMARK_TEMPLATE(ProductOfExpertsMeansOnly, 6, 6);
BENCHMARK_TEMPLATE(ProductOfExpertsMeansOnly, 6, 8);

}  // namespace
}  // namespace birp
