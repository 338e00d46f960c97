#include <algorithm>
#include <cmath>
#include <numbers>
#include <offline/tp_gmm.hpp>

#include <Eigen/Cholesky>

#include <birp/quaternion_mean.hpp>

namespace birp::offline {

namespace {

using Eigen::Index;
using Eigen::MatrixXd;
using Eigen::VectorXd;

Index count(std::size_t n) {
  return static_cast<Index>(n);
}

// Buffers of one frame's size, reused across iterations: samples x dimensions temporaries would
// otherwise be allocated and returned to the system several times per component and iteration.
struct Workspace {
  MatrixXd centred;
  MatrixXd weighted;
  MatrixXd chart;
  Eigen::RowVectorXd row;
};

// The Karcher mean's bound. Tighter than ManifoldIteration's default because EM's convergence
// test compares objectives to 1e-12 relative, and looser bases would show as noise there; the
// iteration count is generous because EM's first M-steps see widely spread bins.
constexpr ManifoldIteration<double> kKarcherIteration{1e-10, 100};

// Frame j's data as component k sees it: the data itself without orientation, with it a copy
// whose tangent rows hold Log_{base_kj}(q_jn).
const MatrixXd& in_chart(const std::vector<MatrixXd>& data, const OrientationData& orientation,
                         const TpGmm& model, std::size_t k, std::size_t j, Workspace& ws) {
  if (orientation.samples.empty()) return data[j];
  ws.chart = data[j];
  const Eigen::Quaterniond& base = model.orientation[k][j];
  for (Index c = 0; c < ws.chart.cols(); ++c) {
    ws.chart.block<3, 1>(orientation.row, c) =
        log_at<double>(base, orientation.samples[j][static_cast<std::size_t>(c)]);
  }
  return ws.chart;
}

// log pi_k + sum_j [log N(x_{j,n} | mu_jk, Sigma_jk) - lambda/2 tr(Sigma_jk^-1)]: K x N.
Status log_joint(const TpGmm& model, const std::vector<MatrixXd>& data,
                 const OrientationData& orientation, double regularizer, Workspace& ws,
                 MatrixXd& out) {
  const Index n = data[0].cols();
  const auto dim = static_cast<double>(data[0].rows());
  out.resize(count(model.components()), n);
  for (std::size_t k = 0; k < model.components(); ++k) {
    ws.row.setConstant(n, std::log(model.prior[count(k)]));
    for (std::size_t j = 0; j < data.size(); ++j) {
      const Eigen::LLT<MatrixXd> factor(model.covariance[k][j]);
      if (factor.info() != Eigen::Success) return Status::NotPositiveDefinite;
      ws.centred = in_chart(data, orientation, model, k, j, ws).colwise() - model.mean[k][j];
      factor.matrixL().solveInPlace(ws.centred);  // whitened
      const double log_det = 2.0 * factor.matrixLLT().diagonal().array().log().sum();
      // tr(Sigma^-1) = |L^-1|_F^2
      const double widening =
          regularizer > 0.0
              ? regularizer * factor.matrixL()
                                  .solve(MatrixXd::Identity(factor.rows(), factor.cols()))
                                  .squaredNorm()
              : 0.0;
      ws.row.array() -= 0.5 * (ws.centred.colwise().squaredNorm().array() +
                               dim * std::log(2.0 * std::numbers::pi) + log_det + widening);
    }
    out.row(count(k)) = ws.row;
  }
  return out.hasNaN() ? Status::NonFinite : Status::Ok;  // -inf: a component of prior 0
}

// Log-sum-exp over each column, and the normalised responsibilities in place of the log-joint.
double normalize_columns(MatrixXd& log_joint) {
  double total = 0.0;
  for (Index c = 0; c < log_joint.cols(); ++c) {
    const double largest = log_joint.col(c).maxCoeff();
    log_joint.col(c) = (log_joint.col(c).array() - largest).exp();
    const double sum = log_joint.col(c).sum();
    log_joint.col(c) /= sum;
    total += largest + std::log(sum);
  }
  return total;
}

Status m_step(const std::vector<MatrixXd>& data, const OrientationData& orientation,
              const MatrixXd& responsibility, double regularizer, Workspace& ws, TpGmm& model) {
  const auto n = static_cast<double>(data[0].cols());
  for (std::size_t k = 0; k < model.components(); ++k) {
    const VectorXd w = responsibility.row(count(k)).transpose();
    const double weight = w.sum();
    // An empty component keeps its Gaussians and gets prior 0 (log 0 = -inf is a valid weight).
    model.prior[count(k)] = weight / n;
    if (!(weight > 0.0)) continue;
    for (std::size_t j = 0; j < data.size(); ++j) {
      if (!orientation.samples.empty()) {
        const Status s = quaternion_mean<double>(orientation.samples[j],
                                                 {w.data(), static_cast<std::size_t>(w.size())},
                                                 kKarcherIteration, model.orientation[k][j]);
        if (!is_ok(s)) return s;
      }
      const MatrixXd& chart = in_chart(data, orientation, model, k, j, ws);
      const VectorXd mu = chart * w / weight;
      ws.centred = chart.colwise() - mu;
      ws.weighted = ws.centred * w.asDiagonal();
      MatrixXd sigma = ws.weighted * ws.centred.transpose() / weight;
      sigma.diagonal().array() += regularizer;
      model.mean[k][j] = mu;
      model.covariance[k][j] = 0.5 * (sigma + sigma.transpose());
    }
  }
  return Status::Ok;
}

Status check_orientation(const std::vector<MatrixXd>& data, const OrientationData& orientation) {
  if (orientation.samples.empty()) return Status::Ok;
  if (orientation.samples.size() != data.size() || orientation.row < 1 ||
      orientation.row + 3 > data[0].rows()) {
    return Status::InvalidArgument;
  }
  for (const auto& frame : orientation.samples) {
    if (static_cast<Index>(frame.size()) != data[0].cols()) return Status::InvalidArgument;
    for (const Eigen::Quaterniond& q : frame) {
      if (!q.coeffs().allFinite()) return Status::NonFinite;
      if (std::abs(q.norm() - 1.0) > 1e-6) return Status::InvalidArgument;
    }
  }
  return Status::Ok;
}

Status check_data(const std::vector<MatrixXd>& data, const OrientationData& orientation) {
  if (data.empty() || data[0].rows() < 2 || data[0].cols() < 1) return Status::InvalidArgument;
  for (const MatrixXd& d : data) {
    if (d.rows() != data[0].rows() || d.cols() != data[0].cols()) return Status::InvalidArgument;
    if (!d.allFinite()) return Status::NonFinite;
    if (d.row(0) != data[0].row(0)) return Status::InvalidArgument;  // one phase for all frames
  }
  return check_orientation(data, orientation);
}

}  // namespace

Status tp_gmm_log_likelihood(const TpGmm& model, const std::vector<MatrixXd>& data, double& out,
                             double regularizer, const OrientationData& orientation) {
  if (const Status s = check_data(data, orientation); !is_ok(s)) return s;
  if (model.frames() != data.size() || model.components() == 0) return Status::InvalidArgument;
  if (!orientation.samples.empty()) {
    if (model.orientation.size() != model.components()) return Status::InvalidArgument;
    for (const auto& bases : model.orientation) {
      if (bases.size() != model.frames()) return Status::InvalidArgument;
    }
  }
  MatrixXd joint;
  Workspace ws;
  if (const Status s = log_joint(model, data, orientation, regularizer, ws, joint); !is_ok(s)) {
    return s;
  }
  out = normalize_columns(joint);
  return std::isfinite(out) ? Status::Ok : Status::NonFinite;
}

Status fit_tp_gmm(const std::vector<MatrixXd>& data, const EmOptions& options, TpGmm& model,
                  EmReport& report, const OrientationData& orientation) {
  report = {};
  if (const Status s = check_data(data, orientation); !is_ok(s)) return s;
  if (options.components < 1 || options.max_iterations < 1 || !(options.regularizer >= 0.0) ||
      !(options.tolerance >= 0.0)) {
    return Status::InvalidArgument;
  }
  const auto k_count = static_cast<std::size_t>(options.components);
  const Index n = data[0].cols();
  // Initialisation: component k takes the samples whose phase falls in [k / K, (k + 1) / K).
  MatrixXd responsibility = MatrixXd::Zero(count(k_count), n);
  for (Index c = 0; c < n; ++c) {
    const double s = std::clamp(data[0](0, c), 0.0, 1.0);
    const auto bin =
        std::min(k_count - 1, static_cast<std::size_t>(s * static_cast<double>(k_count)));
    responsibility(count(bin), c) = 1.0;
  }
  for (std::size_t k = 0; k < k_count; ++k) {
    if (responsibility.row(count(k)).sum() < 2.0) return Status::InvalidArgument;
  }
  model.prior = VectorXd::Zero(count(k_count));
  model.mean.assign(k_count, std::vector<VectorXd>(data.size()));
  model.covariance.assign(k_count, std::vector<MatrixXd>(data.size()));
  model.orientation.assign(orientation.samples.empty() ? 0 : k_count,
                           std::vector<Eigen::Quaterniond>(data.size()));
  Workspace ws;
  if (const Status s = m_step(data, orientation, responsibility, options.regularizer, ws, model);
      !is_ok(s)) {
    return s;
  }
  MatrixXd plain;
  for (int iteration = 1;; ++iteration) {
    if (const Status s = log_joint(model, data, orientation, 0.0, ws, plain); !is_ok(s)) return s;
    if (const Status s =
            log_joint(model, data, orientation, options.regularizer, ws, responsibility);
        !is_ok(s)) {
      return s;
    }
    const double log_likelihood = normalize_columns(plain);
    const double objective = normalize_columns(responsibility);
    if (!std::isfinite(log_likelihood) || !std::isfinite(objective)) return Status::NonFinite;
    report.log_likelihood.push_back(log_likelihood);
    report.objective.push_back(objective);
    if (options.progress) options.progress(iteration, log_likelihood);
    if (iteration > 1) {
      const double previous = report.objective[report.objective.size() - 2];
      if (std::abs(objective - previous) <= options.tolerance * std::abs(previous)) {
        report.converged = true;
        return Status::Ok;
      }
    }
    if (iteration == options.max_iterations) return Status::Ok;
    if (const Status s = m_step(data, orientation, responsibility, options.regularizer, ws, model);
        !is_ok(s)) {
      return s;
    }
  }
}

}  // namespace birp::offline
