#include <numbers>
#include <vector>

#include <gtest/gtest.h>

#include <birp/coordinated_tracking.hpp>
#include <birp/moment_matched_mixture.hpp>
#include <birp/phase_reference.hpp>
#include <birp/task_parameters.hpp>

#include "../../support/random_problems.hpp"

namespace birp {
namespace {

constexpr int D = 3;
constexpr int N = 2 * D;
constexpr int K = 6;
constexpr int P = 4;
using Model = PhaseModel<double, D, K, P>;

Model random_model(testing::Rng& rng, bool with_relative) {
  Model m;
  m.components = 1 + testing::random_index(rng, K);
  m.frames = 1 + testing::random_index(rng, static_cast<std::size_t>(with_relative ? P - 1 : P));
  for (std::size_t j = 0; j < m.frames; ++j)
    m.frame[j] = {FrameKind::Object, static_cast<std::uint8_t>(j), 1.0};
  if (with_relative)
    m.frame[m.frames++] = {FrameKind::Relative, 0, testing::uniform<double>(rng, 1, 8)};
  double total = 0;
  for (std::size_t k = 0; k < m.components; ++k) {
    auto& c = m.component[k];
    c.prior = testing::uniform<double>(rng, 0.2, 1.0);
    total += c.prior;
    c.phase_mean = testing::uniform<double>(rng, 0, 1);
    c.phase_variance = testing::uniform<double>(rng, 0.005, 0.05);
    for (std::size_t j = 0; j < m.frames; ++j) {
      c.in_frame[j].offset = testing::random_matrix<double, N, 1>(rng);
      c.in_frame[j].slope = testing::random_matrix<double, N, 1>(rng);
      c.in_frame[j].covariance = testing::random_spd<double, N>(rng, 0.01, 1.0);
    }
  }
  for (std::size_t k = 0; k < m.components; ++k)
    m.component[k].prior /= total;
  return m;
}

std::vector<TaskFrame<double, D>> random_frames(testing::Rng& rng, const Model& m) {
  std::vector<TaskFrame<double, D>> frames;
  for (std::size_t j = 0; j < m.frames; ++j) {
    frames.push_back(TaskFrame<double, D>::fixed(testing::random_rotation<double>(rng),
                                                 testing::random_matrix<double, D, 1>(rng)));
  }
  return frames;
}

// The reference from first principles: every expert moved to the world as a Gaussian, the
// products taken one component at a time, the components mixed by moment matching.
struct BruteForce {
  Vec<double, N> mean;
  Mat<double, N, N> within;
};
BruteForce brute_force(const Model& m, const std::vector<TaskFrame<double, D>>& frames, double s,
                       const Vec<double, N>& relative) {
  std::vector<double> h;
  std::vector<Gaussian<double, N>> products;
  for (std::size_t k = 0; k < m.components; ++k) {
    const auto& c = m.component[k];
    std::vector<Expert<double, N>> experts;
    for (std::size_t j = 0; j < m.frames; ++j) {
      TaskFrame<double, D> frame = frames[j];
      if (m.frame[j].kind == FrameKind::Relative) frame.origin = relative;
      const Gaussian<double, N> local{c.in_frame[j].mean_at(s), c.in_frame[j].covariance};
      const Gaussian<double, N> world = to_world(frame, local);
      experts.push_back({world.mean, world.covariance.inverse(), m.frame[j].weight});
    }
    Gaussian<double, N> product;
    EXPECT_EQ((multiply_experts<double, N, P>(experts, product)), Status::Ok);
    products.push_back(product);
    h.push_back(c.prior *
                std::exp(-0.5 * (s - c.phase_mean) * (s - c.phase_mean) / c.phase_variance) /
                std::sqrt(2 * std::numbers::pi * c.phase_variance));
  }
  Gaussian<double, N> mixture;
  BruteForce out;
  EXPECT_EQ((moment_matched_mixture<double, N>(h, products, mixture, &out.within)), Status::Ok);
  out.mean = mixture.mean;
  return out;
}

TEST(PhaseReference, MatchesTheProductsOfExpertsComputedFromFirstPrinciples) {
  testing::Rng rng(91);
  for (int trial = 0; trial < 40; ++trial) {
    const Model m = random_model(rng, trial % 2 == 0);
    auto frames = random_frames(rng, m);
    PhaseReference<double, D, K, P> reference;
    ASSERT_EQ(reference.bind(m, frames, 1e-2, 1e6), Status::Ok);
    EXPECT_EQ(reference.uses_relative_frame(), m.has_frame(FrameKind::Relative));
    for (int step = 0; step < 10; ++step) {
      const double s = testing::uniform<double>(rng, 0, 1);
      const Vec<double, N> relative = testing::random_matrix<double, N, 1>(rng);
      PhaseWeights<double, K> w;
      ASSERT_EQ(reference.weights_at(s, w), Status::Ok);
      const BruteForce expected = brute_force(m, frames, s, relative);
      EXPECT_LT((reference.mean(w, relative) - expected.mean).norm(),
                1e-9 * (1 + expected.mean.norm()))
          << "trial " << trial;
      Mat<double, N, N> q;
      Mat<double, N, N> expected_q;
      ASSERT_EQ(reference.precision(w, q), Status::Ok);
      ASSERT_EQ((bounded_precision<double, N>(expected.within, 1e-2, 1e6, expected_q)), Status::Ok);
      EXPECT_LT((q - expected_q).norm(), 1e-8 * expected_q.norm()) << "trial " << trial;
    }
  }
}

// Q depends on the phase only: moving the relative frame changes the mean, never Q.
TEST(PhaseReference, PrecisionDoesNotDependOnTheRelativeFrame) {
  testing::Rng rng(92);
  const Model m = random_model(rng, true);
  const auto frames = random_frames(rng, m);
  PhaseReference<double, D, K, P> reference;
  ASSERT_EQ(reference.bind(m, frames, 1e-2, 1e6), Status::Ok);
  PhaseWeights<double, K> w;
  ASSERT_EQ(reference.weights_at(0.4, w), Status::Ok);
  const Vec<double, N> a = testing::random_matrix<double, N, 1>(rng);
  const Vec<double, N> b = testing::random_matrix<double, N, 1>(rng);
  EXPECT_GT((reference.mean(w, a) - reference.mean(w, b)).norm(), 1e-3);
  EXPECT_EQ(brute_force(m, frames, 0.4, a).within, brute_force(m, frames, 0.4, b).within);
}

TEST(PhaseReference, ClampsThePhaseAndRefusesBadInput) {
  testing::Rng rng(93);
  Model m = random_model(rng, true);
  const auto frames = random_frames(rng, m);
  PhaseReference<double, D, K, P> reference;
  PhaseWeights<double, K> w;
  EXPECT_EQ(reference.weights_at(0.5, w), Status::InvalidArgument);  // not bound
  ASSERT_EQ(reference.bind(m, frames, 1e-2, 1e6), Status::Ok);
  ASSERT_EQ(reference.weights_at(1.7, w), Status::Ok);
  EXPECT_EQ(w.phase, 1.0);
  EXPECT_EQ(reference.weights_at(std::numeric_limits<double>::quiet_NaN(), w), Status::NonFinite);

  Model bad = m;
  bad.component[0].in_frame[0].covariance(0, 0) = -1;
  EXPECT_EQ(reference.bind(bad, frames, 1e-2, 1e6), Status::NotPositiveDefinite);
  EXPECT_FALSE(reference.bound());
  bad = m;
  bad.frame[0].kind = FrameKind::Relative;  // a second relative frame
  EXPECT_EQ(reference.bind(bad, frames, 1e-2, 1e6), Status::InvalidArgument);
  bad = m;
  bad.components = 0;
  EXPECT_EQ(reference.bind(bad, frames, 1e-2, 1e6), Status::InvalidArgument);
  auto bad_frames = frames;
  bad_frames[0].origin[1] = std::numeric_limits<double>::infinity();
  EXPECT_EQ(reference.bind(m, bad_frames, 1e-2, 1e6), Status::NonFinite);
  EXPECT_EQ(reference.bind(m, std::span(frames).first(1), 1e-2, 1e6), Status::InvalidArgument);
}

TEST(TaskParameters, ResolvesEveryFixedFrameKind) {
  TaskParameters<double, D> task;
  task.start = {TaskFrame<double, D>::at({1, 0, 0}), TaskFrame<double, D>::at({-1, 0, 0})};
  task.end = {TaskFrame<double, D>::at({2, 1, 0}), TaskFrame<double, D>::at({0, 1, 0})};
  task.objects[0] = TaskFrame<double, D>::at({5, 5, 5});
  task.object_count = 1;
  TaskFrame<double, D> f;
  ASSERT_EQ(fixed_frame(task, Arm::Right, {FrameKind::Start, 0, 1.0}, f), Status::Ok);
  EXPECT_EQ((f.origin.head<3>()), (Vec<double, 3>(-1, 0, 0)));
  ASSERT_EQ(fixed_frame(task, Arm::Left, {FrameKind::End, 0, 1.0}, f), Status::Ok);
  EXPECT_EQ((f.origin.head<3>()), (Vec<double, 3>(2, 1, 0)));
  ASSERT_EQ(fixed_frame(task, Arm::Left, {FrameKind::RelativeStart, 0, 1.0}, f), Status::Ok);
  EXPECT_EQ((f.origin.head<3>()), (Vec<double, 3>(2, 0, 0)));
  ASSERT_EQ(fixed_frame(task, Arm::Left, {FrameKind::RelativeEnd, 0, 1.0}, f), Status::Ok);
  EXPECT_EQ((f.origin.head<3>()), (Vec<double, 3>(2, 0, 0)));
  ASSERT_EQ(fixed_frame(task, Arm::Left, {FrameKind::Object, 0, 1.0}, f), Status::Ok);
  EXPECT_EQ((f.origin.head<3>()), (Vec<double, 3>(5, 5, 5)));
  EXPECT_EQ(fixed_frame(task, Arm::Left, {FrameKind::Object, 1, 1.0}, f), Status::InvalidArgument);
  EXPECT_EQ(fixed_frame(task, Arm::Left, {FrameKind::Relative, 0, 1.0}, f),
            Status::InvalidArgument);
}

// The stacked cost equals the three quadratics summed, for any stacked state.
TEST(CoordinatedTracking, StackedCostEqualsTheSumOfTheThreeCosts) {
  testing::Rng rng(94);
  const Mat<double, N, N> ql = testing::random_spd<double, N>(rng, 0.1, 10);
  const Mat<double, N, N> qr = testing::random_spd<double, N>(rng, 0.1, 10);
  const Mat<double, N, N> qc = testing::random_spd<double, N>(rng, 0.1, 10);
  const Vec<double, N> ml = testing::random_matrix<double, N, 1>(rng);
  const Vec<double, N> mr = testing::random_matrix<double, N, 1>(rng);
  const Vec<double, N> mc = testing::random_matrix<double, N, 1>(rng);
  constexpr double kSigma = 7.5;
  Mat<double, 2 * N, 2 * N> qx;
  Vec<double, 2 * N> infox;
  ASSERT_EQ((coordinated_tracking_target<double, N>(ql, ql * ml, qr, qr * mr, qc, qc * mc, kSigma,
                                                    qx, infox)),
            Status::Ok);
  for (int trial = 0; trial < 10; ++trial) {
    const Vec<double, 2 * N> x = testing::random_matrix<double, 2 * N, 1>(rng);
    const Vec<double, N> xl = x.head<N>();
    const Vec<double, N> xr = x.tail<N>();
    const double direct = (ml - xl).dot(ql * (ml - xl)) + (mr - xr).dot(qr * (mr - xr)) +
                          kSigma * (mc - (xl - xr)).dot(qc * (mc - (xl - xr)));
    // x^T Q x - 2 x^T q + constant: compare differences between two states (constant cancels).
    const Vec<double, 2 * N> y = testing::random_matrix<double, 2 * N, 1>(rng);
    const Vec<double, N> yl = y.head<N>();
    const Vec<double, N> yr = y.tail<N>();
    const double direct_y = (ml - yl).dot(ql * (ml - yl)) + (mr - yr).dot(qr * (mr - yr)) +
                            kSigma * (mc - (yl - yr)).dot(qc * (mc - (yl - yr)));
    const double stacked = x.dot(qx * x) - 2 * x.dot(infox);
    const double stacked_y = y.dot(qx * y) - 2 * y.dot(infox);
    EXPECT_NEAR(direct - direct_y, stacked - stacked_y, 1e-9 * (1 + std::abs(direct)));
  }
  EXPECT_EQ((coordinated_tracking_target<double, N>(ql, ml, qr, mr, qc, mc, -1.0, qx, infox)),
            Status::InvalidArgument);
}

}  // namespace
}  // namespace birp
