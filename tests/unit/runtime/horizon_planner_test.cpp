#include <algorithm>
#include <cmath>
#include <memory>
#include <runtime/horizon_planner.hpp>
#include <vector>

#include <gtest/gtest.h>

#include <birp/coordinated_tracking.hpp>
#include <birp/model_blob_reader.hpp>
#include <birp/task_parameters.hpp>

#include "../../support/batch_tracking.hpp"
#include "controller_fixture.hpp"

namespace birp::runtime {
namespace {

using Planner = HorizonPlanner<double, 8, 4, 100>;
using State = Vec<double, 6>;

// The relative frame at every knot of a window: moving on at its velocity, `step` per knot.
std::vector<State> at_constant_velocity(const State& relative, double step) {
  std::vector<State> knots(100, relative);
  for (std::size_t i = 0; i < knots.size(); ++i)
    knots[i].head<3>() += static_cast<double>(i) * step * relative.tail<3>();
  return knots;
}

// The golden model's arms bound to a task (the left one unless told), coupled by its
// relative-motion cost when `coupled`.
struct PlannerSetup {
  std::unique_ptr<BimanualModel<double, 3, 8, 4>> model =
      std::make_unique<BimanualModel<double, 3, 8, 4>>();
  TaskParameters<double, 3> task;
  bool coupled = false;

  PlannerSetup() {
    const auto blob = testing::golden_blob();
    EXPECT_EQ((read_model_blob<double, 3, 8, 4>(blob, *model).status), Status::Ok);
    task.start = {TaskFrame<double, 3>::at({0.8, 0.3, 1.1}),
                  TaskFrame<double, 3>::at({0.8, -0.3, 1.1})};
    task.end = {TaskFrame<double, 3>::at({0.7, 0.1, 1.2}),
                TaskFrame<double, 3>::at({0.7, -0.1, 1.2})};
    task.objects[1] = TaskFrame<double, 3>::at({0.7, -0.2, 1.0});  // the right arm's
    task.object_count = 2;
  }

  [[nodiscard]] Status bind(Planner& planner, std::size_t horizon, Arm arm = Arm::Left) const {
    std::array<TaskFrame<double, 3>, 4> frames{};
    const auto& phase_model = model->of(arm);
    if (const Status s = resolve_frames(task, arm, phase_model, frames); !is_ok(s)) return s;
    if (const Status s = planner.bind_model(phase_model, {frames.data(), phase_model.frames},
                                            model->timing, model->tracking, horizon, 0.001);
        !is_ok(s) || !coupled) {
      return s;
    }
    if (const Status s = resolve_relative_motion_frames(task, model->relative, frames); !is_ok(s))
      return s;
    return planner.couple(model->relative, {frames.data(), model->relative.frames}, model->tracking,
                          arm);
  }

  // The arm's own reference (precision and mean at any phase), bound like the planner's.
  [[nodiscard]] PhaseReference<double, 3, 8, 4> reference(Arm arm) const {
    std::array<TaskFrame<double, 3>, 4> frames{};
    const auto& phase_model = model->of(arm);
    EXPECT_EQ(resolve_frames(task, arm, phase_model, frames), Status::Ok);
    PhaseReference<double, 3, 8, 4> out;
    EXPECT_EQ(out.bind(phase_model, {frames.data(), phase_model.frames},
                       model->tracking.min_precision, model->tracking.max_precision),
              Status::Ok);
    return out;
  }
};

// What a run of a planner did: windows refreshed (swapped in or factorised whole), cycles
// forced to refactorise, and whole factorisations (prime() included).
struct PlannerRun {
  int refreshes = 0;
  int forced = 0;
  std::size_t whole = 0;
};

// Runs a planner through the task, every `stride`-th cycle, refactorising where force(cycle)
// says, against a planner primed afresh in that cycle (its grid windows factorised from
// scratch), refactorising alike: the controls and references must agree.
template <typename Force>
PlannerRun expect_equal_to_fresh(const PlannerSetup& setup, std::size_t horizon,
                                 const State& relative, int stride, Force force) {
  const std::vector<State> knots = at_constant_velocity(relative, setup.model->timing.time_step);
  auto running = std::make_unique<Planner>();
  auto fresh = std::make_unique<Planner>();
  if (!is_ok(setup.bind(*running, horizon)) || !is_ok(setup.bind(*fresh, horizon)) ||
      !is_ok(running->prime(0.0))) {
    ADD_FAILURE() << "bind or prime failed";
    return {};
  }
  State x = State::Zero();
  x.head<3>() = Vec<double, 3>(0.8, 0.3, 1.1);
  PlannerRun run;
  const int cycles = static_cast<int>(setup.model->timing.duration / 0.001);
  for (int i = 0; i < cycles; i += stride) {
    const double t = 0.001 * i;
    Vec<double, 3> a;
    Vec<double, 3> b;
    State reference_a;
    State reference_b;
    bool refreshed = false;
    bool unused = false;
    EXPECT_EQ(running->plan(t, x, knots, a, reference_a, refreshed, force(i)), Status::Ok);
    EXPECT_EQ(fresh->prime(t), Status::Ok);
    EXPECT_EQ(fresh->plan(t, x, knots, b, reference_b, unused, force(i)), Status::Ok);
    EXPECT_LT((a - b).norm(), 1e-9 * (1 + b.norm())) << "t " << t;
    EXPECT_EQ(reference_a, reference_b);
    run.refreshes += refreshed ? 1 : 0;
    run.forced += force(i) ? 1 : 0;
    x.head<3>() += 0.007 * x.tail<3>();
  }
  run.whole = running->whole_factorizations();
  return run;
}

// The background factorisation, sliced over the cycles of each grid step and swapped in when
// the phase gets there, gives exactly the controls of a planner that factorises the window
// from scratch in that cycle.
TEST(HorizonPlanner, BackgroundFactorisationEqualsFactorisingFromScratch) {
  PlannerSetup setup;
  const State relative = (State() << 0.8, -0.3, 1.1, 0.05, 0.0, -0.02).finished();
  for (const bool coupled : {false, true}) {
    setup.coupled = coupled;
    for (const std::size_t horizon : {2U, 25U, 100U}) {
      SCOPED_TRACE(::testing::Message() << "horizon " << horizon << (coupled ? ", coupled" : ""));
      EXPECT_GT(
          expect_equal_to_fresh(setup, horizon, relative, 7, [](int) { return false; }).refreshes,
          10);
    }
  }
}

// Cycles that refactorise the whole window mixed with cached ones, in blocks of four grid steps
// that start just after a grid crossing: both kinds agree with a fresh planner, and no cycle
// factorises a grid window whole: the refactorising cycles keep the background preparation
// going, so the cached cycle after them finds its windows ready.
TEST(HorizonPlanner, CachedCyclesAfterRefactorisingOnesPrepareAgain) {
  const PlannerSetup setup;
  const int per_step = static_cast<int>(std::lround(setup.model->timing.time_step / 0.001));
  const int block = 4 * per_step;
  const PlannerRun run = expect_equal_to_fresh(setup, 50, State::Zero(), 1, [block](int cycle) {
    return cycle >= 3 && ((cycle - 3) / block) % 2 == 1;
  });
  EXPECT_GT(run.forced, 0);
  EXPECT_GT(run.refreshes - run.forced, 10);  // swaps of prepared windows
  EXPECT_EQ(run.whole, 2U);                   // prime()'s two
}

// Run cycle by cycle through a whole task, the sliced background work is always ready when the
// phase reaches the next grid step: no window is ever factorised all at once in a cycle.
TEST(HorizonPlanner, BackgroundWorkIsAlwaysReadyInTime) {
  const PlannerSetup setup;
  for (const std::size_t horizon : {2U, 50U, 100U}) {
    auto planner = std::make_unique<Planner>();
    ASSERT_EQ(setup.bind(*planner, horizon), Status::Ok);
    ASSERT_EQ(planner->prime(0.0), Status::Ok);
    State x = State::Zero();
    x.head<3>() = Vec<double, 3>(0.8, 0.3, 1.1);
    const std::vector<State> still(100, State::Zero());
    int swaps = 0;
    const int cycles = static_cast<int>(setup.model->timing.duration / 0.001);
    for (int i = 0; i < cycles + 500; ++i) {
      Vec<double, 3> a;
      State reference;
      bool refreshed = false;
      ASSERT_EQ(planner->plan(0.001 * i, x, still, a, reference, refreshed), Status::Ok);
      swaps += refreshed ? 1 : 0;
    }
    EXPECT_EQ(planner->whole_factorizations(), 2U) << "horizon " << horizon;  // prime()'s
    EXPECT_NEAR(swaps, setup.model->timing.phase_samples - 1, 1) << "horizon " << horizon;
  }
}

// Every knot t_i = t + i dt of the window takes its precision and its mean at its own phase.
// Refactorised, the first control is the batch solution of exactly that problem, on the grid
// and off it, with the relative frame moving; cached (grid windows blended), it is the same on
// the grid, close off it, and continuous across a grid step. (The planner used to take Q on the
// grid and the mean at t + i dt, up to a grid step apart: its control was up to 0.14 from the
// exact one here, 4.7e-3 of it, and jumped by as much at every grid step.)
TEST(HorizonPlanner, KnotsTakeTheirPrecisionAndTheirMeanAtTheSamePhase) {
  const PlannerSetup setup;
  const TrackingParameters<double>& tracking = setup.model->tracking;
  const PhaseReference<double, 3, 8, 4> reference = setup.reference(Arm::Left);
  const double dt = setup.model->timing.time_step;
  const double duration = setup.model->timing.duration;
  const std::size_t horizon = 30;
  const State relative = (State() << 0.8, -0.3, 1.1, 0.05, 0.1, -0.02).finished();
  const std::vector<State> knots = at_constant_velocity(relative, dt);
  const State x = (State() << 0.82, 0.28, 1.1, 0.05, -0.02, 0.01).finished();
  LinearSystem<double, 6, 3> system;
  ASSERT_EQ((make_double_integrator<double, 3>(dt, system)), Status::Ok);
  const auto batch = [&](double t) {
    birp::testing::BatchTrackingProblem problem;
    problem.A = system.A;
    problem.B = system.B;
    problem.R = tracking.control_cost * Eigen::Matrix3d::Identity();
    problem.x0 = x;
    for (std::size_t i = 0; i < horizon; ++i) {
      const double t_i = t + static_cast<double>(i) * dt;
      PhaseWeights<double, 8> w;
      Mat<double, 6, 6> precision;
      EXPECT_EQ(reference.weights_at(t_i / duration, w), Status::Ok);
      EXPECT_EQ(reference.precision(w, precision), Status::Ok);
      State predicted = relative;
      predicted.head<3>() += (t_i - t) * relative.tail<3>();
      problem.Q.emplace_back(precision);
      problem.q.emplace_back(precision * reference.mean(w, predicted));
    }
    return birp::testing::solve_batch_tracking(problem);
  };
  const auto batch_control = [&](double t) { return Eigen::Vector3d(batch(t).controls[0]); };
  const auto planned = [&](double t, bool force) {
    auto planner = std::make_unique<Planner>();
    EXPECT_EQ(setup.bind(*planner, horizon), Status::Ok);
    EXPECT_EQ(planner->prime(t), Status::Ok);
    Eigen::Vector3d u;
    State mean;
    bool refreshed = false;
    EXPECT_EQ(planner->plan(t, x, knots, u, mean, refreshed, force), Status::Ok);
    return u;
  };
  double worst_cached = 0.0;
  for (const double grid : {3.0, 40.0, 90.0}) {
    for (const double fraction : {0.0, 0.3, 0.5, 0.97}) {
      const double t = (grid + fraction) * dt;
      SCOPED_TRACE(t);
      const Eigen::Vector3d want = batch_control(t);
      const Eigen::Vector3d exact = planned(t, true);
      const Eigen::Vector3d cached = planned(t, false);
      EXPECT_LT((exact - want).norm(), 1e-7 * (1 + want.norm()))
          << exact.transpose() << " vs " << want.transpose();
      if (fraction == 0.0) {
        EXPECT_LT((cached - want).norm(), 1e-7 * (1 + want.norm()));
      }
      worst_cached = std::max(worst_cached, (cached - want).norm() / want.norm());
    }
    // Across the grid step at grid + 1: the cached control does not jump.
    const double crossing = (grid + 1) * dt;
    const Eigen::Vector3d before = planned(crossing - 1e-9, false);
    const Eigen::Vector3d after = planned(crossing, false);
    EXPECT_LT((after - before).norm(), 1e-5 * (1 + after.norm()));
  }
  EXPECT_LT(worst_cached, 1e-3);  // 2.4e-4 measured
  std::printf("cached control off the grid: at most %.2g of the exact one (relative)\n",
              worst_cached);

  // The plan rolled out over the window (what the other arm of a synergistic task takes as its
  // relative frame) is the batch solution's states; between knots it is interpolated, past the
  // last one continued at its velocity.
  const double t = 40.3 * dt;
  auto planner = std::make_unique<Planner>();
  ASSERT_EQ(setup.bind(*planner, horizon), Status::Ok);
  ASSERT_EQ(planner->prime(t), Status::Ok);
  planner->hold_plan(t, x);  // before the first plan: x, standing still
  State still = x;
  still.tail<3>().setZero();
  EXPECT_EQ(planner->planned_at(t + 7.5 * dt), still);
  Eigen::Vector3d u;
  State mean;
  bool refreshed = false;
  ASSERT_EQ(planner->plan(t, x, knots, u, mean, refreshed, true), Status::Ok);
  EXPECT_EQ(planner->planned_at(t + 7.5 * dt), still);  // not rolled out yet
  ASSERT_EQ(planner->roll_out_plan(), Status::Ok);
  const birp::testing::BatchTrackingSolution solution = batch(t);
  double worst = 0.0;
  for (std::size_t i = 0; i < horizon; ++i) {
    const State want = solution.states[i];
    worst = std::max(worst, (planner->planned_at(t + static_cast<double>(i) * dt) - want).norm());
  }
  EXPECT_LT(worst, 1e-7);
  const State between = 0.5 * (solution.states[2] + solution.states[3]);
  EXPECT_LT((planner->planned_at(t + 2.5 * dt) - between).norm(), 1e-7);
  State beyond = solution.states[horizon - 1];
  beyond.head<3>() += 2.0 * dt * beyond.tail<3>();
  EXPECT_LT((planner->planned_at(t + static_cast<double>(horizon + 1) * dt) - beyond).norm(), 1e-7);
  EXPECT_EQ(planner->planned_at(t - dt), State(solution.states[0]));
}

// Two coupled planners at one time, each planning from the other's rolled-out plan in turn (the
// synergistic controller's one sweep per cycle, repeated): block Gauss-Seidel on the stacked
// two-arm problem, whose fixed point is that problem's optimum, solved here in batch (12 states,
// Q_X and q_X from coordinated_tracking_*). The relative frames' weights are set to 0 so that
// each arm's own reference does not depend on the other (the stacked problem stays quadratic).
// Exact (refactorised) and cached windows alike, off the grid.
TEST(HorizonPlanner, CoupledArmsTakingTurnsReachTheStackedProblemsOptimum) {
  PlannerSetup setup;
  setup.coupled = true;
  for (auto& arm : setup.model->arm) {
    for (std::size_t j = 0; j < arm.frames; ++j) {
      if (arm.frame[j].kind == FrameKind::Relative) arm.frame[j].weight = 0.0;
    }
  }
  ASSERT_GT(setup.model->tracking.sigma_ctrl, 0.0);
  const double dt = setup.model->timing.time_step;
  const double duration = setup.model->timing.duration;
  const std::size_t horizon = 20;
  const double t = 40.3 * dt;
  const std::array<State, 2> x0{(State() << 0.82, 0.28, 1.1, 0.05, -0.02, 0.01).finished(),
                                (State() << 0.78, -0.31, 1.12, 0.0, 0.03, -0.02).finished()};

  PhaseReference<double, 3, 8, 4> relative_motion;
  std::array<TaskFrame<double, 3>, 4> frames{};
  ASSERT_EQ(resolve_relative_motion_frames(setup.task, setup.model->relative, frames), Status::Ok);
  ASSERT_EQ(relative_motion.bind(
                setup.model->relative, {frames.data(), setup.model->relative.frames},
                setup.model->tracking.min_precision, setup.model->tracking.max_precision),
            Status::Ok);
  const std::array<PhaseReference<double, 3, 8, 4>, 2> own{setup.reference(Arm::Left),
                                                           setup.reference(Arm::Right)};
  LinearSystem<double, 6, 3> system;
  ASSERT_EQ((make_double_integrator<double, 3>(dt, system)), Status::Ok);
  const LinearSystem<double, 12, 6> stacked = stack_systems(system, system);
  birp::testing::BatchTrackingProblem problem;
  problem.A = stacked.A;
  problem.B = stacked.B;
  problem.R = setup.model->tracking.control_cost * Eigen::MatrixXd::Identity(6, 6);
  problem.x0 = (Vec<double, 12>() << x0[0], x0[1]).finished();
  for (std::size_t i = 0; i < horizon; ++i) {
    const double phase = (t + static_cast<double>(i) * dt) / duration;
    std::array<Mat<double, 6, 6>, 3> q;
    std::array<State, 3> information;
    for (std::size_t m = 0; m < 3; ++m) {
      const PhaseReference<double, 3, 8, 4>& reference = m < 2 ? own[m] : relative_motion;
      PhaseWeights<double, 8> w;
      ASSERT_EQ(reference.weights_at(phase, w), Status::Ok);
      ASSERT_EQ(reference.precision(w, q[m]), Status::Ok);
      information[m] = q[m] * reference.mean(w, State::Zero());
    }
    Mat<double, 12, 12> precision;
    Vec<double, 12> info;
    ASSERT_EQ((coordinated_tracking_target<double, 6>(
                  q[0], information[0], q[1], information[1], q[2], information[2],
                  setup.model->tracking.sigma_ctrl, precision, info)),
              Status::Ok);
    problem.Q.emplace_back(precision);
    problem.q.emplace_back(info);
  }
  const birp::testing::BatchTrackingSolution want = birp::testing::solve_batch_tracking(problem);

  for (const bool force : {true, false}) {
    SCOPED_TRACE(force ? "refactorised" : "cached");
    std::array<std::unique_ptr<Planner>, 2> planner{std::make_unique<Planner>(),
                                                    std::make_unique<Planner>()};
    for (const Arm a : {Arm::Left, Arm::Right}) {
      ASSERT_EQ(setup.bind(*planner[index(a)], horizon, a), Status::Ok);
      ASSERT_EQ(planner[index(a)]->prime(t), Status::Ok);
      planner[index(a)]->hold_plan(t, x0[index(a)]);
    }
    std::vector<State> other_arm(horizon);
    std::array<Vec<double, 3>, 2> control{Vec<double, 3>::Zero(), Vec<double, 3>::Zero()};
    int sweeps = 0;
    for (double change = 1.0; change > 1e-12 && sweeps < 5000; ++sweeps) {
      change = 0.0;
      for (const Arm a : {Arm::Left, Arm::Right}) {
        for (std::size_t i = 0; i < horizon; ++i)
          other_arm[i] = planner[index(other(a))]->planned_at(t + static_cast<double>(i) * dt);
        State reference;
        bool refreshed = false;
        const Vec<double, 3> before = control[index(a)];
        ASSERT_EQ(planner[index(a)]->plan(t, x0[index(a)], other_arm, control[index(a)], reference,
                                          refreshed, force),
                  Status::Ok);
        ASSERT_EQ(planner[index(a)]->roll_out_plan(), Status::Ok);
        change = sweeps == 0 ? 1.0 : std::max(change, (control[index(a)] - before).norm());
      }
    }
    const Vec<double, 6> first = (Vec<double, 6>() << control[0], control[1]).finished();
    const double tolerance = force ? 1e-7 : 2e-3;  // cached (Q blended): 4.2e-4 measured
    EXPECT_LT((first - want.controls[0]).norm(), tolerance * (1 + want.controls[0].norm()))
        << first.transpose() << " vs " << want.controls[0].transpose();
    std::printf("%s: %d sweeps, first controls %.3g from the stacked optimum's (relative)\n",
                force ? "refactorised" : "cached", sweeps,
                (first - want.controls[0]).norm() / want.controls[0].norm());
  }
}

// Time that goes back or jumps ahead (to the end of the grid and back, a step back, a leap):
// the planner's controls are still those of a planner primed afresh at that time.
TEST(HorizonPlanner, PhaseJumpsGiveTheControlsOfAFreshPlanner) {
  const PlannerSetup setup;
  const double dt = setup.model->timing.time_step;
  const std::vector<State> relative =
      at_constant_velocity((State() << 0.8, -0.3, 1.1, 0.05, 0.0, -0.02).finished(), dt);
  const State x = (State() << 0.8, 0.3, 1.1, 0.02, 0.0, 0.01).finished();
  for (const std::size_t horizon : {2U, 4U, 50U}) {
    SCOPED_TRACE(horizon);
    auto running = std::make_unique<Planner>();
    ASSERT_EQ(setup.bind(*running, horizon), Status::Ok);
    ASSERT_EQ(running->prime(5.2 * dt), Status::Ok);
    for (const double grid :
         {5.2, 6.1, 6.9, 99.5, 100.0, 130.0, 5.4, 7.3, 6.2, 41.2, 100.5, 41.3, 50.5, 51.5, 1.0}) {
      SCOPED_TRACE(grid);
      const double t = grid * dt;
      auto fresh = std::make_unique<Planner>();
      ASSERT_EQ(setup.bind(*fresh, horizon), Status::Ok);
      ASSERT_EQ(fresh->prime(t), Status::Ok);
      Vec<double, 3> a;
      Vec<double, 3> b;
      State reference_a;
      State reference_b;
      bool refreshed = false;
      ASSERT_EQ(running->plan(t, x, relative, a, reference_a, refreshed), Status::Ok);
      ASSERT_EQ(fresh->plan(t, x, relative, b, reference_b, refreshed), Status::Ok);
      EXPECT_LT((a - b).norm(), 1e-9 * (1 + b.norm()));
      EXPECT_EQ(reference_a, reference_b);
    }
  }
}

TEST(HorizonPlanner, RefusesHorizonsBeyondItsCapacityAndUnboundUse) {
  const PlannerSetup setup;
  auto planner = std::make_unique<Planner>();
  EXPECT_EQ(setup.bind(*planner, 101), Status::CapacityExceeded);
  EXPECT_EQ(setup.bind(*planner, 1), Status::CapacityExceeded);
  Vec<double, 3> a;
  State reference;
  bool refreshed = false;
  const std::vector<State> still(100, State::Zero());
  EXPECT_EQ(planner->plan(0.0, State::Zero(), still, a, reference, refreshed),
            Status::InvalidArgument);
  ASSERT_EQ(setup.bind(*planner, 10), Status::Ok);
  State nan = State::Zero();
  nan[2] = std::numeric_limits<double>::quiet_NaN();
  EXPECT_EQ(planner->plan(0.0, nan, still, a, reference, refreshed), Status::NonFinite);
  std::vector<State> nan_knot = still;
  nan_knot[9] = nan;  // the horizon's last knot
  EXPECT_EQ(planner->plan(0.0, State::Zero(), nan_knot, a, reference, refreshed),
            Status::NonFinite);
  // Fewer relative frames than knots.
  EXPECT_EQ(planner->plan(0.0, State::Zero(), {still.data(), 9}, a, reference, refreshed),
            Status::InvalidArgument);
}

}  // namespace
}  // namespace birp::runtime
