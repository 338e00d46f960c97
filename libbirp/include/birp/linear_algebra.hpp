#pragma once

// Fixed-size Eigen vocabulary shared by every libbirp header, and the Cholesky factorisation that
// every solve goes through. It is our own rather than Eigen::LLT: fixed-size loops that never
// touch Eigen's blocked solvers (which link malloc into microcontroller images) and that compile
// in a fraction of the time.

#include <cmath>

#include <Eigen/Core>

#include <birp/status.hpp>

namespace birp {

template <typename S, int Rows, int Cols>
using Mat = Eigen::Matrix<S, Rows, Cols>;
template <typename S, int N>
using Vec = Eigen::Matrix<S, N, 1>;

// Eigen counts in int, std::array in std::size_t: the capacity of an array sized by a dimension.
template <int N>
inline constexpr std::size_t kSlots = static_cast<std::size_t>(N);

// Replaces m by its symmetric part; Riccati and covariance updates drift asymmetric by round-off.
template <typename S, int N>
void symmetrize(Mat<S, N, N>& m) {
  for (int j = 0; j < N; ++j) {
    for (int i = j + 1; i < N; ++i)
      m(i, j) = m(j, i) = S(0.5) * (m(i, j) + m(j, i));
  }
}

// Loops rather than Eigen's unrolled expressions, which took 948 B of text for 6 x 6 on the
// Cortex-M4F. A NaN anywhere makes the matrix not symmetric.
template <typename S, int N>
[[nodiscard]] bool is_symmetric(const Mat<S, N, N>& m) {
  S scale = S(1);
  S asymmetry = S(0);
  for (int i = 0; i < N; ++i) {
    for (int j = 0; j < N; ++j) {
      const S magnitude = std::abs(m(i, j));
      if (std::isnan(magnitude)) return false;
      const S difference = std::abs(m(i, j) - m(j, i));
      if (magnitude > scale) scale = magnitude;
      if (difference > asymmetry) asymmetry = difference;
    }
  }
  return asymmetry <= S(64) * Eigen::NumTraits<S>::epsilon() * scale;
}

// M = L L^T for a symmetric positive definite M (its lower triangle is read).
template <typename S, int N>
class Cholesky {
 public:
  // Fails on non-finite input, and when a pivot loses all its significant digits to
  // cancellation (the matrix is singular to working precision, or indefinite).
  [[nodiscard]] Status compute(const Mat<S, N, N>& m) {
    valid_ = false;
    if (!m.allFinite()) return Status::NonFinite;
    for (int j = 0; j < N; ++j) {
      S pivot = m(j, j);
      for (int k = 0; k < j; ++k)
        pivot -= lower_(j, k) * lower_(j, k);
      if (!(pivot > Eigen::NumTraits<S>::epsilon() * m(j, j)) || !(pivot > S(0))) {
        return Status::NotPositiveDefinite;
      }
      lower_(j, j) = std::sqrt(pivot);
      inverse_diagonal_[j] = S(1) / lower_(j, j);  // one division per pivot, not per entry
      for (int i = j + 1; i < N; ++i) {
        S v = m(i, j);
        for (int k = 0; k < j; ++k)
          v -= lower_(i, k) * lower_(j, k);
        lower_(i, j) = v * inverse_diagonal_[j];
      }
      for (int i = 0; i < j; ++i)
        lower_(i, j) = S(0);
    }
    valid_ = true;
    return Status::Ok;
  }

  // L^-1 X (forward substitution, all columns at once); L^-1 b whitens b (its squared norm is
  // b^T M^-1 b).
  template <int C>
  [[nodiscard]] Mat<S, N, C> solve_lower(const Mat<S, N, C>& rhs) const {
    Mat<S, N, C> y = rhs;
    for (int i = 0; i < N; ++i) {
      for (int k = 0; k < i; ++k)
        y.row(i) -= lower_(i, k) * y.row(k);
      y.row(i) *= inverse_diagonal_[i];
    }
    return y;
  }

  // L^-T X (backward substitution).
  template <int C>
  [[nodiscard]] Mat<S, N, C> solve_upper(const Mat<S, N, C>& rhs) const {
    Mat<S, N, C> x = rhs;
    for (int i = N - 1; i >= 0; --i) {
      for (int k = i + 1; k < N; ++k)
        x.row(i) -= lower_(k, i) * x.row(k);
      x.row(i) *= inverse_diagonal_[i];
    }
    return x;
  }

  // M^-1 X.
  template <int C>
  [[nodiscard]] Mat<S, N, C> solve(const Mat<S, N, C>& rhs) const {
    return solve_upper<C>(solve_lower<C>(rhs));
  }

  // The same for a vector (or a vector expression).
  [[nodiscard]] Vec<S, N> solve_lower(const Vec<S, N>& b) const { return solve_lower<1>(b); }
  [[nodiscard]] Vec<S, N> solve_upper(const Vec<S, N>& b) const { return solve_upper<1>(b); }
  [[nodiscard]] Vec<S, N> solve(const Vec<S, N>& b) const { return solve<1>(b); }

  // L^-1, lower triangular (forward substitution below the diagonal only).
  [[nodiscard]] Mat<S, N, N> lower_inverse() const {
    Mat<S, N, N> l_inverse = Mat<S, N, N>::Zero();
    for (int c = 0; c < N; ++c) {
      l_inverse(c, c) = inverse_diagonal_[c];
      for (int i = c + 1; i < N; ++i) {
        S v = S(0);
        for (int k = c; k < i; ++k)
          v -= lower_(i, k) * l_inverse(k, c);
        l_inverse(i, c) = v * inverse_diagonal_[i];
      }
    }
    return l_inverse;
  }

  // M^-1 = L^-T L^-1, for a caller that needs the factor too (invert_positive_definite when
  // only the inverse is wanted).
  [[nodiscard]] Mat<S, N, N> inverse() const {
    const Mat<S, N, N> l_inverse = lower_inverse();
    Mat<S, N, N> out = l_inverse.transpose() * l_inverse;
    symmetrize(out);
    return out;
  }

  [[nodiscard]] S log_determinant() const {
    S sum = S(0);
    for (int i = 0; i < N; ++i)
      sum += std::log(lower_(i, i));
    return S(2) * sum;
  }

  [[nodiscard]] bool valid() const { return valid_; }
  [[nodiscard]] const Mat<S, N, N>& lower() const { return lower_; }

 private:
  Mat<S, N, N> lower_ = Mat<S, N, N>::Zero();
  Vec<S, N> inverse_diagonal_ = Vec<S, N>::Zero();  // 1 / L_ii
  bool valid_ = false;
};

// M^-1 of a symmetric positive-definite M by the sweep operator (symmetric Gauss-Jordan
// elimination without pivoting, which positive definiteness makes safe: the pivots are those of
// M's LDL^T). Sweeping every index turns M into -M^-1. Where only the inverse is wanted this
// beats factor-then-invert: one division per pivot and no square root, and each pivot's work is
// one rank-one update of a matrix held in registers, so the chain of dependent operations is N
// divisions long, not N square roots and two triangular sweeps (a tracking precision, once per
// horizon step on the robot: 2.5x faster at 6 x 6). M must be symmetric: both triangles are
// read. Fails like Cholesky::compute, and on an inverse too large to represent.
template <typename S, int N>
[[nodiscard]] Status invert_positive_definite(const Mat<S, N, N>& m, Mat<S, N, N>& out) {
  if (!m.allFinite()) return Status::NonFinite;
  Mat<S, N, N> swept = m;
  for (int k = 0; k < N; ++k) {
    const S pivot = swept(k, k);  // the Schur complement's, after sweeping the first k
    if (!(pivot > Eigen::NumTraits<S>::epsilon() * m(k, k)) || !(pivot > S(0))) {
      return Status::NotPositiveDefinite;
    }
    const S inverse_pivot = S(1) / pivot;
    const Vec<S, N> column = swept.col(k);
    const Vec<S, N> scaled = column * inverse_pivot;
    swept.noalias() -= column * scaled.transpose();
    swept.col(k) = scaled;
    swept.row(k) = scaled.transpose();
    swept(k, k) = -inverse_pivot;
  }
  out = -swept;
  symmetrize(out);
  return out.allFinite() ? Status::Ok : Status::NonFinite;
}

// Symmetric positive semidefinite to round-off (a precision may be singular, e.g. a velocity
// that is not tracked): M + tol I has a Cholesky factor.
template <typename S, int N>
[[nodiscard]] Status check_psd(const Mat<S, N, N>& m) {
  if (!m.allFinite()) return Status::NonFinite;
  if (!is_symmetric<S, N>(m)) return Status::NotPositiveDefinite;
  const S scale = m.cwiseAbs().maxCoeff();
  const S tolerance = S(64) * Eigen::NumTraits<S>::epsilon() * (scale > S(1) ? scale : S(1));
  Cholesky<S, N> factor;
  return is_ok(factor.compute(m + tolerance * Mat<S, N, N>::Identity()))
             ? Status::Ok
             : Status::NotPositiveDefinite;
}

}  // namespace birp
