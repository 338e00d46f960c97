#pragma once

#include <birp/gaussian.hpp>

namespace birp {

// p(y | x) of a joint Gaussian over [x; y] (input first), which is Gaussian regression (GMR) for
// one component: the mean is affine in x and the covariance does not depend on x,
//   E[y | x] = mu_y + Sigma_yx Sigma_xx^-1 (x - mu_x),  Cov = Sigma_yy - Sigma_yx Sigma_xx^-1
//   Sigma_xy.
// Models store this form (method.md section 4): it is all the runtime evaluates per step.
template <typename S, int Ni, int No>
struct AffineConditional {
  Vec<S, No> offset = Vec<S, No>::Zero();  // E[y | x = 0]
  Mat<S, No, Ni> slope = Mat<S, No, Ni>::Zero();
  Mat<S, No, No> covariance = Mat<S, No, No>::Identity();

  [[nodiscard]] Vec<S, No> mean_at(const Vec<S, Ni>& x) const { return offset + slope * x; }
  [[nodiscard]] Vec<S, No> mean_at(S x) const requires(Ni == 1) {
    return offset + slope.col(0) * x;
  }
};

// Conditions on the first Ni dimensions; optionally returns their marginal N(mu_x, Sigma_xx),
// which weighs the component in the mixture (the phase responsibility for Ni = 1).
template <typename S, int Ni, int No>
[[nodiscard]] Status condition_on_input(const Gaussian<S, Ni + No>& joint,
                                        AffineConditional<S, Ni, No>& out,
                                        Gaussian<S, Ni>* input_marginal = nullptr) {
  if (!joint.mean.allFinite()) return Status::NonFinite;
  if (!is_symmetric<S, Ni + No>(joint.covariance)) return Status::NotPositiveDefinite;
  const Mat<S, Ni, Ni> sigma_xx = joint.covariance.template topLeftCorner<Ni, Ni>();
  const Mat<S, Ni, No> sigma_xy = joint.covariance.template topRightCorner<Ni, No>();
  const Mat<S, No, No> sigma_yy = joint.covariance.template bottomRightCorner<No, No>();
  Cholesky<S, Ni> factor;
  if (const Status s = factor.compute(sigma_xx); !is_ok(s)) return s;
  const Mat<S, Ni, No> gain_transposed = factor.solve(sigma_xy);  // Sigma_xx^-1 Sigma_xy
  const Vec<S, Ni> mu_x = joint.mean.template head<Ni>();
  out.slope = gain_transposed.transpose();
  out.offset = joint.mean.template tail<No>() - out.slope * mu_x;
  out.covariance = sigma_yy - out.slope * sigma_xy;
  symmetrize(out.covariance);
  Cholesky<S, No> check;
  if (const Status s = check.compute(out.covariance); !is_ok(s)) return s;
  if (input_marginal != nullptr) *input_marginal = {mu_x, sigma_xx};
  return Status::Ok;
}

}  // namespace birp
