#include <algorithm>
#include <array>
#include <type_traits>

#include <Eigen/Cholesky>

#include <birp/linear_quadratic_tracker.hpp>

#include "checks.hpp"
#include "random_problems.hpp"

namespace birp::mcu {
namespace {

constexpr int D = 3;  // one arm's position axes
constexpr int Nx = 2 * D;
constexpr int Nu = D;
constexpr int kBatchStates = 10;  // small enough for the dense oracle: 27 unknowns
constexpr int kBatchUnknowns = (kBatchStates - 1) * Nu;
constexpr int kHorizon = 100;  // the CURI default configuration's horizon

template <int T>
struct Problem {
  LinearSystem<double, Nx, Nu> system;
  Mat<double, Nu, Nu> R = Mat<double, Nu, Nu>::Identity();
  std::array<Mat<double, Nx, Nx>, kSlots<T>> Q;
  std::array<Vec<double, Nx>, kSlots<T>> q;  // information targets Q_t r_t
  Vec<double, Nx> x0 = Vec<double, Nx>::Zero();
};

template <int T>
void make_problem(testing::Rng& rng, Problem<T>& p) {
  (void)make_double_integrator<double, D>(0.05, p.system);
  p.R = testing::random_spd<double, Nu>(rng, 0.05, 0.5);
  for (std::size_t t = 0; t < kSlots<T>; ++t) {
    p.Q[t] = testing::random_spd<double, Nx>(rng, 0.1, 10.0);
    p.q[t] = p.Q[t] * testing::random_matrix<double, Nx, 1>(rng);
  }
  p.x0 = testing::random_matrix<double, Nx, 1>(rng);
}

template <int T>
void retarget(testing::Rng& rng, Problem<T>& p) {
  for (std::size_t t = 0; t < kSlots<T>; ++t)
    p.q[t] = p.Q[t] * testing::random_matrix<double, Nx, 1>(rng);
}

// libbirp's answer in S: the tracker, factorised once and then given the targets.
template <typename S, int T>
struct Riccati {
  FixedHorizonTracker<S, Nx, Nu, T> tracker;
  std::array<Vec<S, Nx>, kSlots<T>> states;
  std::array<Vec<S, Nu>, kSlots<T - 1>> controls;

  [[nodiscard]] Status factorize(const Problem<T>& p) {
    std::array<Mat<S, Nx, Nx>, kSlots<T>> Q;
    for (std::size_t t = 0; t < kSlots<T>; ++t)
      Q[t] = p.Q[t].template cast<S>();
    const LinearSystem<S, Nx, Nu> system{p.system.A.template cast<S>(),
                                         p.system.B.template cast<S>()};
    return tracker.factorize(system, p.R.template cast<S>(), Q);
  }
  [[nodiscard]] Status solve(const Problem<T>& p) {
    std::array<Vec<S, Nx>, kSlots<T>> q;
    for (std::size_t t = 0; t < kSlots<T>; ++t)
      q[t] = p.q[t].template cast<S>();
    if (const Status s = tracker.update_targets(q); !is_ok(s)) return s;
    return tracker.roll_out(p.x0.template cast<S>(), states, controls);
  }
};

// The dense ("batch") solution, built on the target in double by another route than the
// recursion: the stacked controls u enter every state linearly, x_t = A^t x0 + S_t u, with the
// response S_t grown step by step (S_{t+1} = A S_t, plus B in control block t); the cost is a
// quadratic in u whose normal equations Eigen's LDLT solves.
void solve_batch(const Problem<kBatchStates>& p,
                 std::array<Vec<double, Nu>, kSlots<kBatchStates - 1>>& u) {
  using Unknowns = Vec<double, kBatchUnknowns>;
  Mat<double, kBatchUnknowns, kBatchUnknowns> normal =
      Mat<double, kBatchUnknowns, kBatchUnknowns>::Zero();
  Unknowns rhs = Unknowns::Zero();
  Mat<double, Nx, kBatchUnknowns> response = Mat<double, Nx, kBatchUnknowns>::Zero();
  Vec<double, Nx> free = p.x0;
  for (int t = 0; t < kBatchStates; ++t) {
    const auto i = static_cast<std::size_t>(t);
    normal += response.transpose() * p.Q[i] * response;
    rhs += response.transpose() * (p.q[i] - p.Q[i] * free);
    if (t + 1 == kBatchStates) break;
    response = (p.system.A * response).eval();
    response.block<Nx, Nu>(0, t * Nu) += p.system.B;
    free = (p.system.A * free).eval();
    normal.block<Nu, Nu>(t * Nu, t * Nu) += p.R;
  }
  const Unknowns stacked = normal.ldlt().solve(rhs);
  for (std::size_t s = 0; s < u.size(); ++s)
    u[s] = stacked.segment<Nu>(static_cast<int>(s) * Nu);
}

// Workspaces in static storage, as on a microcontroller (the N = 100 ones are tens of KiB).
Problem<kBatchStates> g_batch_problem;
Problem<kHorizon> g_full_problem;
template <typename S>
Riccati<S, kBatchStates> g_batch_riccati;
template <typename S>
Riccati<S, kHorizon> g_full_riccati;

template <typename S>
[[nodiscard]] double tolerance() {
  return std::is_same_v<S, float> ? 1e-4 : 1e-10;
}

// A new random problem, solved by libbirp; false (and reported) when a call fails.
template <typename S, int T>
[[nodiscard]] bool solve_new_problem(Checker& checker, testing::Rng& rng, Problem<T>& p,
                                     Riccati<S, T>& riccati) {
  make_problem(rng, p);
  return checker.status("factorize", riccati.factorize(p), Status::Ok) &&
         checker.status("targets and roll-out", riccati.solve(p), Status::Ok);
}

template <typename S>
void check_against_batch(Checker& checker, testing::Rng& rng) {
  auto& p = g_batch_problem;
  auto& riccati = g_batch_riccati<S>;
  if (!solve_new_problem(checker, rng, p, riccati)) return;
  std::array<Vec<double, Nu>, kSlots<kBatchStates - 1>> u;
  solve_batch(p, u);
  double difference = 0.0;
  double scale = 0.0;
  for (std::size_t s = 0; s < u.size(); ++s) {
    difference = std::max(
        difference, (riccati.controls[s].template cast<double>() - u[s]).cwiseAbs().maxCoeff());
    scale = std::max(scale, u[s].cwiseAbs().maxCoeff());
  }
  checker.at_most("10 states: controls versus the dense solution", difference / scale,
                  tolerance<S>());
}

// At the full horizon the dense oracle would not fit a microcontroller; optimality is checked
// instead: the cost's gradient in every control, by the adjoint recursion
//   lambda_{T-1} = Q x_{T-1} - q_{T-1},  lambda_t = Q_t x_t - q_t + A^T lambda_{t+1},
//   dJ/du_t / 2 = R u_t + B^T lambda_{t+1},
// vanishes at the optimum (relative to the size of its two terms).
template <typename S>
[[nodiscard]] double stationarity(const Problem<kHorizon>& p, const Riccati<S, kHorizon>& r) {
  const auto& A = p.system.A;
  const auto& B = p.system.B;
  Vec<double, Nx> lambda = p.Q.back() * r.states.back().template cast<double>() - p.q.back();
  double gradient = 0.0;
  double scale = 0.0;
  for (std::size_t t = kHorizon - 1; t-- > 0;) {
    const Vec<double, Nu> control_term = p.R * r.controls[t].template cast<double>();
    const Vec<double, Nu> state_term = B.transpose() * lambda;
    gradient = std::max(gradient, (control_term + state_term).cwiseAbs().maxCoeff());
    scale = std::max({scale, control_term.cwiseAbs().maxCoeff(), state_term.cwiseAbs().maxCoeff()});
    lambda =
        (p.Q[t] * r.states[t].template cast<double>() - p.q[t] + A.transpose() * lambda).eval();
  }
  return gradient / scale;
}

template <typename S>
void check_full_horizon(Checker& checker, testing::Rng& rng) {
  auto& p = g_full_problem;
  auto& riccati = g_full_riccati<S>;
  if (!solve_new_problem(checker, rng, p, riccati)) return;
  checker.at_most("N = 100: gradient of the cost", stationarity(p, riccati), tolerance<S>());
  // New targets with the cached quadratic part (the runtime's linear pass).
  retarget(rng, p);
  if (!checker.status("N = 100: new targets only", riccati.solve(p), Status::Ok)) return;
  checker.at_most("N = 100: gradient after new targets", stationarity(p, riccati), tolerance<S>());
}

}  // namespace

template <typename S>
void check_tracking(Checker& checker) {
  testing::Rng rng(102);
  for (int trial = 0; trial < 3; ++trial)
    check_against_batch<S>(checker, rng);
  check_full_horizon<S>(checker, rng);
}

template void check_tracking<float>(Checker&);
template void check_tracking<double>(Checker&);

}  // namespace birp::mcu
