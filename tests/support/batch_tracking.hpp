#pragma once

// The dense ("batch", lifted) solution of the linear quadratic tracking problem, the oracle the
// Riccati recursion is checked against (method.md section 6; never used by libbirp itself):
//   x = Sx x0 + Su u,  u* = (Su^T Q Su + R)^-1 Su^T (q - Q Sx x0)  with q = Q r stacked.

#include <vector>

#include <Eigen/Dense>
#include <Eigen/Eigenvalues>

namespace birp::testing {

struct BatchTrackingProblem {
  Eigen::MatrixXd A, B, R;         // nx x nx, nx x nu, nu x nu
  std::vector<Eigen::MatrixXd> Q;  // T precisions
  std::vector<Eigen::VectorXd> q;  // T information targets Q_t r_t
  Eigen::VectorXd x0;
};

struct BatchTrackingSolution {
  std::vector<Eigen::VectorXd> states;    // T
  std::vector<Eigen::VectorXd> controls;  // T - 1
  double condition = 0.0;                 // of the normal matrix Su^T Q Su + R
};

inline BatchTrackingSolution solve_batch_tracking(const BatchTrackingProblem& p,
                                                  bool with_condition = false) {
  const auto T = static_cast<Eigen::Index>(p.Q.size());
  const Eigen::Index nx = p.A.rows();
  const Eigen::Index nu = p.B.cols();
  const auto at = [](Eigen::Index i) { return static_cast<std::size_t>(i); };
  // Sx stacks A^t; Su's block (t, s) is A^(t-1-s) B for s < t.
  std::vector<Eigen::MatrixXd> powers{Eigen::MatrixXd::Identity(nx, nx)};
  for (Eigen::Index t = 1; t < T; ++t)
    powers.push_back(p.A * powers.back());
  Eigen::MatrixXd sx(T * nx, nx);
  Eigen::MatrixXd su = Eigen::MatrixXd::Zero(T * nx, (T - 1) * nu);
  for (Eigen::Index t = 0; t < T; ++t) {
    sx.middleRows(t * nx, nx) = powers[at(t)];
    for (Eigen::Index s = 0; s < t; ++s)
      su.block(t * nx, s * nu, nx, nu) = powers[at(t - 1 - s)] * p.B;
  }
  Eigen::MatrixXd normal = Eigen::MatrixXd::Zero((T - 1) * nu, (T - 1) * nu);
  Eigen::VectorXd rhs = Eigen::VectorXd::Zero((T - 1) * nu);
  for (Eigen::Index t = 0; t < T; ++t) {
    const Eigen::MatrixXd rows = su.middleRows(t * nx, nx);
    normal += rows.transpose() * p.Q[at(t)] * rows;
    rhs += rows.transpose() * (p.q[at(t)] - p.Q[at(t)] * powers[at(t)] * p.x0);
  }
  for (Eigen::Index s = 0; s < T - 1; ++s)
    normal.block(s * nu, s * nu, nu, nu) += p.R;
  const Eigen::VectorXd u = normal.ldlt().solve(rhs);
  const Eigen::VectorXd x = sx * p.x0 + su * u;
  BatchTrackingSolution out;
  for (Eigen::Index t = 0; t < T; ++t)
    out.states.emplace_back(x.segment(t * nx, nx));
  for (Eigen::Index s = 0; s < T - 1; ++s)
    out.controls.emplace_back(u.segment(s * nu, nu));
  if (with_condition) {
    const Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> eig(normal, Eigen::EigenvaluesOnly);
    out.condition = eig.eigenvalues().maxCoeff() / eig.eigenvalues().minCoeff();
  }
  return out;
}

}  // namespace birp::testing
