#include <array>
#include <vector>

#include <gtest/gtest.h>

#include <birp/linear_quadratic_tracker.hpp>

#include "../../support/batch_tracking.hpp"
#include "../../support/random_problems.hpp"

namespace birp {
namespace {

using testing::Rng;

template <int D>
struct Axes {
  static constexpr int kD = D;
};

// One seeded random problem in the space the method uses: a D-axis double integrator, random
// SPD precisions per step, R = r I or a random SPD R, a random time step.
template <int D>
struct RandomProblem {
  static constexpr int Nx = 2 * D;
  double dt = 0.01;
  LinearSystem<double, Nx, D> system;
  Mat<double, D, D> R;
  std::vector<Mat<double, Nx, Nx>> Q;
  std::vector<Vec<double, Nx>> q;
  Vec<double, Nx> x0;

  RandomProblem(Rng& rng, std::size_t horizon) {
    constexpr std::array<double, 4> kTimeSteps{0.002, 0.01, 0.04, 0.1};
    constexpr std::array<double, 3> kControlCosts{1e-3, 1e-1, 1.0};
    dt = kTimeSteps[testing::random_index(rng, kTimeSteps.size())];
    EXPECT_EQ((make_double_integrator<double, D>(dt, system)), Status::Ok);
    if (rng() % 2 == 0) {
      R = kControlCosts[testing::random_index(rng, kControlCosts.size())] *
          Mat<double, D, D>::Identity();
    } else {
      R = testing::random_spd<double, D>(rng, 1e-3, 1.0);
    }
    for (std::size_t t = 0; t < horizon; ++t) {
      Q.push_back(testing::random_spd<double, Nx>(rng, 1e-2, 1e2));
      const Vec<double, Nx> reference = testing::random_matrix<double, Nx, 1>(rng);
      q.push_back(Q.back() * reference);
    }
    x0 = testing::random_matrix<double, Nx, 1>(rng);
  }

  [[nodiscard]] testing::BatchTrackingProblem batch() const {
    testing::BatchTrackingProblem p{system.A, system.B, R, {}, {}, x0};
    for (const auto& m : Q)
      p.Q.emplace_back(m);
    for (const auto& v : q)
      p.q.emplace_back(v);
    return p;
  }
};

template <typename S, int D>
struct RiccatiSolution {
  std::vector<Vec<S, 2 * D>> states;
  std::vector<Vec<S, D>> controls;
};

// The tracker's solution in scalar S, on the problem's double integrator (its blocks applied as
// such) or, with dense, on the same A and B as dense matrices.
template <typename S, int D>
RiccatiSolution<S, D> solve_riccati(const RandomProblem<D>& p, bool dense = false) {
  constexpr int Nx = 2 * D;
  LinearSystem<S, Nx, D> system;
  EXPECT_EQ((make_double_integrator<S, D>(static_cast<S>(p.dt), system)), Status::Ok);
  if (dense) system.integrator_axes = 0;
  std::vector<Mat<S, Nx, Nx>> Q;
  std::vector<Vec<S, Nx>> q;
  for (const auto& m : p.Q)
    Q.push_back(m.template cast<S>());
  for (const auto& v : p.q)
    q.push_back(v.template cast<S>());
  std::vector<TrackerStep<S, Nx, D>> steps(Q.size() - 1);
  EXPECT_EQ((factorize_tracking<S, Nx, D>(system, p.R.template cast<S>(), Q, steps)), Status::Ok);
  EXPECT_EQ((update_targets<S, Nx, D>(system, q, steps)), Status::Ok);
  RiccatiSolution<S, D> out;
  out.states.resize(Q.size());
  out.controls.resize(Q.size() - 1);
  EXPECT_EQ((roll_out<S, Nx, D>(system, p.x0.template cast<S>(), steps, out.states, out.controls)),
            Status::Ok);
  return out;
}

// Largest difference relative to the solution's scale, over states and controls.
template <typename S, int D>
double relative_difference(const RiccatiSolution<S, D>& riccati,
                           const testing::BatchTrackingSolution& batch) {
  double scale = 1.0;
  double difference = 0.0;
  for (std::size_t t = 0; t < batch.states.size(); ++t) {
    scale = std::max(scale, batch.states[t].cwiseAbs().maxCoeff());
    difference = std::max(
        difference,
        (riccati.states[t].template cast<double>() - batch.states[t]).cwiseAbs().maxCoeff());
  }
  for (std::size_t t = 0; t < batch.controls.size(); ++t) {
    scale = std::max(scale, batch.controls[t].cwiseAbs().maxCoeff());
    difference = std::max(
        difference,
        (riccati.controls[t].template cast<double>() - batch.controls[t]).cwiseAbs().maxCoeff());
  }
  return difference / scale;
}

// Horizons from 2 to 200, denser at the short end, always including both ends.
std::size_t horizon_for(int index, Rng& rng) {
  if (index == 0) return 2;
  if (index == 1) return 200;
  const double u = std::uniform_real_distribution<double>(std::log(2.0), std::log(200.0))(rng);
  return static_cast<std::size_t>(std::lround(std::exp(u)));
}

template <typename A>
class RiccatiVersusBatch : public ::testing::Test {};
using AxisCounts = ::testing::Types<Axes<1>, Axes<2>, Axes<3>>;
TYPED_TEST_SUITE(RiccatiVersusBatch, AxisCounts);

constexpr int kProblemsPerDimension = 40;

// Double precision: the recursion and the dense solve agree to within the dense solve's own
// round-off, eps times the condition number of its normal matrix (a forward error bound).
TYPED_TEST(RiccatiVersusBatch, DoubleAgreesToRoundOff) {
  constexpr int D = TypeParam::kD;
  Rng rng(20260 + D);
  double worst_ratio = 0.0;
  for (int i = 0; i < kProblemsPerDimension; ++i) {
    const std::size_t horizon = horizon_for(i, rng);
    const RandomProblem<D> problem(rng, horizon);
    const auto batch = testing::solve_batch_tracking(problem.batch(), true);
    const auto riccati = solve_riccati<double, D>(problem);
    const double condition = batch.condition;
    const double bound = 1e2 * std::numeric_limits<double>::epsilon() * std::max(condition, 1.0);
    const double difference = relative_difference<double, D>(riccati, batch);
    EXPECT_LE(difference, bound) << "problem " << i << " horizon " << horizon << " dt "
                                 << problem.dt << " condition " << condition;
    worst_ratio = std::max(worst_ratio, difference / bound);
  }
  ::testing::Test::RecordProperty("worst_difference_over_bound", std::to_string(worst_ratio));
}

// Single precision against the double oracle: the recursion's error grows with the horizon
// like float round-off accumulated over T steps, so the bound is eps_float * cond, with cond
// capped to keep the problems in the range a float controller would be used for.
TYPED_TEST(RiccatiVersusBatch, FloatAgreesWithinSinglePrecision) {
  constexpr int D = TypeParam::kD;
  Rng rng(31337 + D);
  for (int i = 0; i < kProblemsPerDimension / 2; ++i) {
    const std::size_t horizon = horizon_for(i, rng);
    const RandomProblem<D> problem(rng, horizon);
    const auto batch = testing::solve_batch_tracking(problem.batch(), true);
    const auto riccati = solve_riccati<float, D>(problem);
    const double condition = batch.condition;
    const double bound =
        1e2 * static_cast<double>(std::numeric_limits<float>::epsilon()) * std::max(condition, 1.0);
    EXPECT_LE((relative_difference<float, D>(riccati, batch)), bound)
        << "problem " << i << " horizon " << horizon << " dt " << problem.dt;
  }
}

// New targets through the cached quadratic part give the same answer as a fresh factorisation.
TEST(LinearQuadraticTracker, LinearTermsOnlyMatchFullPass) {
  Rng rng(7);
  const RandomProblem<3> problem(rng, 60);
  std::vector<TrackerStep<double, 6, 3>> cached(problem.Q.size() - 1);
  ASSERT_EQ((factorize_tracking<double, 6, 3>(problem.system, problem.R, problem.Q, cached)),
            Status::Ok);
  for (int trial = 0; trial < 5; ++trial) {
    RandomProblem<3> retargeted = problem;
    for (auto& v : retargeted.q)
      v = testing::random_matrix<double, 6, 1>(rng, 3.0);
    ASSERT_EQ((update_targets<double, 6, 3>(problem.system, retargeted.q, cached)), Status::Ok);
    std::vector<Vec<double, 6>> states(problem.Q.size());
    ASSERT_EQ((roll_out<double, 6, 3>(problem.system, problem.x0, cached, states, {})), Status::Ok);
    const auto fresh = solve_riccati<double, 3>(retargeted);
    for (std::size_t t = 0; t < states.size(); ++t) {
      EXPECT_LT((states[t] - fresh.states[t]).cwiseAbs().maxCoeff(), 1e-12);
    }
  }
}

// The double integrator's blocks applied as such and as dense matrices are the same
// arithmetic up to the order of the sums: the solutions agree to round-off.
TYPED_TEST(RiccatiVersusBatch, IntegratorBlocksAgreeWithDenseProducts) {
  constexpr int D = TypeParam::kD;
  Rng rng(4242 + D);
  for (int i = 0; i < 10; ++i) {
    const RandomProblem<D> problem(rng, horizon_for(i, rng));
    const auto blocks = solve_riccati<double, D>(problem);
    const auto dense = solve_riccati<double, D>(problem, true);
    double scale = 1.0;
    double difference = 0.0;
    for (std::size_t t = 0; t < blocks.states.size(); ++t) {
      scale = std::max(scale, dense.states[t].cwiseAbs().maxCoeff());
      difference = std::max(difference, (blocks.states[t] - dense.states[t]).cwiseAbs().maxCoeff());
    }
    EXPECT_LE(difference, 1e-9 * scale) << "problem " << i << " dt " << problem.dt;
  }
}

TEST(DoubleIntegrator, BlocksDescribeTheMatricesUntilEdited) {
  LinearSystem<double, 6, 3> arm;
  ASSERT_EQ((make_double_integrator<double, 3>(0.04, arm)), Status::Ok);
  EXPECT_TRUE(matches_integrators(arm));
  const auto stacked = stack_systems(arm, arm);
  EXPECT_EQ(stacked.integrator_axes, 3);
  EXPECT_TRUE(matches_integrators(stacked));
  const Mat<double, 12, 5> x = Mat<double, 12, 5>::Random();
  EXPECT_LT((transition_transpose_times(stacked, x) - stacked.A.transpose() * x).norm(), 1e-15);
  EXPECT_LT((input_transpose_times(stacked, x) - stacked.B.transpose() * x).norm(), 1e-15);
  const auto four = stack_systems(stacked, stacked);  // four integrators: an axis at a time
  EXPECT_EQ(four.integrator_axes, 3);
  EXPECT_TRUE(matches_integrators(four));
  const Mat<double, 24, 2> y = Mat<double, 24, 2>::Random();
  EXPECT_LT((transition_transpose_times(four, y) - four.A.transpose() * y).norm(), 1e-15);
  EXPECT_LT((input_transpose_times(four, y) - four.B.transpose() * y).norm(), 1e-15);
  LinearSystem<double, 6, 3> other;
  ASSERT_EQ((make_double_integrator<double, 3>(0.01, other)), Status::Ok);
  EXPECT_EQ(stack_systems(arm, other).integrator_axes, 0);  // different steps: dense
  arm.A(0, 1) = 0.5;
  EXPECT_FALSE(matches_integrators(arm));
}

TEST(LinearQuadraticTracker, FixedHorizonTrackerMatchesSpanForm) {
  Rng rng(11);
  const RandomProblem<2> problem(rng, 25);
  FixedHorizonTracker<double, 4, 2, 32> tracker;
  ASSERT_EQ(tracker.factorize(problem.system, problem.R, problem.Q), Status::Ok);
  ASSERT_EQ(tracker.update_targets(problem.q), Status::Ok);
  std::vector<Vec<double, 4>> states(problem.Q.size());
  ASSERT_EQ(tracker.roll_out(problem.x0, states), Status::Ok);
  const auto reference = solve_riccati<double, 2>(problem);
  EXPECT_LT((tracker.first_control(problem.x0) - reference.controls[0]).norm(), 1e-12);
  EXPECT_LT((states.back() - reference.states.back()).norm(), 1e-12);
}

TEST(LinearQuadraticTracker, FixedHorizonTrackerRefusesLongerHorizons) {
  Rng rng(12);
  const RandomProblem<1> problem(rng, 10);
  FixedHorizonTracker<double, 2, 1, 8> tracker;
  EXPECT_EQ(tracker.factorize(problem.system, problem.R, problem.Q), Status::CapacityExceeded);
  EXPECT_EQ(tracker.update_targets(problem.q), Status::InvalidArgument);
}

// A stationary target is reached and held. Position weight 1e3 and velocity weight 1 give a
// closed-loop time constant of about sqrt(1 / 1e3) = 0.03 s, so 3 s is a hundred of them.
TEST(LinearQuadraticTracker, ConvergesToAStationaryTarget) {
  LinearSystem<double, 6, 3> system;
  ASSERT_EQ((make_double_integrator<double, 3>(0.01, system)), Status::Ok);
  const Vec<double, 6> target = (Vec<double, 6>() << 0.3, -0.2, 0.5, 0, 0, 0).finished();
  const Mat<double, 6, 6> precision =
      (Vec<double, 6>() << 1e3, 1e3, 1e3, 1, 1, 1).finished().asDiagonal();
  const std::vector<Mat<double, 6, 6>> Q(300, precision);
  const std::vector<Vec<double, 6>> q(300, precision * target);
  std::vector<TrackerStep<double, 6, 3>> steps(299);
  ASSERT_EQ(
      (factorize_tracking<double, 6, 3>(system, 1e-3 * Mat<double, 3, 3>::Identity(), Q, steps)),
      Status::Ok);
  ASSERT_EQ((update_targets<double, 6, 3>(system, q, steps)), Status::Ok);
  std::vector<Vec<double, 6>> states(300);
  ASSERT_EQ((roll_out<double, 6, 3>(system, Vec<double, 6>::Zero(), steps, states, {})),
            Status::Ok);
  EXPECT_LT((states.back() - target).norm(), 1e-6);
}

TEST(DoubleIntegrator, MatchesConstantAccelerationMotion) {
  LinearSystem<double, 4, 2> system;
  ASSERT_EQ((make_double_integrator<double, 2>(0.25, system)), Status::Ok);
  const Vec<double, 4> x0 = (Vec<double, 4>() << 1, 2, -0.5, 0.25).finished();
  const Vec<double, 2> a(0.8, -1.2);
  const Vec<double, 4> next = system.A * x0 + system.B * a;
  const double dt = 0.25;
  EXPECT_NEAR(next[0], 1 - 0.5 * dt + 0.5 * 0.8 * dt * dt, 1e-15);
  EXPECT_NEAR(next[1], 2 + 0.25 * dt - 0.5 * 1.2 * dt * dt, 1e-15);
  EXPECT_NEAR(next[2], -0.5 + 0.8 * dt, 1e-15);
  EXPECT_NEAR(next[3], 0.25 - 1.2 * dt, 1e-15);
}

TEST(DoubleIntegrator, StacksTwoArmsBlockDiagonally) {
  LinearSystem<double, 6, 3> arm;
  ASSERT_EQ((make_double_integrator<double, 3>(0.1, arm)), Status::Ok);
  const auto both = stack_systems(arm, arm);
  EXPECT_EQ((both.A.topLeftCorner<6, 6>()), arm.A);
  EXPECT_EQ((both.A.bottomRightCorner<6, 6>()), arm.A);
  EXPECT_TRUE((both.A.topRightCorner<6, 6>().isZero()));
  EXPECT_EQ((both.B.bottomRightCorner<6, 3>()), arm.B);
  EXPECT_TRUE((both.B.topRightCorner<6, 3>().isZero()));
}

}  // namespace
}  // namespace birp

namespace birp {
namespace {

// Bad input gives a status and leaves no NaN behind.
TEST(LinearQuadraticTrackerBadInput, ZeroNegativeAndNonFiniteTimeSteps) {
  LinearSystem<double, 4, 2> system;
  EXPECT_EQ((make_double_integrator<double, 2>(0.0, system)), Status::InvalidArgument);
  EXPECT_EQ((make_double_integrator<double, 2>(-0.01, system)), Status::InvalidArgument);
  EXPECT_EQ((make_double_integrator<double, 2>(std::numeric_limits<double>::quiet_NaN(), system)),
            Status::NonFinite);
  EXPECT_TRUE(system.A.allFinite());
}

TEST(LinearQuadraticTrackerBadInput, BadPrecisionsTargetsAndStates) {
  testing::Rng rng(13);
  const RandomProblem<2> problem(rng, 12);
  std::vector<TrackerStep<double, 4, 2>> steps(11);
  auto Q = problem.Q;
  Q[5](1, 1) = -10.0;  // indefinite
  EXPECT_EQ((factorize_tracking<double, 4, 2>(problem.system, problem.R, Q, steps)),
            Status::NotPositiveDefinite);
  Q = problem.Q;
  Q[3](0, 2) += 1.0;  // asymmetric
  EXPECT_EQ((factorize_tracking<double, 4, 2>(problem.system, problem.R, Q, steps)),
            Status::NotPositiveDefinite);
  Q = problem.Q;
  Q[0](0, 0) = std::numeric_limits<double>::infinity();
  EXPECT_EQ((factorize_tracking<double, 4, 2>(problem.system, problem.R, Q, steps)),
            Status::NonFinite);
  EXPECT_EQ((factorize_tracking<double, 4, 2>(problem.system, Mat<double, 2, 2>::Zero(), problem.Q,
                                              steps)),
            Status::NotPositiveDefinite);
  Mat<double, 2, 2> asymmetric_r = problem.R;
  asymmetric_r(0, 1) += 0.5;  // H is inverted whole: both triangles count
  EXPECT_EQ((factorize_tracking<double, 4, 2>(problem.system, asymmetric_r, problem.Q, steps)),
            Status::NotPositiveDefinite);
  EXPECT_EQ((factorize_tracking<double, 4, 2>(problem.system, problem.R,
                                              std::span(problem.Q).first(5), steps)),
            Status::InvalidArgument);
  // A singular (PSD) precision is fine: velocity untracked at some steps.
  Q = problem.Q;
  Q[4].bottomRightCorner<2, 2>().setZero();
  Q[4].topRightCorner<2, 2>().setZero();
  Q[4].bottomLeftCorner<2, 2>().setZero();
  ASSERT_EQ((factorize_tracking<double, 4, 2>(problem.system, problem.R, Q, steps)), Status::Ok);
  auto q = problem.q;
  q[7][0] = std::numeric_limits<double>::quiet_NaN();
  EXPECT_EQ((update_targets<double, 4, 2>(problem.system, q, steps)), Status::NonFinite);
  ASSERT_EQ((update_targets<double, 4, 2>(problem.system, problem.q, steps)), Status::Ok);
  std::vector<Vec<double, 4>> states(12);
  Vec<double, 4> x0 = problem.x0;
  x0[1] = std::numeric_limits<double>::infinity();
  EXPECT_EQ((roll_out<double, 4, 2>(problem.system, x0, steps, states, {})), Status::NonFinite);
  ASSERT_EQ((roll_out<double, 4, 2>(problem.system, problem.x0, steps, states, {})), Status::Ok);
  for (const auto& s : states)
    EXPECT_TRUE(s.allFinite());
}

}  // namespace
}  // namespace birp
