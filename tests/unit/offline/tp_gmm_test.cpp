#include <array>
#include <cmath>
#include <numbers>
#include <offline/tp_gmm.hpp>
#include <random>

#include <Eigen/Cholesky>
#include <Eigen/Eigenvalues>
#include <gtest/gtest.h>

namespace birp::offline {
namespace {

using Eigen::MatrixXd;
using Eigen::VectorXd;

struct Truth {
  std::vector<double> prior;
  std::vector<VectorXd> mean;  // over [s; y]
  std::vector<MatrixXd> covariance;
};

// A 3-component mixture over [s; y1; y2] whose components sit at phases 1/6, 1/2, 5/6 (the
// equal-bin initialisation starts each near one of them) with correlated s and y.
Truth three_components() {
  Truth t;
  t.prior = {0.3, 0.45, 0.25};
  const double phases[] = {1.0 / 6, 0.5, 5.0 / 6};
  for (int k = 0; k < 3; ++k) {
    VectorXd m(3);
    m << phases[k], 2.0 * k - 1.0, std::sin(3.0 * k);
    MatrixXd a(3, 3);
    a << 0.03, 0, 0,             //
        0.02 * (k + 1), 0.3, 0,  //
        -0.01, 0.1 * k, 0.2;
    t.mean.push_back(m);
    t.covariance.push_back(a * a.transpose());
  }
  return t;
}

MatrixXd sample(const Truth& truth, int n, std::mt19937_64& rng) {
  std::discrete_distribution<int> pick(truth.prior.begin(), truth.prior.end());
  std::normal_distribution<double> normal;
  MatrixXd data(3, n);
  for (int i = 0; i < n; ++i) {
    const auto k = static_cast<std::size_t>(pick(rng));
    const MatrixXd l = Eigen::LLT<MatrixXd>(truth.covariance[k]).matrixL();
    VectorXd z(3);
    for (Eigen::Index d = 0; d < 3; ++d)
      z[d] = normal(rng);
    data.col(i) = truth.mean[k] + l * z;
  }
  return data;
}

TEST(TpGmm, RecoversTheParametersOfAKnownMixtureFromSamples) {
  std::mt19937_64 rng(7);
  const Truth truth = three_components();
  constexpr int kSamples = 6000;
  const MatrixXd data = sample(truth, kSamples, rng);
  EmOptions options;
  options.components = 3;
  options.regularizer = 1e-9;
  TpGmm model;
  EmReport report;
  ASSERT_EQ(fit_tp_gmm({data}, options, model, report), Status::Ok);
  EXPECT_TRUE(report.converged);
  for (std::size_t k = 0; k < 3; ++k) {
    const double n = truth.prior[k] * kSamples;
    // Tolerances are five standard errors of the estimates from n samples: prior
    // sqrt(p (1 - p) / N), mean sigma / sqrt(n), covariance entries sqrt(2 / n) relative to the
    // diagonal scale (the components barely overlap, so EM's estimates are the sample ones).
    EXPECT_NEAR(model.prior[static_cast<Eigen::Index>(k)], truth.prior[k],
                5 * std::sqrt(truth.prior[k] * (1 - truth.prior[k]) / kSamples));
    const VectorXd sd = truth.covariance[k].diagonal().cwiseSqrt();
    const VectorXd mean_error = (model.mean[k][0] - truth.mean[k]).cwiseQuotient(sd);
    EXPECT_LT(mean_error.cwiseAbs().maxCoeff(), 5 / std::sqrt(n)) << "component " << k;
    const MatrixXd scale = sd * sd.transpose();
    const MatrixXd cov_error = (model.covariance[k][0] - truth.covariance[k]).cwiseQuotient(scale);
    EXPECT_LT(cov_error.cwiseAbs().maxCoeff(), 5 * std::sqrt(2 / n)) << "component " << k;
  }
}

// EM is coordinate ascent on its objective (the log-likelihood of the samples widened by the
// regulariser, fit_tp_gmm), so that never decreases: the bound allows round-off only (1e-12
// relative; measured, every step rises). With the regulariser at 1e-4 the plain log-likelihood
// does fall here (by up to 0.3 of about 1500: the phase's spread, 0.03, is only three times the
// regulariser's 0.01), so the plain log-likelihood is checked with a regulariser far below the
// data's spread, where the two coincide.
TEST(TpGmm, LogLikelihoodNeverDecreases) {
  for (std::uint64_t seed = 1; seed <= 5; ++seed) {
    std::mt19937_64 rng(seed);
    Truth truth = three_components();
    const MatrixXd data = sample(truth, 500, rng);
    // A second frame that sees the data shifted and rotated, as TP-GMM frames do.
    const Eigen::Matrix2d rotation =
        Eigen::Rotation2Dd(0.3 * static_cast<double>(seed)).toRotationMatrix();
    MatrixXd second = data;
    second.bottomRows(2) = (rotation * data.bottomRows(2)).colwise() + Eigen::Vector2d(1, -2);
    for (const double regularizer : {1e-4, 1e-10}) {
      EmOptions options;
      options.components = std::array<int, 5>{2, 4, 5, 2, 4}[seed - 1];  // not the 3 clusters'
      options.tolerance = 1e-12;
      options.regularizer = regularizer;
      TpGmm model;
      EmReport report;
      ASSERT_EQ(fit_tp_gmm({data, second}, options, model, report), Status::Ok);
      ASSERT_GT(report.iterations(), 3);
      const auto& checked = regularizer > 1e-6 ? report.objective : report.log_likelihood;
      for (std::size_t i = 1; i < checked.size(); ++i) {
        EXPECT_GE(checked[i] - checked[i - 1], -1e-12 * std::abs(checked[i - 1]))
            << "seed " << seed << ", lambda " << regularizer << ", iteration " << i;
      }
      double ll = 0.0;
      ASSERT_EQ(tp_gmm_log_likelihood(model, {data, second}, ll), Status::Ok);
      EXPECT_NEAR(ll, report.log_likelihood.back(), 1e-9 * std::abs(ll));
      ASSERT_EQ(tp_gmm_log_likelihood(model, {data, second}, ll, regularizer), Status::Ok);
      EXPECT_NEAR(ll, report.objective.back(), 1e-9 * std::abs(ll));
    }
  }
}

TEST(TpGmm, ReportsTheIterationCap) {
  std::mt19937_64 rng(3);
  const MatrixXd data = sample(three_components(), 300, rng);
  EmOptions options;
  options.components = 4;  // 3 would start at the answer and stop at once
  options.max_iterations = 2;
  options.tolerance = 0.0;
  TpGmm model;
  EmReport report;
  ASSERT_EQ(fit_tp_gmm({data}, options, model, report), Status::Ok);
  EXPECT_FALSE(report.converged);
  EXPECT_EQ(report.iterations(), 2);
}

// Seven-dimensional states in six frames: each sample's log-density is a sum over 90 dimensions,
// far below what exp can represent (exp(-746) is 0 in double), so only a log-domain E-step
// can weigh the components.
TEST(TpGmm, WorksInTheLogDomainWherePlainExpUnderflows) {
  std::mt19937_64 rng(11);
  std::normal_distribution<double> normal;
  constexpr int kFrames = 6;
  constexpr int kRows = 15;
  constexpr int kSamples = 400;
  std::vector<MatrixXd> data(kFrames, MatrixXd(kRows, kSamples));
  for (int i = 0; i < kSamples; ++i) {
    const double s = static_cast<double>(i) / (kSamples - 1);
    for (int j = 0; j < kFrames; ++j) {
      data[static_cast<std::size_t>(j)](0, i) = s;
      for (int r = 1; r < kRows; ++r)
        data[static_cast<std::size_t>(j)](r, i) = std::sin(3 * s + r + j) + 0.01 * normal(rng);
    }
  }
  EmOptions options;
  options.components = 4;
  options.regularizer = 1e-8;
  TpGmm model;
  EmReport report;
  ASSERT_EQ(fit_tp_gmm(data, options, model, report), Status::Ok);
  EXPECT_TRUE(std::isfinite(report.log_likelihood.back()));
  EXPECT_NEAR(model.prior.sum(), 1.0, 1e-12);
  // The last sample under the first component (the phases' opposite ends), summed over frames.
  double log_joint = 0.0;
  for (std::size_t j = 0; j < kFrames; ++j) {
    const Eigen::LLT<MatrixXd> factor(model.covariance[0][j]);
    const VectorXd d = data[j].col(kSamples - 1) - model.mean[0][j];
    log_joint -=
        0.5 * (factor.matrixL().solve(d).squaredNorm() + kRows * std::log(2 * std::numbers::pi)) +
        factor.matrixLLT().diagonal().array().log().sum();
  }
  EXPECT_LT(log_joint, -746.0);
  EXPECT_EQ(std::exp(log_joint), 0.0);  // what a plain-exp E-step would have weighed it with
}

TEST(TpGmm, KeepsEveryCovarianceAboveTheRegulariser) {
  std::mt19937_64 rng(5);
  MatrixXd data = sample(three_components(), 200, rng);
  data.row(2).setConstant(0.5);  // a degenerate dimension: only lambda keeps it invertible
  EmOptions options;
  options.components = 3;
  options.regularizer = 1e-4;
  TpGmm model;
  EmReport report;
  ASSERT_EQ(fit_tp_gmm({data}, options, model, report), Status::Ok);
  for (std::size_t k = 0; k < 3; ++k) {
    const Eigen::SelfAdjointEigenSolver<MatrixXd> eig(model.covariance[k][0]);
    EXPECT_GE(eig.eigenvalues().minCoeff(), 1e-4 * (1 - 1e-9));
  }
  options.regularizer = 0.0;
  EXPECT_EQ(fit_tp_gmm({data}, options, model, report), Status::NotPositiveDefinite);
}

TEST(TpGmm, RefusesInconsistentInput) {
  std::mt19937_64 rng(2);
  const MatrixXd data = sample(three_components(), 60, rng);
  TpGmm model;
  EmReport report;
  EmOptions options;
  options.components = 3;
  EXPECT_EQ(fit_tp_gmm({}, options, model, report), Status::InvalidArgument);
  EXPECT_EQ(fit_tp_gmm({data, data.leftCols(10)}, options, model, report), Status::InvalidArgument);
  MatrixXd shifted = data;
  shifted(0, 3) += 0.1;  // frames disagree on the phase
  EXPECT_EQ(fit_tp_gmm({data, shifted}, options, model, report), Status::InvalidArgument);
  MatrixXd bad = data;
  bad(1, 5) = std::nan("");
  EXPECT_EQ(fit_tp_gmm({bad}, options, model, report), Status::NonFinite);
  options.components = 40;  // bins of fewer than two samples
  EXPECT_EQ(fit_tp_gmm({data}, options, model, report), Status::InvalidArgument);
}

}  // namespace
}  // namespace birp::offline
