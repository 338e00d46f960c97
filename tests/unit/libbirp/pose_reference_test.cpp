#include <array>
#include <limits>

#include <gtest/gtest.h>

#include <birp/pose_reference.hpp>

#include "../../support/random_problems.hpp"
#include "scalar_types.hpp"

namespace birp {
namespace {

constexpr int K = 3;
constexpr int P = 3;
constexpr int T = kPoseTangent;
using Model = PoseModel<double, K, P>;

// A pose that moves but does not turn (pose_state.hpp: turning frames are approximated).
template <typename S>
PoseState<S> random_frame(testing::Rng& rng) {
  return {testing::random_matrix<S, 3, 1>(rng), testing::random_quaternion<S>(rng),
          testing::random_matrix<S, 3, 1>(rng, 0.1)};
}

// A model of `components` components over the given frames: random GMR means (a few cm and
// tenths of a radian, moving with the phase), correlated covariances. Each base is chosen so that
// the frame (of `frames`, in their order) puts it within 0.3 rad of one world orientation, as a
// fitted model's frames agree on where the hand points.
template <typename S>
PoseModel<S, K, P> random_model(testing::Rng& rng, std::size_t components,
                                const std::vector<FrameKind>& kinds,
                                const std::vector<PoseState<S>>& frames) {
  PoseModel<S, K, P> model;
  model.chart.components = components;
  model.chart.frames = kinds.size();
  const Quaternion<S> hand = testing::random_quaternion<S>(rng);
  for (std::size_t j = 0; j < kinds.size(); ++j)
    model.chart.frame[j] = {kinds[j], 0, kinds[j] == FrameKind::Relative ? S(2) : S(1)};
  for (std::size_t k = 0; k < components; ++k) {
    auto& c = model.chart.component[k];
    c.prior = S(1) / S(components);
    c.phase_mean = (S(k) + S(0.5)) / S(components);
    c.phase_variance = S(0.05);
    for (std::size_t j = 0; j < kinds.size(); ++j) {
      c.in_frame[j].offset = testing::random_matrix<S, T, 1>(rng, 0.1);
      c.in_frame[j].slope = testing::random_matrix<S, T, 1>(rng, 0.1);
      c.in_frame[j].covariance = testing::random_spd<S, T>(rng, 1e-3, 1e-1);
      model.base[k][j] = frames[j].orientation.conjugate() *
                         exp_at<S>(hand, testing::random_rotation_vector<S>(rng, 0.3));
    }
  }
  return model;
}

template <typename S>
double distance(const PoseState<S>& a, const PoseState<S>& b) {
  return static_cast<double>(pose_log(a, b).norm());
}

template <typename S>
class PoseReferenceTest : public ::testing::Test {};
TYPED_TEST_SUITE(PoseReferenceTest, testing::Scalars);

// One component in one frame: the reference is that frame's expert, its GMR mean at the phase
// put into the world, with its covariance turned by the frame.
TYPED_TEST(PoseReferenceTest, OneFrameGivesItsExpertInTheWorld) {
  using S = TypeParam;
  testing::Rng rng(141);
  const std::array<PoseState<S>, 1> frames{random_frame<S>(rng)};
  const auto model = random_model<S>(rng, 1, {FrameKind::Start}, {frames[0]});
  PoseReference<S, K, P> reference;
  ASSERT_EQ(reference.bind(model, frames), Status::Ok);
  PhaseWeights<S, K> w;
  ASSERT_EQ(reference.weights_at(S(0.3), w), Status::Ok);
  PoseGaussian<S> out;
  ASSERT_EQ(reference.mean(w, {}, {}, out), Status::Ok);
  const auto& conditional = model.chart.component[0].in_frame[0];
  const PoseState<S> local =
      pose_exp(PoseState<S>{Vec<S, 3>::Zero(), model.base[0][0]}, conditional.mean_at(S(0.3)));
  EXPECT_LT(distance(pose_to_world(frames[0], local), out.mean), testing::eps_tolerance<S>(1e3));
  const Mat<S, T, T> covariance = pose_tangent_to_world(frames[0], conditional.covariance);
  EXPECT_LT((out.covariance - covariance).norm(),
            testing::eps_tolerance<S>(1e4, covariance.norm()));
}

// Moving the whole task (every frame and the relative one) by a pose moves the reference with
// it, at every phase.
TYPED_TEST(PoseReferenceTest, MovesWithTheWholeTask) {
  using S = TypeParam;
  testing::Rng rng(142);
  for (int trial = 0; trial < 5; ++trial) {
    std::array<PoseState<S>, 3> frames{random_frame<S>(rng), random_frame<S>(rng), {}};
    const PoseState<S> relative = random_frame<S>(rng);
    const auto model =
        random_model<S>(rng, 3, {FrameKind::Start, FrameKind::End, FrameKind::Relative},
                        {frames[0], frames[1], relative});
    const PoseState<S> scene = random_frame<S>(rng);
    std::array<PoseState<S>, 3> moved{
        pose_to_world(scene, frames[0]), pose_to_world(scene, frames[1]), {}};
    PoseReference<S, K, P> reference;
    PoseReference<S, K, P> moved_reference;
    ASSERT_EQ(reference.bind(model, frames), Status::Ok);
    ASSERT_EQ(moved_reference.bind(model, moved), Status::Ok);
    for (const S phase : {S(0), S(0.4), S(1)}) {
      PhaseWeights<S, K> w;
      ASSERT_EQ(reference.weights_at(phase, w), Status::Ok);
      PoseGaussian<S> out;
      PoseGaussian<S> moved_out;
      ASSERT_EQ(reference.mean(w, relative, {}, out), Status::Ok);
      ASSERT_EQ(moved_reference.mean(w, pose_to_world(scene, relative), {}, moved_out), Status::Ok);
      EXPECT_LT(distance(pose_to_world(scene, out.mean), moved_out.mean),
                testing::eps_tolerance<S>(3e4, 1 + out.mean.position.norm()));
    }
  }
}

// With the relative frame alone, the reference seen from it does not depend on where it is or
// how it is turned: the follower keeps its pose relative to the leader's hand.
TYPED_TEST(PoseReferenceTest, KeepsItsPoseRelativeToTheRelativeFrame) {
  using S = TypeParam;
  testing::Rng rng(143);
  const auto model = random_model<S>(rng, 2, {FrameKind::Relative}, {PoseState<S>{}});
  PoseReference<S, K, P> reference;
  ASSERT_EQ(reference.bind(model, std::array<PoseState<S>, 1>{}), Status::Ok);
  PhaseWeights<S, K> w;
  ASSERT_EQ(reference.weights_at(S(0.6), w), Status::Ok);
  PoseGaussian<S> first;
  const PoseState<S> leader = random_frame<S>(rng);
  ASSERT_EQ(reference.mean(w, leader, {}, first), Status::Ok);
  for (int trial = 0; trial < 10; ++trial) {
    const PoseState<S> turned = random_frame<S>(rng);
    PoseGaussian<S> out;
    ASSERT_EQ(reference.mean(w, turned, {}, out), Status::Ok);
    EXPECT_LT(distance(pose_to_frame(leader, first.mean), pose_to_frame(turned, out.mean)),
              testing::eps_tolerance<S>(3e4));
  }
}

TYPED_TEST(PoseReferenceTest, IgnoresTheSignsOfTheModelsOrientations) {
  using S = TypeParam;
  testing::Rng rng(144);
  const std::array<PoseState<S>, 2> frames{random_frame<S>(rng), {}};
  const PoseState<S> relative = random_frame<S>(rng);
  const auto model =
      random_model<S>(rng, 3, {FrameKind::Start, FrameKind::Relative}, {frames[0], relative});
  auto flipped = model;
  for (auto& component : flipped.base)
    component[1].coeffs() *= S(-1);
  PoseReference<S, K, P> reference;
  PoseReference<S, K, P> flipped_reference;
  ASSERT_EQ(reference.bind(model, frames), Status::Ok);
  ASSERT_EQ(flipped_reference.bind(flipped, frames), Status::Ok);
  PhaseWeights<S, K> w;
  ASSERT_EQ(reference.weights_at(S(0.5), w), Status::Ok);
  PoseGaussian<S> out;
  PoseGaussian<S> flipped_out;
  ASSERT_EQ(reference.mean(w, relative, {}, out), Status::Ok);
  ASSERT_EQ(flipped_reference.mean(w, relative, {}, flipped_out), Status::Ok);
  EXPECT_LT(distance(out.mean, flipped_out.mean), testing::eps_tolerance<S>(1e3));
}

TEST(PoseReference, RefusesBadModelsFramesAndWeights) {
  testing::Rng rng(145);
  const std::array<PoseState<double>, 2> frames{random_frame<double>(rng), {}};
  const Model model = random_model<double>(rng, 2, {FrameKind::Start, FrameKind::Relative},
                                           {frames[0], random_frame<double>(rng)});
  PoseReference<double, K, P> reference;
  PhaseWeights<double, K> w;
  PoseGaussian<double> out;
  EXPECT_EQ(reference.weights_at(0.5, w), Status::InvalidArgument);  // not bound
  EXPECT_EQ(reference.mean(w, {}, {}, out), Status::InvalidArgument);
  EXPECT_EQ(reference.bind(model, std::span(frames).first(1)), Status::InvalidArgument);
  Model bad = model;
  bad.chart.component[1].in_frame[0].covariance(0, 0) = -1;
  EXPECT_EQ(reference.bind(bad, frames), Status::NotPositiveDefinite);
  bad = model;
  bad.base[0][1].coeffs()[0] = std::numeric_limits<double>::quiet_NaN();
  EXPECT_EQ(reference.bind(bad, frames), Status::NonFinite);
  std::array<PoseState<double>, 2> bad_frames = frames;
  bad_frames[0].orientation.coeffs() *= 1.01;
  EXPECT_EQ(reference.bind(model, bad_frames), Status::InvalidArgument);
  ASSERT_EQ(reference.bind(model, frames), Status::Ok);
  ASSERT_EQ(reference.weights_at(0.5, w), Status::Ok);
  PoseState<double> leader = random_frame<double>(rng);
  leader.angular_velocity.x() = std::numeric_limits<double>::infinity();
  EXPECT_EQ(reference.mean(w, leader, {}, out), Status::NonFinite);
  leader = random_frame<double>(rng);
  leader.orientation.coeffs() *= 0.9;
  EXPECT_EQ(reference.mean(w, leader, {}, out), Status::InvalidArgument);
  PhaseWeights<double, K> none;
  EXPECT_EQ(reference.mean(none, random_frame<double>(rng), {}, out), Status::InvalidArgument);
}

}  // namespace
}  // namespace birp
