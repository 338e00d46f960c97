#include <array>

#include <benchmark/benchmark.h>

#include <birp/pose_product_of_experts.hpp>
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

// The same on the pose manifold (12-D tangent: position, orientation and both velocities),
// the frames' orientations up to 30 degrees apart: every evaluation iterates, nothing is cached.
// The "iterations" counter is the mean number of Gauss-Newton updates per product.
// "Warm" starts each product at the one of the previous cycle, the scene since moved by 1 mm and
// 0.5 degrees (a hand at 1 m/s and 0.5 rad/s, cycle 1 ms); "Cold" starts at an expert's mean.
enum Start : bool { Cold, Warm };

template <int K, Start start>
void PoseProductOfExperts(benchmark::State& state) {
  constexpr int P = 3;
  testing::Rng rng(72);
  std::array<std::array<PoseExpert<double>, kSlots<P>>, kSlots<K>> experts;
  std::array<PoseState<double>, kSlots<K>> previous;
  const PoseState<double> nudge{Vec<double, 3>(1e-3, 0, 0),
                                quaternion_exp<double>(Vec<double, 3>(0, 0, 0.0087))};
  for (std::size_t k = 0; k < kSlots<K>; ++k) {
    const Quaternion<double> centre = testing::random_quaternion<double>(rng);
    std::array<PoseExpert<double>, kSlots<P>> before;
    for (std::size_t j = 0; j < kSlots<P>; ++j) {
      auto& e = experts[k][j];
      e.mean = {testing::random_matrix<double, 3, 1>(rng),
                exp_at<double>(centre, testing::random_rotation_vector<double>(rng, 0.26)),
                testing::random_matrix<double, 3, 1>(rng),
                testing::random_matrix<double, 3, 1>(rng)};
      e.precision = testing::random_spd<double, kPoseTangent>(rng, 0.1, 10.0);
      before[j] = {pose_to_world(nudge, e.mean), pose_tangent_to_world(nudge, e.precision),
                   e.weight};
    }
    PoseGaussian<double> product;
    if (!is_ok(multiply_pose_experts<double, P>(before, {}, product))) state.SkipWithError("bad");
    previous[k] = product.mean;
  }
  PoseGaussian<double> product;
  double updates = 0;
  double products = 0;
  const testing::AllocationScope allocations;
  for (auto _ : state) {
    for (std::size_t k = 0; k < kSlots<K>; ++k) {
      int iterations = 0;
      const Status status =
          start == Warm ? multiply_pose_experts_from<double, P>(experts[k], previous[k], {},
                                                                product, &iterations)
                        : multiply_pose_experts<double, P>(experts[k], {}, product, &iterations);
      if (!is_ok(status)) state.SkipWithError("product failed");
      updates += iterations;
      products += 1;
    }
    benchmark::ClobberMemory();
  }
  state.counters["allocs"] = static_cast<double>(allocations.allocations());
  state.counters["iterations"] = products > 0 ? updates / products : 0.0;
}

BENCHMARK_TEMPLATE(PoseProductOfExperts, 6, Cold);
BENCHMARK_TEMPLATE(PoseProductOfExperts, 8, Cold);
BENCHMARK_TEMPLATE(PoseProductOfExperts, 6, Warm);
BENCHMARK_TEMPLATE(PoseProductOfExperts, 8, Warm);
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
