#pragma once

// Seeded generators of the random matrices the property tests use.

#include <random>

#include <Eigen/Geometry>

#include <birp/linear_algebra.hpp>

namespace birp::testing {

using Rng = std::mt19937_64;

// An index below n, as rng() % n (the stream the seeded tests were written with); the cast keeps
// 32-bit targets, whose size_t is narrower than the engine's result, free of warnings.
template <typename Engine>
[[nodiscard]] std::size_t random_index(Engine& rng, std::size_t n) {
  return static_cast<std::size_t>(rng() % n);
}

template <typename S>
[[nodiscard]] S uniform(Rng& rng, double lo, double hi) {
  return static_cast<S>(std::uniform_real_distribution<double>(lo, hi)(rng));
}

template <typename S, int R, int C>
[[nodiscard]] Mat<S, R, C> random_matrix(Rng& rng, double scale = 1.0) {
  std::normal_distribution<double> normal(0.0, scale);
  Mat<S, R, C> m;
  for (int i = 0; i < R; ++i) {
    for (int j = 0; j < C; ++j)
      m(i, j) = static_cast<S>(normal(rng));
  }
  return m;
}

// A random orthonormal basis: Gram-Schmidt on a Gaussian matrix (Haar-distributed up to signs).
template <int N>
[[nodiscard]] Mat<double, N, N> random_orthonormal(Rng& rng) {
  Mat<double, N, N> q = random_matrix<double, N, N>(rng);
  for (int j = 0; j < N; ++j) {
    for (int k = 0; k < j; ++k)
      q.col(j) -= q.col(k).dot(q.col(j)) * q.col(k);
    q.col(j).normalize();
  }
  return q;
}

// A symmetric positive definite matrix with eigenvalues log-uniform in [lo, hi].
template <typename S, int N>
[[nodiscard]] Mat<S, N, N> random_spd(Rng& rng, double lo, double hi) {
  const Mat<double, N, N> basis = random_orthonormal<N>(rng);
  Vec<double, N> eigenvalues;
  for (int i = 0; i < N; ++i) {
    eigenvalues[i] = std::exp(uniform<double>(rng, std::log(lo), std::log(hi)));
  }
  Mat<double, N, N> spd = basis * eigenvalues.asDiagonal() * basis.transpose();
  spd = 0.5 * (spd + spd.transpose()).eval();
  return spd.template cast<S>();
}

// A uniformly distributed unit quaternion (either sign).
template <typename S>
[[nodiscard]] Eigen::Quaternion<S> random_quaternion(Rng& rng) {
  Eigen::Quaternion<double> q(Eigen::Vector4d(random_matrix<double, 4, 1>(rng)));
  q.normalize();
  return q.template cast<S>();
}

template <typename S>
[[nodiscard]] Mat<S, 3, 3> random_rotation(Rng& rng) {
  return random_quaternion<double>(rng).toRotationMatrix().template cast<S>();
}

// A rotation vector with a uniformly random axis and an angle uniform in [0, max_angle].
template <typename S>
[[nodiscard]] Vec<S, 3> random_rotation_vector(Rng& rng, double max_angle) {
  const Eigen::Vector3d axis = random_matrix<double, 3, 1>(rng).normalized();
  return (uniform<double>(rng, 0.0, max_angle) * axis).template cast<S>();
}

// A rotation in D dimensions (D = 1, 2, 3).
template <typename S, int D>
[[nodiscard]] Mat<S, D, D> random_rotation_d(Rng& rng) {
  if constexpr (D == 3) {
    return random_rotation<S>(rng);
  } else if constexpr (D == 2) {
    return Eigen::Rotation2D<S>(uniform<S>(rng, -3.14159, 3.14159)).toRotationMatrix();
  } else {
    return Mat<S, D, D>::Identity();
  }
}

}  // namespace birp::testing
