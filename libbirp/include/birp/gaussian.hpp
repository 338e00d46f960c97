#pragma once

#include <cmath>
#include <numbers>

#include <birp/linear_algebra.hpp>

namespace birp {

// N(mean, covariance): the moment form, what models store and plots draw.
template <typename S, int N>
struct Gaussian {
  Vec<S, N> mean = Vec<S, N>::Zero();
  Mat<S, N, N> covariance = Mat<S, N, N>::Identity();
};

// The information form: precision = covariance^-1, information = precision * mean.
// Products of Gaussians are sums in this form.
template <typename S, int N>
struct InformationGaussian {
  Vec<S, N> information = Vec<S, N>::Zero();
  Mat<S, N, N> precision = Mat<S, N, N>::Identity();
};

template <typename S, int N>
[[nodiscard]] Status to_information_form(const Gaussian<S, N>& g, InformationGaussian<S, N>& out) {
  if (!g.mean.allFinite()) return Status::NonFinite;
  Cholesky<S, N> factor;
  if (const Status s = factor.compute(g.covariance); !is_ok(s)) return s;
  out.precision = factor.inverse();
  out.information = factor.solve(g.mean);
  return Status::Ok;
}

template <typename S, int N>
[[nodiscard]] Status to_moment_form(const InformationGaussian<S, N>& g, Gaussian<S, N>& out) {
  if (!g.information.allFinite()) return Status::NonFinite;
  Cholesky<S, N> factor;
  if (const Status s = factor.compute(g.precision); !is_ok(s)) return s;
  out.covariance = factor.inverse();
  out.mean = factor.solve(g.information);
  return Status::Ok;
}

// log N(x | mean, covariance), via the Cholesky factor (log-determinant from its diagonal).
template <typename S, int N>
[[nodiscard]] Status log_density(const Gaussian<S, N>& g, const Vec<S, N>& x, S& out) {
  if (!x.allFinite() || !g.mean.allFinite()) return Status::NonFinite;
  Cholesky<S, N> factor;
  if (const Status s = factor.compute(g.covariance); !is_ok(s)) return s;
  const Vec<S, N> whitened = factor.solve_lower(x - g.mean);
  const S half_log_det = S(0.5) * factor.log_determinant();
  const S log_two_pi = std::log(S(2) * std::numbers::pi_v<S>);
  out = S(-0.5) * (whitened.squaredNorm() + S(N) * log_two_pi) - half_log_det;
  return Status::Ok;
}

}  // namespace birp
