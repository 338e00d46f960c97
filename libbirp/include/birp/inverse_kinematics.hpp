#pragma once

#include <birp/serial_chain.hpp>

namespace birp {

// A tool position, and optionally an orientation, in the chain's root frame. Make one with at()
// or posed(): in an aggregate initialiser, `{}` for the orientation default-constructs the Eigen
// matrix, which leaves it uninitialised (garbage solve_ik rightly rejects as non-finite, now and
// then).
template <typename S>
struct IkTarget {
  Vec<S, 3> position = Vec<S, 3>::Zero();
  Mat<S, 3, 3> orientation = Mat<S, 3, 3>::Identity();
  bool constrain_orientation = false;

  // The position only; the orientation left free.
  [[nodiscard]] static IkTarget at(const Vec<S, 3>& position) {
    return {position, Mat<S, 3, 3>::Identity(), false};
  }
  // Position and orientation.
  [[nodiscard]] static IkTarget posed(const Vec<S, 3>& position, const Mat<S, 3, 3>& orientation) {
    return {position, orientation, true};
  }
};

template <typename S, int NJ>
struct IkOptions {
  int max_iterations = 100;
  S position_tolerance = S(1e-7);     // m
  S orientation_tolerance = S(1e-6);  // rad
  S orientation_weight = S(0.5);      // m per rad: how orientation errors compare with positions
  S initial_damping = S(1e-2);        // Levenberg-Marquardt lambda, adapted every iteration
  S min_damping = S(1e-6);            // keeps J J^T + lambda^2 I factorisable at singularities
  S max_damping = S(1e3);             // above this, no step reduces the error: give up
  S posture_gain = S(0.2);            // pull towards `posture` in the task's null space
  S max_joint_step = S(0.2);          // rad per iteration
  Vec<S, NJ> posture = Vec<S, NJ>::Zero();
  bool use_posture = false;
};

template <typename S, int NJ>
struct IkResult {
  Vec<S, NJ> q = Vec<S, NJ>::Zero();  // the best configuration found, always within limits
  S position_error = S(0);            // m, at q
  S orientation_error = S(0);         // rad, at q (0 when orientation is free)
  int iterations = 0;
};

namespace detail {
template <typename S, int NJ>
struct IkError {
  Vec<S, 6> weighted = Vec<S, 6>::Zero();
  S position = S(0);
  S orientation = S(0);
  S norm = S(0);
};

template <typename S, int NJ>
[[nodiscard]] Status ik_error(const SerialChain<S, NJ>& chain, const IkTarget<S>& target,
                              const IkOptions<S, NJ>& options, const Vec<S, NJ>& q,
                              IkError<S, NJ>& error, Mat<S, 6, NJ>* jacobian) {
  RigidTransform<S> pose;
  if (const Status s = forward_kinematics(chain, q, pose, jacobian); !is_ok(s)) return s;
  const Vec<S, 3> dp = target.position - pose.translation;
  error.weighted.template head<3>() = dp;
  error.position = dp.norm();
  if (target.constrain_orientation) {
    const Vec<S, 3> dr = rotation_vector<S>(target.orientation * pose.rotation.transpose());
    error.weighted.template tail<3>() = options.orientation_weight * dr;
    error.orientation = dr.norm();
  } else {
    error.weighted.template tail<3>().setZero();
    error.orientation = S(0);
  }
  error.norm = error.weighted.norm();
  if (jacobian != nullptr) {
    if (target.constrain_orientation) {
      jacobian->template bottomRows<3>() *= options.orientation_weight;
    } else {
      jacobian->template bottomRows<3>().setZero();
    }
  }
  return std::isfinite(error.norm) ? Status::Ok : Status::NonFinite;
}
}  // namespace detail

// Damped least squares (Levenberg-Marquardt with adaptive damping) with joint limits: each step
// locks the joints that sit on a limit and would be pushed beyond it, and an optional posture
// term acts in the null space of the task. Returns Unreachable, with the closest configuration
// found (within limits), when the tolerance is not met; never returns a non-finite q.
template <typename S, int NJ>
[[nodiscard]] Status solve_ik(const SerialChain<S, NJ>& chain, const IkTarget<S>& target,
                              const Vec<S, NJ>& q_start, const IkOptions<S, NJ>& options,
                              IkResult<S, NJ>& result) {
  if (!target.position.allFinite() || !target.orientation.allFinite() || !q_start.allFinite() ||
      !options.posture.allFinite()) {
    return Status::NonFinite;
  }
  if (options.max_iterations < 1 || !(options.initial_damping > S(0)) ||
      !(options.position_tolerance > S(0)) || !(options.max_joint_step > S(0))) {
    return Status::InvalidArgument;
  }
  Vec<S, NJ> q = q_start.cwiseMax(chain.lower).cwiseMin(chain.upper);
  Mat<S, 6, NJ> jacobian;
  detail::IkError<S, NJ> error;
  if (const Status s = detail::ik_error(chain, target, options, q, error, &jacobian); !is_ok(s)) {
    return s;
  }
  S damping = options.initial_damping;
  const auto converged = [&](const detail::IkError<S, NJ>& e) {
    return e.position <= options.position_tolerance &&
           (!target.constrain_orientation || e.orientation <= options.orientation_tolerance);
  };
  int iteration = 0;
  for (; iteration < options.max_iterations && !converged(error); ++iteration) {
    // Lock joints on a limit that the unconstrained step would push further out.
    Mat<S, 6, NJ> free_jacobian = jacobian;
    const Vec<S, NJ> gradient = jacobian.transpose() * error.weighted;
    for (int i = 0; i < NJ; ++i) {
      const bool at_lower = q[i] <= chain.lower[i] && gradient[i] < S(0);
      const bool at_upper = q[i] >= chain.upper[i] && gradient[i] > S(0);
      if (at_lower || at_upper) free_jacobian.col(i).setZero();
    }
    const Mat<S, 6, 6> normal =
        free_jacobian * free_jacobian.transpose() + (damping * damping) * Mat<S, 6, 6>::Identity();
    Cholesky<S, 6> factor;
    if (!is_ok(factor.compute(normal))) {  // rank lost to round-off: damp more and retry
      damping *= S(4);
      if (damping > options.max_damping) break;
      continue;
    }
    // The step minimises |J dq - e|^2 + damping^2 |dq - pull|: the posture pull (zero without a
    // posture) lives in the task's null space as the damping goes to zero. A posture that
    // stops the error from decreasing is dropped for that iteration rather than stalling it.
    bool accepted = false;
    for (const bool with_posture : {options.use_posture, false}) {
      const Vec<S, NJ> pull = with_posture
                                  ? Vec<S, NJ>(options.posture_gain * (options.posture - q))
                                  : Vec<S, NJ>::Zero();
      Vec<S, NJ> step = pull + free_jacobian.transpose() *
                                   factor.solve(Vec<S, 6>(error.weighted - free_jacobian * pull));
      const S largest = step.cwiseAbs().maxCoeff();
      if (largest > options.max_joint_step) step *= options.max_joint_step / largest;
      const Vec<S, NJ> candidate = (q + step).cwiseMax(chain.lower).cwiseMin(chain.upper);
      detail::IkError<S, NJ> candidate_error;
      Mat<S, 6, NJ> candidate_jacobian;
      if (const Status s = detail::ik_error(chain, target, options, candidate, candidate_error,
                                            &candidate_jacobian);
          !is_ok(s)) {
        return s;
      }
      if (candidate_error.norm < error.norm) {
        q = candidate;
        error = candidate_error;
        jacobian = candidate_jacobian;
        accepted = true;
        break;
      }
      if (!options.use_posture) break;
    }
    if (accepted) {
      damping = damping * S(0.3) > options.min_damping ? damping * S(0.3) : options.min_damping;
    } else {
      damping *= S(4);
      if (damping > options.max_damping) break;  // a local minimum (or a limit) holds us back
    }
  }
  result.q = q;
  result.position_error = error.position;
  result.orientation_error = error.orientation;
  result.iterations = iteration;
  return converged(error) ? Status::Ok : Status::Unreachable;
}

}  // namespace birp
