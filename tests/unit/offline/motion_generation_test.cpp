#include <offline/model_fitting.hpp>
#include <offline/motion_generation.hpp>
#include <offline/synthetic_demonstrations.hpp>

#include <gtest/gtest.h>

#include "../../support/batch_tracking.hpp"

namespace birp::offline {
namespace {

using Eigen::MatrixXd;
using Eigen::VectorXd;

template <int D>
struct Fixture {
  static constexpr int N = 2 * D;
  DemonstrationSet demos = bezier_demonstrations(D);
  OfflineModel<D> model;
  OfflineTask<D> task;

  Fixture(Coordination coordination, const std::string& right_frames = "start,end") {
    const FrameLayout layout =
        make_frame_layout("start,end", right_frames, "relative_start,relative_end", coordination,
                          kDefaultSigmaRepr, demos);
    FitOptions options;
    options.samples = 50;
    FitReport report;
    EXPECT_EQ(fit_bimanual_model<D>(demos, layout, options, model, report), Status::Ok);
    Task t = mean_task(demos, layout.objects);
    VectorXd meet = VectorXd::Constant(D, 5.0);
    t.end = {meet, meet};
    task = to_task_parameters<D>(t);
  }

  GeneratedMotion<D> generate(GenerationMode mode, const std::vector<Vec<double, N>>& leader = {},
                              int max_iterations = kDefaultGenerationIterations,
                              double tolerance = kDefaultGenerationTolerance,
                              int acceleration = kDefaultGenerationAcceleration) const {
    GenerationOptions options;
    options.mode = mode;
    options.max_iterations = max_iterations;
    options.tolerance = tolerance;
    options.acceleration = acceleration;
    GeneratedMotion<D> out;
    EXPECT_EQ(generate_motion<D>(model, task, options, leader, out), Status::Ok);
    return out;
  }

  // The bound targets of one model, as the generator sees them.
  PhaseTargets<D> targets(const OfflinePhaseModel<D>& m, Arm arm) const {
    OfflinePhaseModel<D> fixed;
    EXPECT_EQ(without_relative_frame<D>(m, fixed), Status::Ok);
    PhaseTargets<D> t;
    EXPECT_EQ(t.bind(fixed, task, arm, model), Status::Ok);
    return t;
  }
};

// Stacked lifted matrices of the single-arm double integrator: x = Sx x0 + Su u.
struct Lifted {
  MatrixXd sx, su;
};
template <int D>
Lifted lifted(double dt, Eigen::Index T) {
  LinearSystem<double, 2 * D, D> system;
  EXPECT_EQ((make_double_integrator<double, D>(dt, system)), Status::Ok);
  constexpr Eigen::Index N = 2 * D;
  Lifted out{MatrixXd::Zero(T * N, N), MatrixXd::Zero(T * N, (T - 1) * D)};
  MatrixXd power = MatrixXd::Identity(N, N);
  std::vector<MatrixXd> powers;
  for (Eigen::Index t = 0; t < T; ++t) {
    powers.push_back(power);
    out.sx.middleRows(t * N, N) = power;
    power = system.A * power;
  }
  for (Eigen::Index t = 1; t < T; ++t) {
    for (Eigen::Index s = 0; s < t; ++s)
      out.su.block(t * N, s * D, N, D) = powers[static_cast<std::size_t>(t - 1 - s)] * system.B;
  }
  return out;
}

template <int D>
MatrixXd block_diagonal(const std::vector<Mat<double, 2 * D, 2 * D>>& blocks) {
  constexpr Eigen::Index N = 2 * D;
  const auto T = static_cast<Eigen::Index>(blocks.size());
  MatrixXd out = MatrixXd::Zero(T * N, T * N);
  for (Eigen::Index t = 0; t < T; ++t)
    out.block(t * N, t * N, N, N) = blocks[static_cast<std::size_t>(t)];
  return out;
}

template <int D>
VectorXd stacked(const std::vector<Vec<double, 2 * D>>& v) {
  VectorXd out(static_cast<Eigen::Index>(v.size()) * 2 * D);
  for (std::size_t t = 0; t < v.size(); ++t)
    out.segment(static_cast<Eigen::Index>(t) * 2 * D, 2 * D) = v[t];
  return out;
}

TEST(MotionGeneration, OneArmsRiccatiSolutionEqualsTheDenseBatchSolution) {
  const Fixture<2> f(Coordination::None);
  const GeneratedMotion<2> motion = f.generate(GenerationMode::Independent);
  for (const Arm arm : {Arm::Left, Arm::Right}) {
    const PhaseTargets<2> targets = f.targets(f.model.of(arm), arm);
    std::vector<Vec<double, 4>> mean;
    ASSERT_EQ(targets.means({}, mean), Status::Ok);
    testing::BatchTrackingProblem p;
    LinearSystem<double, 4, 2> system;
    ASSERT_EQ((make_double_integrator<double, 2>(f.model.timing.time_step, system)), Status::Ok);
    p.A = system.A;
    p.B = system.B;
    p.R = f.model.tracking.control_cost * MatrixXd::Identity(2, 2);
    for (std::size_t t = 0; t < mean.size(); ++t) {
      p.Q.emplace_back(targets.precisions()[t]);
      p.q.emplace_back(targets.precisions()[t] * mean[t]);
    }
    p.x0 = motion.states[index(arm)][0];
    const testing::BatchTrackingSolution dense = testing::solve_batch_tracking(p);
    for (std::size_t t = 0; t < mean.size(); ++t) {
      EXPECT_LT((dense.states[t] - motion.states[index(arm)][t]).norm(),
                1e-7 * (1 + dense.states[t].norm()))
          << "t = " << t;
    }
  }
}

// The paper's section II-C in its own dense form: both arms' controls U = [u_l; u_r], per arm
// Omega_u = Su^T Q Su and Omega_u nu_u = Su^T Q (nu - Sx x1), the relative motion through the
// coordination matrix C = [I, -I] (x_c = x_l - x_r = Sx x_c1 + Su C U), and
//   U = (sum_h [C^h]^T (Omega_u^h + R) [C^h] + sigma C^T Omega_uc C)^-1
//       (sum_h [C^h]^T Omega_u^h nu_u^h + sigma C^T Omega_uc nu_uc).
template <int D>
void expect_coordinated_equals_dense_form() {
  constexpr Eigen::Index N = 2 * D;
  const Fixture<D> f(Coordination::Control);
  const GeneratedMotion<D> motion = f.generate(GenerationMode::Coordinated);
  const auto T = static_cast<Eigen::Index>(f.model.timing.phase_samples);
  const Lifted l = lifted<D>(f.model.timing.time_step, T);
  const Eigen::Index nu = (T - 1) * D;
  const double sigma = f.model.tracking.sigma_ctrl;
  const double r = f.model.tracking.control_cost;
  MatrixXd normal = MatrixXd::Zero(2 * nu, 2 * nu);
  VectorXd rhs = VectorXd::Zero(2 * nu);
  std::array<VectorXd, 2> x1;
  for (const Arm arm : {Arm::Left, Arm::Right}) {
    const PhaseTargets<D> targets = f.targets(f.model.of(arm), arm);
    std::vector<Vec<double, N>> mean;
    ASSERT_EQ(targets.means({}, mean), Status::Ok);
    const MatrixXd Q = block_diagonal<D>(targets.precisions());
    x1[index(arm)] = motion.states[index(arm)][0];
    const MatrixXd omega = l.su.transpose() * Q * l.su;
    const VectorXd omega_nu = l.su.transpose() * Q * (stacked<D>(mean) - l.sx * x1[index(arm)]);
    const Eigen::Index at = index(arm) == 0 ? 0 : nu;  // [C^h] selects arm h's block of U
    normal.block(at, at, nu, nu) += omega + r * MatrixXd::Identity(nu, nu);
    rhs.segment(at, nu) += omega_nu;
  }
  PhaseTargets<D> relative;
  ASSERT_EQ(relative.bind(f.model.relative, f.task, Arm::Left, f.model), Status::Ok);
  std::vector<Vec<double, N>> relative_mean;
  ASSERT_EQ(relative.means({}, relative_mean), Status::Ok);
  const MatrixXd Qc = block_diagonal<D>(relative.precisions());
  const MatrixXd omega_c = l.su.transpose() * Qc * l.su;
  const VectorXd omega_c_nu =
      l.su.transpose() * Qc * (stacked<D>(relative_mean) - l.sx * (x1[0] - x1[1]));
  MatrixXd C(nu, 2 * nu);
  C << MatrixXd::Identity(nu, nu), -MatrixXd::Identity(nu, nu);
  normal += sigma * C.transpose() * omega_c * C;
  rhs += sigma * C.transpose() * omega_c_nu;
  const VectorXd U = normal.ldlt().solve(rhs);
  for (std::size_t h = 0; h < 2; ++h) {
    const VectorXd x = l.sx * x1[h] + l.su * U.segment(h == 0 ? 0 : nu, nu);
    for (Eigen::Index t = 0; t < T; ++t) {
      const VectorXd dense = x.segment(t * N, N);
      EXPECT_LT((dense - motion.states[h][static_cast<std::size_t>(t)]).norm(),
                1e-6 * (1 + dense.norm()))
          << "D = " << D << ", arm " << h << ", t = " << t;
    }
  }
}

TEST(MotionGeneration, CoordinatedControlEqualsTheDenseFormOfThePapersEquations) {
  expect_coordinated_equals_dense_form<2>();
  expect_coordinated_equals_dense_form<3>();
}

TEST(MotionGeneration, EveryModeStartsAtRestFromTheNewStarts) {
  const Fixture<3> f(Coordination::All);
  for (const GenerationMode mode :
       {GenerationMode::Independent, GenerationMode::LeaderFollower, GenerationMode::Synergistic,
        GenerationMode::Coordinated, GenerationMode::All}) {
    const GeneratedMotion<3> motion = f.generate(mode);
    for (std::size_t h = 0; h < 2; ++h) {
      Vec<double, 6> expected = Vec<double, 6>::Zero();
      expected.head<3>() = f.task.start[h].origin.head<3>();
      EXPECT_EQ(motion.states[h][0], expected) << to_string(mode);
      EXPECT_EQ(motion.states[h].size(), f.model.timing.phase_samples);
    }
  }
}

// Synergistic generation stops at a fixed point of the Gauss-Seidel sweep: the left arm
// generated as the follower of the final right arm is the final left arm.
TEST(MotionGeneration, SynergisticIterationConvergesToAFixedPoint) {
  const Fixture<2> f(Coordination::Representation);
  const GeneratedMotion<2> motion = f.generate(GenerationMode::Synergistic, {}, 5000, 1e-10);
  EXPECT_TRUE(motion.converged);
  EXPECT_LE(motion.residual, 1e-10);
  EXPECT_GT(motion.iterations, 2);
  GenerationOptions options;
  options.mode = GenerationMode::LeaderFollower;
  options.leader = Arm::Right;
  GeneratedMotion<2> follower;
  ASSERT_EQ(generate_motion<2>(f.model, f.task, options, motion.states[1], follower), Status::Ok);
  EXPECT_EQ(follower.states[1], motion.states[1]);  // the given leader, unchanged
  for (std::size_t t = 0; t < follower.states[0].size(); ++t)
    EXPECT_LT((follower.states[0][t] - motion.states[0][t]).norm(), 1e-7);

  const GeneratedMotion<2> capped = f.generate(GenerationMode::Synergistic, {}, 1);
  EXPECT_FALSE(capped.converged);
  EXPECT_EQ(capped.iterations, 1);
  EXPECT_GT(capped.residual, 1e-3);
}

// Anderson-accelerated sweeps reach the plain Gauss-Seidel sweeps' fixed point in a fraction of
// the sweeps: with the relative frames alone (synergistic) and with the relative-motion cost
// too (all), in 2-D and 3-D.
template <int D>
void expect_acceleration_reaches_the_fixed_point(Coordination coordination, GenerationMode mode) {
  const Fixture<D> f(coordination);
  const GeneratedMotion<D> plain = f.generate(mode, {}, 5000, 1e-9, 0);
  const GeneratedMotion<D> fast = f.generate(mode, {}, 5000, 1e-9);
  ASSERT_TRUE(plain.converged);
  ASSERT_TRUE(fast.converged);
  EXPECT_LT(5 * fast.iterations, plain.iterations);
  double largest = 0.0;  // in position, as the sweeps' tolerance
  for (std::size_t h = 0; h < 2; ++h) {
    for (std::size_t t = 0; t < plain.states[h].size(); ++t) {
      largest =
          std::max(largest, (fast.states[h][t] - plain.states[h][t]).template head<D>().norm());
    }
  }
  EXPECT_LT(largest, 3e-7);  // each within about tolerance / (1 - rate) of it: 4e-8 here
  std::printf("D = %d, %s: %d plain sweeps, %d accelerated, %.1e apart\n", D, to_string(mode),
              plain.iterations, fast.iterations, largest);
}

TEST(MotionGeneration, AcceleratedSweepsReachThePlainSweepsFixedPoint) {
  expect_acceleration_reaches_the_fixed_point<2>(Coordination::Representation,
                                                 GenerationMode::Synergistic);
  expect_acceleration_reaches_the_fixed_point<2>(Coordination::All, GenerationMode::All);
  expect_acceleration_reaches_the_fixed_point<3>(Coordination::Representation,
                                                 GenerationMode::Synergistic);
  expect_acceleration_reaches_the_fixed_point<3>(Coordination::All, GenerationMode::All);
}

// A follower with frames start and relative moves with its start and its leader: shifting both
// by delta shifts it by delta, to round-off (the relative frame is evaluated at every step).
TEST(MotionGeneration, FollowerMovesWithItsLeaderAndStart) {
  Fixture<3> f(Coordination::None, "start,relative");
  const GeneratedMotion<3> base = f.generate(GenerationMode::LeaderFollower);
  const Vec<double, 3> delta(0.7, -1.3, 0.4);
  std::vector<Vec<double, 6>> leader = base.states[0];
  for (auto& x : leader)
    x.head<3>() += delta;
  f.task.start[1].origin.head<3>() += delta;
  const GeneratedMotion<3> shifted = f.generate(GenerationMode::LeaderFollower, leader);
  for (std::size_t t = 0; t < leader.size(); ++t) {
    Vec<double, 6> expected = base.states[1][t];
    expected.head<3>() += delta;
    EXPECT_LT((shifted.states[1][t] - expected).norm(), 1e-9) << "t = " << t;
  }
}

TEST(MotionGeneration, RefusesWhatTheModelCannotDo) {
  const Fixture<2> f(Coordination::Representation);
  GenerationOptions options;
  GeneratedMotion<2> out;
  options.mode = GenerationMode::Coordinated;  // no relative-motion model
  EXPECT_EQ(generate_motion<2>(f.model, f.task, options, {}, out), Status::InvalidArgument);
  options.mode = GenerationMode::LeaderFollower;
  const std::vector<Vec<double, 4>> short_leader(10, Vec<double, 4>::Zero());
  EXPECT_EQ(generate_motion<2>(f.model, f.task, options, short_leader, out),
            Status::InvalidArgument);
  OfflinePhaseModel<2> only_relative = f.model.arm[0];
  only_relative.frame[0] = only_relative.frame[2];
  only_relative.component[0].in_frame[0] = only_relative.component[0].in_frame[2];
  only_relative.frames = 1;
  OfflinePhaseModel<2> none;
  EXPECT_EQ(without_relative_frame<2>(only_relative, none), Status::InvalidArgument);
}

}  // namespace
}  // namespace birp::offline
