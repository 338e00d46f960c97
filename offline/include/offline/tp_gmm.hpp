#pragma once

#include <functional>
#include <offline/defaults.hpp>
#include <vector>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include <birp/status.hpp>

namespace birp::offline {

// A task-parameterized GMM with the phase as first dimension (method.md section 4): K
// components, each a prior and one Gaussian over [s; zeta_j] per frame j.
struct TpGmm {
  Eigen::VectorXd prior;                           // K
  std::vector<std::vector<Eigen::VectorXd>> mean;  // [k][j]
  std::vector<std::vector<Eigen::MatrixXd>> covariance;
  // With orientation (OrientationData): [k][j] the component's mean orientation in frame j, the
  // point whose tangent space its mean and covariance live in. Empty without.
  std::vector<std::vector<Eigen::Quaterniond>> orientation;

  [[nodiscard]] std::size_t components() const { return mean.size(); }
  [[nodiscard]] std::size_t frames() const { return mean.empty() ? 0 : mean[0].size(); }
};

// Orientations observed in the frames, for EM on the manifold (docs/method-notes.md
// "Orientation"). Rows [row, row + 3) of every frame's data are then not data but a chart: for
// component k and frame j, EM puts Log_{base_kj}(q_jn) there, base_kj being the component's mean
// orientation in that frame (the weighted Karcher mean of the M-step). Empty samples: no
// orientation.
struct OrientationData {
  Eigen::Index row = 1;
  std::vector<std::vector<Eigen::Quaterniond>> samples;  // [frame][sample], unit, either sign
};

struct EmOptions {
  int components = kDefaultComponents;
  double regularizer = kDefaultRegularizer;  // lambda, added to every covariance in every M-step
  double tolerance = kDefaultEmTolerance;    // stop: |delta log-likelihood| <= tolerance |log-lik.|
  int max_iterations = kDefaultEmIterations;
  std::function<void(int iteration, double log_likelihood)> progress;  // after every E-step
};

// Per E-step (the last entry is the returned model's): the log-likelihood, and the objective EM
// maximises, which never decreases (see fit_tp_gmm).
struct EmReport {
  std::vector<double> log_likelihood;
  std::vector<double> objective;
  bool converged = false;  // false: stopped by max_iterations
  [[nodiscard]] int iterations() const { return static_cast<int>(log_likelihood.size()); }
};

// Calinon's TP-GMM EM in the log domain (log-sum-exp over components; the product over frames
// of densities in R^((2D+1)P) leaves the range of plain exp). data[j] holds the observations in
// frame j, one column per sample, row 0 the phase in [0, 1]; every frame has the same columns.
// Initialised by splitting the phase into K equal bins; priors are updated.
//
// The M-step adds lambda I to every covariance. That is the exact M-step of the objective
//   sum_n log sum_k pi_k prod_j N(x_jn | mu_jk, Sigma_jk) exp(-lambda/2 tr(Sigma_jk^-1)),
// the log-likelihood of the samples each widened by N(0, lambda I) (the extra factor is
// E_eps log N(x + eps) - log N(x)), when the E-step's responsibilities carry the same factor; so
// this objective never decreases, where the plain log-likelihood may once lambda is not small
// against the data's spread. It equals the log-likelihood at lambda = 0; convergence is judged
// on it.
//
// With orientation, the M-step's mean orientation is the weighted Karcher mean, the mean and
// covariance of all rows are taken in its tangent space. That is the M-step of pbdlib's
// Riemannian GMMs. It is exact for the Euclidean rows but not for the orientation: the Karcher
// mean ignores the covariance's shape and the sphere's curvature, so the objective may fall by a
// little from one iteration to the next (EmReport shows it).
//
// InvalidArgument for inconsistent sizes, fewer samples than a bin needs, or a bad option;
// NonFinite for NaN data; NotPositiveDefinite when a covariance degenerates (only possible with
// regularizer 0); NotConverged when a Karcher mean does not converge.
[[nodiscard]] Status fit_tp_gmm(const std::vector<Eigen::MatrixXd>& data, const EmOptions& options,
                                TpGmm& model, EmReport& report,
                                const OrientationData& orientation = {});

// log p(data | model) summed over samples; with a regularizer, EM's objective instead.
[[nodiscard]] Status tp_gmm_log_likelihood(const TpGmm& model,
                                           const std::vector<Eigen::MatrixXd>& data, double& out,
                                           double regularizer = 0.0,
                                           const OrientationData& orientation = {});

}  // namespace birp::offline
