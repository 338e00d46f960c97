#include <array>
#include <cstdlib>
#include <vector>

#include <gtest/gtest.h>

#include <birp/affine_conditional.hpp>
#include <birp/bounded_precision.hpp>
#include <birp/coordinated_tracking.hpp>
#include <birp/curi_arms.hpp>
#include <birp/inverse_kinematics.hpp>
#include <birp/linear_quadratic_tracker.hpp>
#include <birp/log_weights.hpp>
#include <birp/model_blob_reader.hpp>
#include <birp/moment_matched_mixture.hpp>
#include <birp/phase_reference.hpp>
#include <birp/pose_product_of_experts.hpp>
#include <birp/pose_reference.hpp>
#include <birp/product_of_experts.hpp>
#include <birp/quaternion_mean.hpp>
#include <birp/task_frame.hpp>
#include <birp/task_parameters.hpp>

#include "../../support/allocation_counter.hpp"
#include "../../support/file_bytes.hpp"
#include "../../support/random_problems.hpp"
#include "scalar_types.hpp"

namespace birp {
namespace {

using testing::AllocationScope;

// Keeps the compiler from eliding an allocation whose result is otherwise unused.
void escape(void* p) {
  asm volatile("" : : "g"(p) : "memory");
}

// The counter must see allocations, by malloc and by operator new, or the zeros below would
// prove nothing.
TEST(AllocationCounter, CountsMallocAndOperatorNew) {
  const AllocationScope scope;
  void* raw = std::malloc(64);
  escape(raw);
  std::free(raw);
  EXPECT_EQ(scope.allocations(), 1U);
  auto* vector = new std::vector<double>(100);
  escape(vector);
  delete vector;
  EXPECT_EQ(scope.allocations(), 3U);
}

template <typename S>
class NoAllocation : public ::testing::Test {};
TYPED_TEST_SUITE(NoAllocation, testing::Scalars);

// Every libbirp entry point, called with valid and with invalid input, allocates nothing.
// Inputs are prepared outside the counted scopes; the scopes contain only libbirp calls.
TYPED_TEST(NoAllocation, GaussiansFramesProductsMixtures) {
  using S = TypeParam;
  testing::Rng rng(61);
  const Gaussian<S, 6> g{testing::random_matrix<S, 6, 1>(rng),
                         testing::random_spd<S, 6>(rng, 0.1, 2)};
  const Gaussian<S, 7> joint{testing::random_matrix<S, 7, 1>(rng),
                             testing::random_spd<S, 7>(rng, 0.1, 2)};
  const auto frame = TaskFrame<S, 3>::moving(testing::random_rotation<S>(rng),
                                             testing::random_matrix<S, 6, 1>(rng));
  const Vec<S, 6> x = testing::random_matrix<S, 6, 1>(rng);
  std::array<Mat<S, 6, 6>, 3> precisions;
  std::array<Vec<S, 6>, 3> means;
  std::array<Expert<S, 6>, 3> experts;
  std::array<Gaussian<S, 6>, 3> components;
  for (std::size_t j = 0; j < 3; ++j) {
    precisions[j] = testing::random_spd<S, 6>(rng, 0.1, 2);
    means[j] = testing::random_matrix<S, 6, 1>(rng);
    experts[j] = {means[j], precisions[j], S(1.5)};
    components[j] = {means[j], testing::random_spd<S, 6>(rng, 0.1, 2)};
  }
  const std::array<S, 3> weights{S(1), S(2), S(0.5)};
  const std::array<S, 3> log_weights{S(-1000), S(-1001), S(-999)};
  Mat<S, 6, 6> bad = g.covariance;
  bad(0, 0) = std::numeric_limits<S>::quiet_NaN();

  InformationGaussian<S, 6> info;
  Gaussian<S, 6> out;
  AffineConditional<S, 1, 6> conditional;
  Gaussian<S, 1> marginal;
  ProductOfExperts<S, 6, 3> product;
  Vec<S, 6> mean = Vec<S, 6>::Zero();
  Mat<S, 6, 6> m;
  std::array<S, 3> normalised{};
  S scalar = S(0);
  Cholesky<S, 6> factor;

  const AllocationScope scope;
  EXPECT_EQ((to_information_form<S, 6>(g, info)), Status::Ok);
  EXPECT_EQ((to_moment_form<S, 6>(info, out)), Status::Ok);
  EXPECT_EQ((log_density<S, 6>(g, x, scalar)), Status::Ok);
  EXPECT_EQ((log_density<S, 6>({x, bad}, x, scalar)), Status::NonFinite);
  EXPECT_EQ(factor.compute(g.covariance), Status::Ok);
  mean = factor.solve(x);
  m = factor.inverse();
  EXPECT_EQ((check_psd<S, 6>(g.covariance)), Status::Ok);
  EXPECT_EQ(validate(frame), Status::Ok);
  mean = mean_to_world(frame, to_frame(frame, x));
  m = rotate_to_world(frame, m);
  out = to_world(frame, g);
  EXPECT_EQ(product.set_precisions(precisions, weights), Status::Ok);
  EXPECT_EQ(product.mean(means, mean), Status::Ok);
  m = product.covariance();
  EXPECT_EQ((multiply_experts<S, 6, 3>(experts, out)), Status::Ok);
  EXPECT_EQ((condition_on_input<S, 1, 6>(joint, conditional, &marginal)), Status::Ok);
  mean = conditional.mean_at(S(0.5));
  EXPECT_EQ((moment_matched_mixture<S, 6>(weights, components, out, &m)), Status::Ok);
  EXPECT_EQ((log_sum_exp<S>(log_weights, scalar)), Status::Ok);
  EXPECT_EQ((normalize_log_weights<S>(log_weights, normalised)), Status::Ok);
  EXPECT_EQ((bounded_precision<S, 6>(g.covariance, S(1e-2), S(1e3), m)), Status::Ok);
  EXPECT_EQ((bounded_precision<S, 6>(bad, S(1e-2), S(1e3), m)), Status::NonFinite);
  EXPECT_EQ(scope.allocations(), 0U);
}

TYPED_TEST(NoAllocation, OrientationMapsMeanProductAndReference) {
  using S = TypeParam;
  testing::Rng rng(64);
  std::array<Quaternion<S>, 4> samples;
  const std::array<S, 4> weights{S(1), S(2), S(0.5), S(1)};
  std::array<PoseExpert<S>, 3> experts;
  for (auto& q : samples)
    q = exp_at<S>(Quaternion<S>::Identity(), testing::random_rotation_vector<S>(rng, 0.5));
  for (auto& e : experts) {
    e.mean.orientation =
        samples[0] * quaternion_exp<S>(testing::random_rotation_vector<S>(rng, 0.5));
    e.mean.position = testing::random_matrix<S, 3, 1>(rng);
    e.precision = testing::random_spd<S, kPoseTangent>(rng, 0.2, 20);
  }
  const PoseState<S> frame{testing::random_matrix<S, 3, 1>(rng), samples[1]};
  Quaternion<S> mean;
  PoseGaussian<S> product;
  PoseState<S> moved;
  Mat<S, kPoseTangent, kPoseTangent> m;
  Mat<S, 3, 3> jacobian;

  PoseModel<S, 2, 3> model;
  model.chart.components = 2;
  model.chart.frames = 2;
  model.chart.frame[1].kind = FrameKind::Relative;
  for (std::size_t k = 0; k < 2; ++k) {
    model.chart.component[k] = {S(0.5), S(0.25) + S(0.5) * S(k), S(0.1), {}};
    for (std::size_t j = 0; j < 2; ++j) {
      model.chart.component[k].in_frame[j].offset = testing::random_matrix<S, 12, 1>(rng, 0.1);
      model.base[k][j] = samples[k + j];
    }
  }
  const std::array<PoseState<S>, 2> frames{frame, {}};
  PoseReference<S, 2, 3> reference;
  PhaseWeights<S, 2> phase;

  const AllocationScope scope;
  EXPECT_EQ(reference.bind(model, frames), Status::Ok);
  EXPECT_EQ(reference.weights_at(S(0.4), phase), Status::Ok);
  EXPECT_EQ(reference.mean(phase, experts[0].mean, {}, product), Status::Ok);
  EXPECT_EQ(quaternion_mean<S>(samples, weights, {}, mean), Status::Ok);
  EXPECT_EQ((multiply_pose_experts<S, 3>(experts, {}, product)), Status::Ok);
  EXPECT_EQ((multiply_pose_experts<S, 3>(experts, {S(1e-3), 1}, product)), Status::NotConverged);
  moved = pose_exp(pose_to_world(frame, product.mean), pose_log(frame, product.mean));
  m = pose_tangent_to_world(frame, product.covariance);
  jacobian = right_jacobian_inverse<S>(log_at<S>(mean, samples[2]));
  EXPECT_EQ(scope.allocations(), 0U);
  EXPECT_TRUE(all_finite(moved));
  EXPECT_TRUE(m.allFinite() && jacobian.allFinite());
}

TYPED_TEST(NoAllocation, TrackingFullAndLinearPasses) {
  using S = TypeParam;
  constexpr int kHorizon = 100;
  testing::Rng rng(62);
  LinearSystem<S, 6, 3> system;
  std::array<Mat<S, 6, 6>, kHorizon> Q;
  std::array<Vec<S, 6>, kHorizon> q;
  for (std::size_t t = 0; t < kHorizon; ++t) {
    Q[t] = testing::random_spd<S, 6>(rng, 0.1, 10);
    q[t] = testing::random_matrix<S, 6, 1>(rng);
  }
  const Mat<S, 3, 3> R = S(0.01) * Mat<S, 3, 3>::Identity();
  const Vec<S, 6> x0 = testing::random_matrix<S, 6, 1>(rng);
  std::array<TrackerStep<S, 6, 3>, kHorizon - 1> steps;
  std::array<Vec<S, 6>, kHorizon> states;
  std::array<Vec<S, 3>, kHorizon - 1> controls;
  FixedHorizonTracker<S, 6, 3, kHorizon> tracker;
  LinearSystem<S, 12, 6> stacked;

  const AllocationScope scope;
  EXPECT_EQ((make_double_integrator<S, 3>(S(0.01), system)), Status::Ok);
  EXPECT_EQ((make_double_integrator<S, 3>(S(0), system)), Status::InvalidArgument);
  stacked = stack_systems(system, system);
  EXPECT_EQ((factorize_tracking<S, 6, 3>(system, R, Q, steps)), Status::Ok);
  EXPECT_EQ((update_targets<S, 6, 3>(system, q, steps)), Status::Ok);
  EXPECT_EQ((roll_out<S, 6, 3>(system, x0, steps, states, controls)), Status::Ok);
  EXPECT_EQ(tracker.factorize(system, R, Q), Status::Ok);
  EXPECT_EQ(tracker.update_targets(q), Status::Ok);
  const Vec<S, 3> u = tracker.first_control(x0);
  EXPECT_EQ(tracker.roll_out(x0, states), Status::Ok);
  EXPECT_EQ((factorize_tracking<S, 6, 3>(system, -R, Q, steps)), Status::NotPositiveDefinite);
  EXPECT_EQ(scope.allocations(), 0U);
  EXPECT_TRUE(u.allFinite());
  EXPECT_TRUE(stacked.A.allFinite());
}

TYPED_TEST(NoAllocation, KinematicsAndInverseKinematics) {
  using S = TypeParam;
  const Vec<S, 7> q =
      (Vec<S, 7>() << S(0.1), S(-0.6), S(0.2), S(-2.0), S(0.1), S(1.6), S(0.7)).finished();
  const Vec<S, 7> start = q + Vec<S, 7>::Constant(S(0.2));
  const std::array<S, 5> torso{S(0.1), S(0), S(0), S(0), S(0)};
  SerialChain<S, 7> chain;
  RigidTransform<S> pose;
  RigidTransform<S> torso_end;
  Mat<S, 6, 7> jacobian;
  IkResult<S, 7> result;
  IkOptions<S, 7> options;
  options.use_posture = true;
  options.posture = q;
  options.position_tolerance = S(1e-5);

  const AllocationScope scope;
  EXPECT_EQ(curi::make_arm_chain<S>(curi::Side::Right, {}, curi::ArmMount::V2, curi::Tool::HandTcp,
                                    chain),
            Status::Ok);
  EXPECT_EQ(fold_joints<S>(curi::kTorso, torso, torso_end), Status::Ok);
  EXPECT_EQ((build_serial_chain<S, 7>(torso_end, curi::kRightArm, {}, chain)), Status::Ok);
  EXPECT_EQ(forward_kinematics(chain, q, pose, &jacobian), Status::Ok);
  EXPECT_EQ(
      solve_ik(chain, IkTarget<S>::posed(pose.translation, pose.rotation), start, options, result),
      Status::Ok);
  EXPECT_EQ(solve_ik(chain, IkTarget<S>::at(Vec<S, 3>::Constant(S(5))), start, options, result),
            Status::Unreachable);
  EXPECT_EQ(scope.allocations(), 0U);
}

// Reading and validating a blob, binding its models to a task, and evaluating references: what
// the runtime does at task start and in every cycle.
TYPED_TEST(NoAllocation, BlobReadingBindingAndReferences) {
  using S = TypeParam;
  const std::vector<std::byte> blob = testing::golden_model_blob();
  std::vector<std::byte> corrupt = blob;
  corrupt[200] ^= std::byte{0x40};
  auto model = std::make_unique<BimanualModel<S, 3, 8, 4>>();
  TaskParameters<S, 3> task;
  task.start = {TaskFrame<S, 3>::at({S(0.4), S(0.3), S(1)}),
                TaskFrame<S, 3>::at({S(0.4), S(-0.3), S(1)})};
  task.end = {TaskFrame<S, 3>::at({S(0.6), S(0.1), S(1.1)}),
              TaskFrame<S, 3>::at({S(0.6), S(-0.1), S(1.1)})};
  task.objects[1] = TaskFrame<S, 3>::at({S(0.5), S(0), S(0.9)});
  task.object_count = 2;
  std::array<TaskFrame<S, 3>, 4> frames;
  auto reference = std::make_unique<PhaseReference<S, 3, 8, 4>>();
  PhaseWeights<S, 8> w;
  Vec<S, 6> mean = Vec<S, 6>::Zero();
  Mat<S, 6, 6> q;
  Mat<S, 12, 12> qx;
  Vec<S, 12> infox;

  const AllocationScope scope;
  EXPECT_EQ((read_model_blob<S, 3, 8, 4>(corrupt, *model).status), Status::BadChecksum);
  EXPECT_EQ((read_model_blob<S, 3, 8, 4>(blob, *model).status), Status::Ok);
  EXPECT_EQ(resolve_frames(task, Arm::Left, model->of(Arm::Left), frames), Status::Ok);
  EXPECT_EQ(reference->bind(model->of(Arm::Left), {frames.data(), model->of(Arm::Left).frames},
                            model->tracking.min_precision, model->tracking.max_precision),
            Status::Ok);
  EXPECT_EQ(reference->weights_at(S(0.3), w), Status::Ok);
  mean = reference->mean(w, task.start[1].origin);
  EXPECT_EQ(reference->precision(w, q), Status::Ok);
  EXPECT_EQ(
      (coordinated_tracking_target<S, 6>(q, q * mean, q, q * mean, q, q * mean, S(3), qx, infox)),
      Status::Ok);
  EXPECT_EQ(scope.allocations(), 0U);
  EXPECT_TRUE(mean.allFinite());
}

TYPED_TEST(NoAllocation, PoseBlobReading) {
  using S = TypeParam;
  const std::vector<std::byte> blob = testing::golden_model_blob("model_v2_pose");
  auto model = std::make_unique<BimanualPoseModel<S, 8, 4>>();
  const AllocationScope scope;
  EXPECT_EQ(read_model_blob(blob, *model).status, Status::Ok);
  EXPECT_EQ(scope.allocations(), 0U);
  EXPECT_EQ(model->arm[1].chart.components, 3U);
}

}  // namespace
}  // namespace birp
