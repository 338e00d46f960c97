#pragma once

#include <cmath>
#include <type_traits>

#include <birp/linear_algebra.hpp>

namespace birp {

// x_{t+1} = A x_t + B u_t.
//
// integrator_axes > 0 says that A and B are Nu / integrator_axes double integrators of that many
// axes side by side, with time step integrator_step (make_double_integrator and stack_systems
// set it). The tracker then applies A and B by their blocks, O(Nx^2) per step instead of dense
// O(Nx^3) products: on the stacked two-arm system of D = 7 that is most of the Riccati step.
// Whoever edits A or B by hand sets integrator_axes to 0 (dense); debug builds check it.
template <typename S, int Nx, int Nu>
struct LinearSystem {
  static constexpr int kState = Nx;
  static constexpr int kControl = Nu;
  Mat<S, Nx, Nx> A = Mat<S, Nx, Nx>::Identity();
  Mat<S, Nx, Nu> B = Mat<S, Nx, Nu>::Zero();
  int integrator_axes = 0;
  S integrator_step = S(0);
};

// The exact discretisation of a D-axis double integrator (acceleration input) over dt:
//   state [x; xdot],  A = [[I, dt I], [0, I]],  B = [[dt^2/2 I], [dt I]].
template <typename S, int D>
[[nodiscard]] Status make_double_integrator(S dt, LinearSystem<S, 2 * D, D>& out) {
  if (!std::isfinite(dt)) return Status::NonFinite;
  if (!(dt > S(0))) return Status::InvalidArgument;
  out.A.setIdentity();
  out.A.template topRightCorner<D, D>() = dt * Mat<S, D, D>::Identity();
  out.B.template topRows<D>() = (S(0.5) * dt * dt) * Mat<S, D, D>::Identity();
  out.B.template bottomRows<D>() = dt * Mat<S, D, D>::Identity();
  out.integrator_axes = D;
  out.integrator_step = dt;
  return Status::Ok;
}

// Two independent systems side by side, state [x_a; x_b] and control [u_a; u_b]: the two arms of
// the coordinated controller.
template <typename S, int Nx, int Nu>
[[nodiscard]] LinearSystem<S, 2 * Nx, 2 * Nu> stack_systems(const LinearSystem<S, Nx, Nu>& a,
                                                            const LinearSystem<S, Nx, Nu>& b) {
  LinearSystem<S, 2 * Nx, 2 * Nu> out;
  out.A.setZero();
  out.B.setZero();
  out.A.template topLeftCorner<Nx, Nx>() = a.A;
  out.A.template bottomRightCorner<Nx, Nx>() = b.A;
  out.B.template topLeftCorner<Nx, Nu>() = a.B;
  out.B.template bottomRightCorner<Nx, Nu>() = b.B;
  if (a.integrator_axes > 0 && a.integrator_axes == b.integrator_axes &&
      a.integrator_step == b.integrator_step) {
    out.integrator_axes = a.integrator_axes;
    out.integrator_step = a.integrator_step;
  }
  return out;
}

// Whether integrator_axes describes A and B exactly (the debug-build check of the block path).
template <typename S, int Nx, int Nu>
[[nodiscard]] bool matches_integrators(const LinearSystem<S, Nx, Nu>& system) {
  const int d = system.integrator_axes;
  if (d == 0) return true;
  if (d < 0 || Nx != 2 * Nu || Nu % d != 0) return false;
  const S dt = system.integrator_step;
  Mat<S, Nx, Nx> A = Mat<S, Nx, Nx>::Zero();
  Mat<S, Nx, Nu> B = Mat<S, Nx, Nu>::Zero();
  for (int i = 0; i < Nu / d; ++i) {
    for (int r = 0; r < d; ++r) {
      const int position = 2 * d * i + r;
      const int velocity = position + d;
      A(position, position) = A(velocity, velocity) = S(1);
      A(position, velocity) = dt;
      B(position, d * i + r) = S(0.5) * dt * dt;
      B(velocity, d * i + r) = dt;
    }
  }
  return A == system.A && B == system.B;
}

// Calls apply(rows, position, velocity, control) over the side-by-side integrators of `axes`
// axes: the first rows of a block of `rows` rows (a compile-time constant, so that the blocks
// are fixed-size Eigen blocks) in the state's positions, its velocities and the control. A whole
// integrator per call for the systems the project builds (one, or two of the same size), an axis
// per call otherwise.
template <int Nu, typename Apply>
EIGEN_ALWAYS_INLINE void for_each_integrator(int axes, Apply apply) {
  if (axes == Nu) {
    apply(std::integral_constant<int, Nu>{}, 0, Nu, 0);
    return;
  }
  if constexpr (Nu % 2 == 0) {
    if (2 * axes == Nu) {
      apply(std::integral_constant<int, Nu / 2>{}, 0, Nu / 2, 0);
      apply(std::integral_constant<int, Nu / 2>{}, Nu, 3 * Nu / 2, Nu / 2);
      return;
    }
  }
  for (int i = 0; i < Nu / axes; ++i) {
    for (int r = 0; r < axes; ++r)
      apply(std::integral_constant<int, 1>{}, 2 * axes * i + r, 2 * axes * i + axes + r,
            axes * i + r);
  }
}

// A^T X.
// Always inlined, like Eigen's own small kernels: at the runtime's sizes a call costs more than
// the block operations themselves.
template <typename S, int Nx, int Nu, int C>
[[nodiscard]] EIGEN_ALWAYS_INLINE Mat<S, Nx, C> transition_transpose_times(
    const LinearSystem<S, Nx, Nu>& system, const Mat<S, Nx, C>& x) {
  if (system.integrator_axes == 0) return system.A.transpose() * x;
  Mat<S, Nx, C> out = x;  // A^T = [[I, 0], [dt I, I]] per integrator
  for_each_integrator<Nu>(system.integrator_axes, [&](auto rows, int position, int velocity, int) {
    constexpr int kRows = decltype(rows)::value;
    out.template middleRows<kRows>(velocity) +=
        system.integrator_step * x.template middleRows<kRows>(position);
  });
  return out;
}

// B^T X.
template <typename S, int Nx, int Nu, int C>
[[nodiscard]] EIGEN_ALWAYS_INLINE Mat<S, Nu, C> input_transpose_times(
    const LinearSystem<S, Nx, Nu>& system, const Mat<S, Nx, C>& x) {
  if (system.integrator_axes == 0) return system.B.transpose() * x;
  const S dt = system.integrator_step;
  const S half_dt2 = S(0.5) * dt * dt;        // as make_double_integrator writes B
  Mat<S, Nu, C> out = Mat<S, Nu, C>::Zero();  // B^T = [dt^2/2 I, dt I] per integrator
  for_each_integrator<Nu>(system.integrator_axes, [&](auto rows, int position, int velocity,
                                                      int control) {
    constexpr int kRows = decltype(rows)::value;
    out.template middleRows<kRows>(control) = half_dt2 * x.template middleRows<kRows>(position) +
                                              dt * x.template middleRows<kRows>(velocity);
  });
  return out;
}

}  // namespace birp
