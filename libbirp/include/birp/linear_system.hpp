#pragma once

#include <cmath>

#include <birp/linear_algebra.hpp>

namespace birp {

// x_{t+1} = A x_t + B u_t.
template <typename S, int Nx, int Nu>
struct LinearSystem {
  static constexpr int kState = Nx;
  static constexpr int kControl = Nu;
  Mat<S, Nx, Nx> A = Mat<S, Nx, Nx>::Identity();
  Mat<S, Nx, Nu> B = Mat<S, Nx, Nu>::Zero();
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
  return out;
}

}  // namespace birp
