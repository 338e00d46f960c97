#include <cmath>
#include <offline/tp_gmm.hpp>
#include <random>

#include <gtest/gtest.h>

#include <birp/unit_quaternion.hpp>

namespace birp::offline {
namespace {

using Eigen::MatrixXd;
using Eigen::Quaterniond;
using Eigen::Vector3d;

constexpr Eigen::Index kOrientationRow = 2;  // rows: [s; y; u (3 chart rows)]

// Two phases of a motion, each with its own orientation: around `first` for s < 1/2 and around
// `first` turned by 120 degrees for s > 1/2, with noise of `noise` rad about random axes and a
// position-like row y that follows the phase. The chart rows hold garbage: EM must overwrite them.
struct OrientedSamples {
  MatrixXd data;
  std::vector<Quaterniond> orientation;
  Quaterniond first;
  Quaterniond second;
};

OrientedSamples two_orientations(int n, double noise, std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  std::normal_distribution<double> normal;
  std::uniform_real_distribution<double> uniform(0.0, 1.0);
  OrientedSamples out;
  out.first = Quaterniond(Eigen::AngleAxisd(0.7, Vector3d(1, 2, 3).normalized()));
  out.second = out.first * Quaterniond(Eigen::AngleAxisd(2.1, Vector3d(0, 1, 1).normalized()));
  out.data = MatrixXd::Constant(5, n, 1e6);
  for (int c = 0; c < n; ++c) {
    const double s = uniform(rng);
    out.data(0, c) = s;
    out.data(1, c) = 2 * s + 0.05 * normal(rng);
    const Vector3d perturbation(noise * normal(rng), noise * normal(rng), noise * normal(rng));
    out.orientation.push_back((s < 0.5 ? out.first : out.second) *
                              quaternion_exp<double>(perturbation));
  }
  return out;
}

EmOptions two_components() {
  EmOptions options;
  options.components = 2;
  options.regularizer = 1e-8;
  options.tolerance = 1e-12;
  return options;
}

double rotation_distance(const Quaterniond& a, const Quaterniond& b) {
  return log_at<double>(a, b).norm();
}

// Each component's mean orientation is the one its half of the phase was recorded around, and
// its chart covariance is the noise's (0.05 rad: variance 2.5e-3 per axis).
TEST(TpGmmOrientation, RecoversEachComponentsOrientationAndSpread) {
  const OrientedSamples samples = two_orientations(4000, 0.05, 1);
  TpGmm model;
  EmReport report;
  ASSERT_EQ(fit_tp_gmm({samples.data}, two_components(), model, report,
                       {kOrientationRow, {samples.orientation}}),
            Status::Ok);
  ASSERT_EQ(model.orientation.size(), 2U);
  EXPECT_LT(rotation_distance(model.orientation[0][0], samples.first), 5e-3);
  EXPECT_LT(rotation_distance(model.orientation[1][0], samples.second), 5e-3);
  for (std::size_t k = 0; k < 2; ++k) {
    const MatrixXd chart = model.covariance[k][0].block(kOrientationRow, kOrientationRow, 3, 3);
    EXPECT_LT((chart - 2.5e-3 * MatrixXd::Identity(3, 3)).norm(), 4e-4) << chart;
    EXPECT_LT(model.mean[k][0].segment(kOrientationRow, 3).norm(), 1e-8);  // centred on its base
    EXPECT_NEAR(model.prior[static_cast<Eigen::Index>(k)], 0.5, 0.03);
  }
  EXPECT_TRUE(report.converged);
  double ll = 0;
  ASSERT_EQ(tp_gmm_log_likelihood(model, {samples.data}, ll, 0.0,
                                  {kOrientationRow, {samples.orientation}}),
            Status::Ok);
  EXPECT_NEAR(ll, report.log_likelihood.back(), 1e-9 * std::abs(ll));
}

// q and -q are one rotation: flipping the sign of any sample changes nothing.
TEST(TpGmmOrientation, IgnoresTheSamplesQuaternionSigns) {
  const OrientedSamples samples = two_orientations(600, 0.1, 2);
  std::vector<Quaterniond> flipped = samples.orientation;
  for (std::size_t c = 0; c < flipped.size(); c += 3)
    flipped[c].coeffs() *= -1;
  TpGmm model;
  TpGmm flipped_model;
  EmReport report;
  ASSERT_EQ(fit_tp_gmm({samples.data}, two_components(), model, report,
                       {kOrientationRow, {samples.orientation}}),
            Status::Ok);
  ASSERT_EQ(fit_tp_gmm({samples.data}, two_components(), flipped_model, report,
                       {kOrientationRow, {flipped}}),
            Status::Ok);
  for (std::size_t k = 0; k < 2; ++k) {
    EXPECT_LT(rotation_distance(model.orientation[k][0], flipped_model.orientation[k][0]), 1e-9);
    EXPECT_LT((model.covariance[k][0] - flipped_model.covariance[k][0]).norm(), 1e-9);
    EXPECT_LT((model.mean[k][0] - flipped_model.mean[k][0]).norm(), 1e-9);
  }
}

// The charts are in each base's own axes: turning every sample by one rotation from the left
// turns the bases with it and leaves means and covariances as they were.
TEST(TpGmmOrientation, TurningEverySampleTurnsOnlyTheBases) {
  const OrientedSamples samples = two_orientations(600, 0.1, 3);
  const Quaterniond turn(Eigen::AngleAxisd(2.5, Vector3d(-1, 0.5, 2).normalized()));
  std::vector<Quaterniond> turned;
  for (const Quaterniond& q : samples.orientation)
    turned.push_back(turn * q);
  TpGmm model;
  TpGmm turned_model;
  EmReport report;
  ASSERT_EQ(fit_tp_gmm({samples.data}, two_components(), model, report,
                       {kOrientationRow, {samples.orientation}}),
            Status::Ok);
  ASSERT_EQ(fit_tp_gmm({samples.data}, two_components(), turned_model, report,
                       {kOrientationRow, {turned}}),
            Status::Ok);
  for (std::size_t k = 0; k < 2; ++k) {
    EXPECT_LT(rotation_distance(turn * model.orientation[k][0], turned_model.orientation[k][0]),
              1e-9);
    EXPECT_LT((model.covariance[k][0] - turned_model.covariance[k][0]).norm(), 1e-9);
    EXPECT_LT((model.mean[k][0] - turned_model.mean[k][0]).norm(), 1e-9);
  }
}

// One orientation throughout: the chart rows are zero, and the fit is the Euclidean one of the
// same data with zeros in those rows.
TEST(TpGmmOrientation, AConstantOrientationGivesTheEuclideanFit) {
  OrientedSamples samples = two_orientations(500, 0.0, 4);
  for (auto& q : samples.orientation)
    q = samples.second;
  MatrixXd euclidean = samples.data;
  euclidean.middleRows(kOrientationRow, 3).setZero();
  EmOptions options = two_components();
  options.regularizer = 1e-4;
  TpGmm model;
  TpGmm reference;
  EmReport report;
  EmReport reference_report;
  ASSERT_EQ(
      fit_tp_gmm({samples.data}, options, model, report, {kOrientationRow, {samples.orientation}}),
      Status::Ok);
  ASSERT_EQ(fit_tp_gmm({euclidean}, options, reference, reference_report), Status::Ok);
  for (std::size_t k = 0; k < 2; ++k) {
    EXPECT_LT(rotation_distance(model.orientation[k][0], samples.second), 1e-12);
    EXPECT_LT((model.mean[k][0] - reference.mean[k][0]).norm(), 1e-10);
    EXPECT_LT((model.covariance[k][0] - reference.covariance[k][0]).norm(), 1e-10);
  }
}

TEST(TpGmmOrientation, RefusesInconsistentOrientations) {
  const OrientedSamples samples = two_orientations(100, 0.1, 5);
  TpGmm model;
  EmReport report;
  const auto fit = [&](const OrientationData& orientation) {
    return fit_tp_gmm({samples.data}, two_components(), model, report, orientation);
  };
  std::vector<Quaterniond> short_track(samples.orientation.begin(), samples.orientation.end() - 1);
  EXPECT_EQ(fit({kOrientationRow, {short_track}}), Status::InvalidArgument);
  EXPECT_EQ(fit({kOrientationRow, {samples.orientation, samples.orientation}}),
            Status::InvalidArgument);  // two frames of orientation, one of data
  EXPECT_EQ(fit({0, {samples.orientation}}), Status::InvalidArgument);  // the phase row
  EXPECT_EQ(fit({3, {samples.orientation}}), Status::InvalidArgument);  // past the last row
  std::vector<Quaterniond> bad = samples.orientation;
  bad[7].coeffs() *= 1.1;
  EXPECT_EQ(fit({kOrientationRow, {bad}}), Status::InvalidArgument);
  bad[7].coeffs()[0] = std::nan("");
  EXPECT_EQ(fit({kOrientationRow, {bad}}), Status::NonFinite);
}

}  // namespace
}  // namespace birp::offline
