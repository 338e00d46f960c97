#pragma once

#include <array>
#include <cassert>
#include <concepts>
#include <span>

#include <birp/linear_system.hpp>

namespace birp {

// Finite-horizon, time-varying linear quadratic tracking by the backward Riccati recursion.
//
// Problem over T states x_0..x_{T-1} (x_0 given) and T-1 controls:
//   minimise  sum_t (x_t - r_t)^T Q_t (x_t - r_t)  +  sum_t u_t^T R u_t,   x_{t+1} = A x_t + B u_t.
// Targets enter in information form, q_t = Q_t r_t, so that stacked costs (the coordinated
// controller's sum of quadratics) need no inverse. The value function is
// V_t(x) = x^T P_t x - 2 x^T p_t + const, and the optimal control u_t = k_t - K_t x_t.
//
// The work is split in two, as TinyMPC does: factorize() is the quadratic part (P_t, K_t: depends
// on A, B, Q_t, R only) and is cached while the precisions do not change; update_targets() is the
// linear part (p_t, k_t: matrix-vector products only), re-run for every new target sequence.

// H_t = R + B^T P_{t+1} B enters the linear pass inverted: k_t = H_t^-1 B^T p by one small
// product, not a chain of substitutions (the pass runs every control cycle on the robot).
template <typename S, int Nx, int Nu>
struct TrackerStep {
  Mat<S, Nu, Nx> feedback = Mat<S, Nu, Nx>::Zero();         // K_t
  Mat<S, Nu, Nu> hessian_inverse = Mat<S, Nu, Nu>::Zero();  // H_t^-1
  Vec<S, Nu> feedforward = Vec<S, Nu>::Zero();              // k_t
};

// One step of the quadratic part's backward recursion: from the value matrix P = P_{t+1}, the
// step's gains and, in place, P = P_t for the step's Q_t. With H = R + B^T P B and G = B^T P A:
// K = H^-1 G and P_t = Q_t + A^T P A - G^T K (the Schur complement; the Joseph form would cost
// two dense Nx^3 products more and A, B here apply in O(Nx^2)). H is inverted by the sweep, not
// factorised: the step is a serial chain, and square roots and substitutions lengthen it.
// P must be symmetric (a symmetrised precision, or the previous step's P). Inputs are not
// validated here (factorize_tracking does that); a non-positive-definite H or a non-finite P is
// still reported. Lets a caller spread a factorisation over control cycles.
template <typename S, int Nx, int Nu>
[[nodiscard]] Status riccati_step(const LinearSystem<S, Nx, Nu>& system, const Mat<S, Nu, Nu>& R,
                                  const Mat<S, Nx, Nx>& Q, Mat<S, Nx, Nx>& P,
                                  TrackerStep<S, Nx, Nu>& step) {
  assert(matches_integrators(system));
  const Mat<S, Nx, Nx> pa = transition_transpose_times(system, P).transpose();  // P symmetric
  const Mat<S, Nx, Nu> pb = input_transpose_times(system, P).transpose();
  if (const Status s = invert_positive_definite<S, Nu>(R + input_transpose_times(system, pb),
                                                       step.hessian_inverse);
      !is_ok(s)) {
    return s;
  }
  const Mat<S, Nu, Nx> g = input_transpose_times(system, pa);
  step.feedback.noalias() = step.hessian_inverse * g;
  P = Q + transition_transpose_times(system, pa);
  P.noalias() -= g.transpose() * step.feedback;
  symmetrize(P);
  return P.allFinite() ? Status::Ok : Status::NonFinite;
}

// A callable writing Q_t: Status precision_at(std::size_t t, Mat<S, Nx, Nx>& out).
template <typename F, typename S, int Nx>
concept PrecisionSource = requires(F& precision_at, std::size_t t, Mat<S, Nx, Nx>& out) {
  { precision_at(t, out) } -> std::convertible_to<Status>;
};

// Quadratic part over T = steps.size() + 1 precisions, Q_t written by precision_at(t, Q_t) as
// the recursion needs it instead of T of them stored. The caller vouches for them being PSD
// (precisions it made so, e.g. bounded or summed from bounded ones); debug builds check each.
// A system whose integrator_axes does not describe its A and B is refused.
template <typename S, int Nx, int Nu, PrecisionSource<S, Nx> PrecisionAt>
[[nodiscard]] Status factorize_tracking(const LinearSystem<S, Nx, Nu>& system,
                                        const Mat<S, Nu, Nu>& R, PrecisionAt&& precision_at,
                                        std::span<TrackerStep<S, Nx, Nu>> steps) {
  if (steps.empty()) return Status::InvalidArgument;
  if (!system.A.allFinite() || !system.B.allFinite()) return Status::NonFinite;
  if (!matches_integrators(system)) return Status::InvalidArgument;
  if (!is_symmetric<S, Nu>(R)) return Status::NotPositiveDefinite;  // H is inverted whole
  Cholesky<S, Nu> r_factor;
  if (const Status s = r_factor.compute(R); !is_ok(s)) return s;
  Mat<S, Nx, Nx> Q;
  if (const Status s = precision_at(steps.size(), Q); !is_ok(s)) return s;
  assert(is_ok(check_psd<S, Nx>(Q)));
  Mat<S, Nx, Nx> P = Q;
  symmetrize(P);
  for (std::size_t i = steps.size(); i-- > 0;) {
    if (const Status s = precision_at(i, Q); !is_ok(s)) return s;
    assert(is_ok(check_psd<S, Nx>(Q)));
    if (const Status s = riccati_step<S, Nx, Nu>(system, R, Q, P, steps[i]); !is_ok(s)) return s;
  }
  return Status::Ok;
}

// The same with the precisions stored: Q holds T = steps.size() + 1 of them, each checked PSD.
template <typename S, int Nx, int Nu>
[[nodiscard]] Status factorize_tracking(const LinearSystem<S, Nx, Nu>& system,
                                        const Mat<S, Nu, Nu>& R, std::span<const Mat<S, Nx, Nx>> Q,
                                        std::span<TrackerStep<S, Nx, Nu>> steps) {
  if (Q.size() != steps.size() + 1) return Status::InvalidArgument;
  for (const auto& q : Q) {
    if (const Status s = check_psd<S, Nx>(q); !is_ok(s)) return s;
  }
  return factorize_tracking<S, Nx, Nu>(
      system, R,
      [Q](std::size_t t, Mat<S, Nx, Nx>& out) {
        out = Q[t];
        return Status::Ok;
      },
      steps);
}

// p_t = q_t + (A - B K_t)^T p_{t+1} and k_t = H_t^-1 B^T p_{t+1}.
template <typename S, int Nx, int Nu>
[[nodiscard]] Status update_targets(const LinearSystem<S, Nx, Nu>& system,
                                    std::span<const Vec<S, Nx>> q,
                                    std::span<TrackerStep<S, Nx, Nu>> steps) {
  if (steps.empty() || q.size() != steps.size() + 1) return Status::InvalidArgument;
  for (const auto& v : q) {
    if (!v.allFinite()) return Status::NonFinite;
  }
  // Dense matrix-vector products here: at the robot's sizes they unroll into registers, where
  // the blocks' temporaries stall this serial recursion (and at 28 states they are still a
  // small part of a step). Their left operands are column-major copies of the transposes, so
  // that each product is a sum of scaled columns: a transposed operand would make it dot
  // products, whose horizontal additions lengthen the recursion's chain (by 13 % a cycle).
  const Mat<S, Nx, Nx> at = system.A.transpose();
  const Mat<S, Nu, Nx> bt = system.B.transpose();
  Vec<S, Nx> p = q.back();
  for (std::size_t i = steps.size(); i-- > 0;) {
    const Mat<S, Nx, Nu> kt = steps[i].feedback.transpose();
    const Vec<S, Nu> bt_p = bt * p;
    steps[i].feedforward.noalias() = steps[i].hessian_inverse * bt_p;
    Vec<S, Nx> next = q[i];
    next.noalias() += at * p;
    next.noalias() -= kt * bt_p;
    p = next;
  }
  return Status::Ok;
}

// u_t = k_t - K_t x_t.
template <typename S, int Nx, int Nu>
[[nodiscard]] Vec<S, Nu> optimal_control(const TrackerStep<S, Nx, Nu>& step, const Vec<S, Nx>& x) {
  return step.feedforward - step.feedback * x;
}

// The optimal state sequence from x_0: states has T = steps.size() + 1 entries; controls is
// either empty or has steps.size() entries.
template <typename S, int Nx, int Nu>
[[nodiscard]] Status roll_out(const LinearSystem<S, Nx, Nu>& system, const Vec<S, Nx>& x0,
                              std::span<const TrackerStep<S, Nx, Nu>> steps,
                              std::span<Vec<S, Nx>> states, std::span<Vec<S, Nu>> controls) {
  if (states.size() != steps.size() + 1) return Status::InvalidArgument;
  if (!controls.empty() && controls.size() != steps.size()) return Status::InvalidArgument;
  if (!x0.allFinite()) return Status::NonFinite;
  states[0] = x0;
  for (std::size_t i = 0; i < steps.size(); ++i) {
    const Vec<S, Nu> u = optimal_control(steps[i], states[i]);
    if (!controls.empty()) controls[i] = u;
    states[i + 1] = system.A * states[i] + system.B * u;
  }
  return states.back().allFinite() ? Status::Ok : Status::NonFinite;
}

// The same tracker with its workspace inside, for a horizon of at most N states (the runtime's
// fixed capacity). horizon() states are in use after a successful factorize().
template <typename S, int Nx, int Nu, int N>
class FixedHorizonTracker {
  static_assert(N >= 2, "a tracking horizon has at least two states");

 public:
  using Step = TrackerStep<S, Nx, Nu>;

  [[nodiscard]] Status factorize(const LinearSystem<S, Nx, Nu>& system, const Mat<S, Nu, Nu>& R,
                                 std::span<const Mat<S, Nx, Nx>> Q) {
    factorized_ = false;
    if (Q.size() > static_cast<std::size_t>(N)) return Status::CapacityExceeded;
    if (Q.size() < 2) return Status::InvalidArgument;
    system_ = system;
    horizon_ = Q.size();
    if (const Status s = factorize_tracking<S, Nx, Nu>(system, R, Q, active()); !is_ok(s)) {
      return s;
    }
    factorized_ = true;
    return Status::Ok;
  }

  [[nodiscard]] Status update_targets(std::span<const Vec<S, Nx>> q) {
    if (!factorized_) return Status::InvalidArgument;
    return birp::update_targets<S, Nx, Nu>(system_, q, active());
  }

  [[nodiscard]] Vec<S, Nu> first_control(const Vec<S, Nx>& x0) const {
    return optimal_control(steps_[0], x0);
  }

  [[nodiscard]] Status roll_out(const Vec<S, Nx>& x0, std::span<Vec<S, Nx>> states,
                                std::span<Vec<S, Nu>> controls = {}) const {
    if (!factorized_) return Status::InvalidArgument;
    return birp::roll_out<S, Nx, Nu>(system_, x0, {steps_.data(), horizon_ - 1}, states, controls);
  }

  [[nodiscard]] bool factorized() const { return factorized_; }
  [[nodiscard]] std::size_t horizon() const { return horizon_; }
  [[nodiscard]] const Step& step(std::size_t i) const { return steps_[i]; }

 private:
  [[nodiscard]] std::span<Step> active() { return {steps_.data(), horizon_ - 1}; }

  std::array<Step, kSlots<N - 1>> steps_{};
  LinearSystem<S, Nx, Nu> system_{};
  std::size_t horizon_ = 0;
  bool factorized_ = false;
};

}  // namespace birp
