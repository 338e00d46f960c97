#pragma once

#include <birp/inverse_kinematics.hpp>

namespace birp::runtime {

template <typename S, int NJ>
struct JointCommand {
  Vec<S, NJ> targets = Vec<S, NJ>::Zero();
  Vec<S, 3> position = Vec<S, 3>::Zero();  // where the targets put the tool
  bool unreachable = false;                // IK stopped short: the closest feasible targets
  bool limited = false;                    // a position or step limit clipped the IK solution
};

// Turns a Cartesian position target into joint targets the drives may be given this cycle:
// damped-least-squares IK from the previous targets (a few iterations: the target moved by at
// most a cycle's motion), then joint limits with a margin and a per-cycle step limit from the
// joints' velocity limits.
template <typename S, int NJ>
class JointCommander {
 public:
  [[nodiscard]] Status configure(const SerialChain<S, NJ>& chain, const Vec<S, NJ>& rest_posture,
                                 S control_period, S velocity_scale, S limit_margin,
                                 int ik_iterations, S ik_tolerance, S posture_gain) {
    if (!(control_period > S(0)) || !(velocity_scale > S(0)) || !(limit_margin >= S(0)) ||
        ik_iterations < 1 || !(ik_tolerance > S(0)) || !(posture_gain >= S(0))) {
      return Status::InvalidArgument;
    }
    if (!rest_posture.allFinite() || !chain.lower.allFinite() || !chain.upper.allFinite()) {
      return Status::NonFinite;
    }
    chain_ = chain;
    lower_ = chain.lower + Vec<S, NJ>::Constant(limit_margin);
    upper_ = chain.upper - Vec<S, NJ>::Constant(limit_margin);
    if ((lower_.array() > upper_.array()).any()) return Status::InvalidArgument;
    chain_.lower = lower_;
    chain_.upper = upper_;
    max_step_ = velocity_scale * control_period * chain.max_velocity;
    options_.max_iterations = ik_iterations;
    options_.position_tolerance = ik_tolerance;
    options_.use_posture = posture_gain > S(0);
    options_.posture_gain = posture_gain;
    options_.posture = rest_posture.cwiseMax(lower_).cwiseMin(upper_);
    configured_ = true;
    return Status::Ok;
  }

  // The joints the arm is at: the next targets start from here.
  [[nodiscard]] Status reset(const Vec<S, NJ>& q, Vec<S, 3>& tool_position) {
    if (!configured_) return Status::InvalidArgument;
    if (!q.allFinite()) return Status::NonFinite;
    targets_ = q.cwiseMax(lower_).cwiseMin(upper_);
    RigidTransform<S> pose;
    if (const Status s = forward_kinematics(chain_, targets_, pose); !is_ok(s)) return s;
    tool_position = pose.translation;
    return Status::Ok;
  }

  // The targets for a tool position, from the current targets; nothing changes until commit().
  [[nodiscard]] Status command(const Vec<S, 3>& position, JointCommand<S, NJ>& out) const {
    if (!configured_) return Status::InvalidArgument;
    IkResult<S, NJ> ik;
    const Status status = solve_ik(chain_, IkTarget<S>::at(position), targets_, options_, ik);
    if (status != Status::Ok && status != Status::Unreachable) return status;
    out.unreachable = status == Status::Unreachable;
    const Vec<S, NJ> step = (ik.q - targets_).cwiseMax(-max_step_).cwiseMin(max_step_);
    out.limited = (step - (ik.q - targets_)).cwiseAbs().maxCoeff() > S(0);
    out.targets = targets_ + step;
    RigidTransform<S> pose;
    if (const Status s = forward_kinematics(chain_, out.targets, pose); !is_ok(s)) return s;
    out.position = pose.translation;
    return Status::Ok;
  }

  void commit(const JointCommand<S, NJ>& command) { targets_ = command.targets; }

  [[nodiscard]] const Vec<S, NJ>& targets() const { return targets_; }
  [[nodiscard]] const SerialChain<S, NJ>& chain() const { return chain_; }

 private:
  SerialChain<S, NJ> chain_{};
  Vec<S, NJ> lower_;  // limits and steps from configure()
  Vec<S, NJ> upper_;
  Vec<S, NJ> max_step_;
  Vec<S, NJ> targets_ = Vec<S, NJ>::Zero();
  IkOptions<S, NJ> options_{};
  bool configured_ = false;
};

}  // namespace birp::runtime
