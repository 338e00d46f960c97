#pragma once

#include <array>
#include <runtime/controller_config.hpp>
#include <runtime/cycle_io.hpp>
#include <runtime/horizon_planner.hpp>
#include <runtime/joint_commander.hpp>
#include <runtime/leader_monitor.hpp>
#include <span>

#include <birp/model_blob_reader.hpp>
#include <birp/task_parameters.hpp>

namespace birp::runtime {

// The robot-side controller (method.md section 7). Fixed capacity: K components and P frames
// per model, a horizon of N steps, NJ joints per arm; position-only (D = 3). Everything that does
// not change during a task is prepared by configure(); cycle() then never allocates, blocks,
// throws or prints, and reports its own compute time when given a clock.
//
// Per cycle in leader-follower mode: supervise the leader's pose (staleness, jumps, NaN) ->
// advance the phase -> reference over the horizon with the relative frame at the leader
// (predicted at constant velocity) and, for a model fitted with ctrl or all, the relative-motion
// cost coupling the follower to it -> Riccati (quadratic part cached between phase-grid steps,
// linear terms every cycle) -> first control -> next Cartesian state -> IK -> joint limits and
// per-cycle steps. Synergistic mode runs both arms, each relative to the other's latest planned
// motion over the window (one Gauss-Seidel sweep per cycle). Tracking mode follows given
// motions.
//
// Objects are large (a model, two planners): give them static storage.
template <typename S, int K, int P, int N, int NJ>
class Controller {
 public:
  static constexpr int D = 3;
  static constexpr int Nx = 2 * D;
  using Model = BimanualModel<S, D, K, P>;
  using Task = TaskParameters<S, D>;
  using Config = ControllerConfig<S, NJ>;
  using Chains = std::array<SerialChain<S, NJ>, 2>;
  using State = Vec<S, Nx>;
  using Clock = std::uint64_t (*)();  // monotonic nanoseconds

  // Leader-follower or synergistic: validates the blob, binds the models to the task.
  [[nodiscard]] BlobReport configure(std::span<const std::byte> blob, const Task& task,
                                     const Config& config, const Chains& chains) {
    started_ = false;
    configured_ = false;
    if (config.mode == ControlMode::Tracking) return {Status::InvalidArgument, 0, "mode"};
    const BlobReport report = read_model_blob<S, D, K, P>(blob, model_);
    if (!is_ok(report.status)) return report;
    if (const char* refusal = coordination_refusal(config); refusal != nullptr) {
      return {Status::InvalidArgument, 0, refusal};
    }
    if (config.coordination == OnlineCoordination::Independent) {
      for (auto& arm : model_.arm) {
        for (std::size_t j = 0; j < arm.frames; ++j) {
          if (arm.frame[j].kind == FrameKind::Relative) arm.frame[j].weight = S(0);
        }
      }
    }
    const bool coupled = couples(config);
    std::array<TaskFrame<S, D>, kSlots<P>> coupling_frames;
    if (coupled) {
      if (const Status s = resolve_relative_motion_frames(task, model_.relative, coupling_frames);
          !is_ok(s)) {
        return {s, 0, "relative-motion frames"};
      }
    }
    for (const Arm a : {Arm::Left, Arm::Right}) {
      if (!commands(config, a)) continue;
      std::array<TaskFrame<S, D>, kSlots<P>> frames;
      const auto& model = model_.of(a);
      if (const Status s = resolve_frames(task, a, model, frames); !is_ok(s)) {
        return {s, 0, "task frames"};
      }
      HorizonPlanner<S, K, P, N>& planner = planner_[index(a)];
      if (const Status s =
              planner.bind_model(model, {frames.data(), model.frames}, model_.timing,
                                 model_.tracking, config.horizon, config.control_period);
          !is_ok(s)) {
        return {s, 0, "binding the model to the task"};
      }
      if (!coupled) continue;
      if (const Status s =
              planner.couple(model_.relative, {coupling_frames.data(), model_.relative.frames},
                             model_.tracking, a);
          !is_ok(s)) {
        return {s, 0, "binding the relative-motion model to the task"};
      }
    }
    return {finish_configure(config, chains), 0, "configuration"};
  }

  // Tracking mode: both arms follow motions sampled every time_step (the caller keeps the
  // storage alive for the task).
  [[nodiscard]] Status configure_tracking(std::array<std::span<const State>, 2> motions,
                                          S time_step, S control_cost, const Config& config,
                                          const Chains& chains) {
    started_ = false;
    configured_ = false;
    if (config.mode != ControlMode::Tracking) return Status::InvalidArgument;
    Mat<S, Nx, Nx> precision = Mat<S, Nx, Nx>::Zero();
    precision.template topLeftCorner<D, D>().diagonal().setConstant(
        config.tracking_position_precision);
    precision.template bottomRightCorner<D, D>().diagonal().setConstant(
        config.tracking_velocity_precision);
    for (const Arm a : {Arm::Left, Arm::Right}) {
      if (const Status s =
              planner_[index(a)].bind_motion(motions[index(a)], time_step, precision, control_cost,
                                             config.horizon, config.control_period);
          !is_ok(s)) {
        return s;
      }
    }
    return finish_configure(config, chains);
  }

  void set_clock(Clock clock) { clock_ = clock; }

  // The task starts where the arms are: the commanded state is the measured joints' tool
  // position at rest, and the phase clock starts at 0.
  [[nodiscard]] Status start(const CycleInput<S, NJ>& input) {
    started_ = false;
    if (!configured_) return Status::InvalidArgument;
    for (const Arm a : {Arm::Left, Arm::Right}) {
      if (!commands(config_, a)) continue;
      const JointFeedback<S, NJ>& feedback = input.joints[index(a)];
      if (!feedback.valid) return Status::InvalidArgument;
      Vec<S, D> position;
      if (const Status s = commander_[index(a)].reset(feedback.position, position); !is_ok(s)) {
        return s;
      }
      state_[index(a)] = State::Zero();
      state_[index(a)].template head<D>() = position;
      if (const Status s = planner_[index(a)].prime(S(0)); !is_ok(s)) return s;
      planner_[index(a)].hold_plan(S(0), state_[index(a)]);
    }
    leader_.reset();
    phase_time_ = S(0);
    started_ = true;
    return Status::Ok;
  }

  [[nodiscard]] CycleOutput<S, D, NJ> cycle(const CycleInput<S, NJ>& input) {
    const std::uint64_t begin = clock_ != nullptr ? clock_() : 0;
    CycleOutput<S, D, NJ> out;
    if (started_) run(input, out);
    if (clock_ != nullptr) out.compute_ns = clock_() - begin;
    return out;
  }

  [[nodiscard]] bool started() const { return started_; }
  // Whether the configured controller commands arm `a` (the follower, or both arms).
  [[nodiscard]] bool commands(Arm a) const { return configured_ && commands(config_, a); }
  // Whether arm `a` runs the model's relative-motion cost (commanded, as fitted, a ctrl or all
  // model).
  [[nodiscard]] bool coupled(Arm a) const { return commands(a) && planner_[index(a)].coupled(); }
  [[nodiscard]] const Model& model() const { return model_; }

 private:
  [[nodiscard]] static bool commands(const Config& config, Arm a) {
    return config.mode != ControlMode::LeaderFollower || a == config.follower;
  }

  // Whether the follower runs the model's relative-motion cost, coupled to the leader. Only in
  // leader-follower mode: in a synergistic pair each arm coupled to the other's last plan, one
  // sweep per cycle, diverges at the fitted weights (docs/runtime.md, "Coordination"); that needs
  // the stacked two-arm solve.
  [[nodiscard]] bool couples(const Config& config) const {
    return config.mode == ControlMode::LeaderFollower && asks_for_relative_motion(config);
  }

  // Whether `config` asks for the model's relative-motion cost (as fitted, and it has one).
  [[nodiscard]] bool asks_for_relative_motion(const Config& config) const {
    return config.coordination == OnlineCoordination::AsFitted && uses_relative_motion(model_);
  }

  // Why `config` cannot run the model's coordination (nullptr: it can): a synergistic pair with
  // a relative-motion cost as fitted, or an arm that would ignore the other one where the mode is
  // about following it, by neither a relative frame nor (as fitted) the relative-motion cost.
  [[nodiscard]] const char* coordination_refusal(const Config& config) const {
    if (config.coordination == OnlineCoordination::Independent) return nullptr;
    if (couples(config)) return nullptr;
    if (config.mode == ControlMode::Synergistic && asks_for_relative_motion(config)) {
      return "coordination: the model's relative-motion cost (fitted with ctrl or all) runs "
             "online in leader-follower mode only, not between two commanded arms; coordination "
             "relative-frames leaves it out, independent runs the arms alone";
    }
    if (config.mode == ControlMode::LeaderFollower &&
        !uses_relative_frame(model_.of(config.follower))) {
      return "coordination: the follower's model has neither a relative frame nor (run as "
             "fitted) a relative-motion cost, so it would not follow the leader; coordination "
             "independent runs it alone";
    }
    if (config.mode == ControlMode::Synergistic && !uses_relative_frame(model_.of(Arm::Left)) &&
        !uses_relative_frame(model_.of(Arm::Right))) {
      return "coordination: neither arm's model has a relative frame, so the arms would not "
             "coordinate; coordination independent runs them alone";
    }
    return nullptr;
  }

  [[nodiscard]] Status finish_configure(const Config& config, const Chains& chains) {
    if (!(config.control_period > S(0)) || !(config.stale_timeout > S(0)) ||
        !(config.max_leader_speed > S(0)) || config.jump_confirmation < 1 ||
        !(config.hold_deceleration > S(0)) || !(config.max_cartesian_speed > S(0))) {
      return Status::InvalidArgument;
    }
    for (const Arm a : {Arm::Left, Arm::Right}) {
      if (!commands(config, a)) continue;
      if (const Status s = commander_[index(a)].configure(
              chains[index(a)], config.rest_posture[index(a)], config.control_period,
              config.joint_velocity_scale, config.joint_limit_margin, config.ik_iterations,
              config.ik_tolerance, config.posture_gain);
          !is_ok(s)) {
        return s;
      }
    }
    if (const Status s = make_double_integrator<S, D>(config.control_period, period_); !is_ok(s)) {
      return s;
    }
    leader_.configure(config.stale_timeout, config.max_leader_speed, config.jump_confirmation,
                      config.leader_velocity_time_constant);
    config_ = config;
    configured_ = true;
    return Status::Ok;
  }

  void run(const CycleInput<S, NJ>& input, CycleOutput<S, D, NJ>& out) {
    for (const Arm a : {Arm::Left, Arm::Right}) {
      const bool active = commands(config_, a);
      out.arm[index(a)].active = active;
      const JointFeedback<S, NJ>& feedback = input.joints[index(a)];
      if (active && feedback.valid && !feedback.position.allFinite())
        out.events.feedback_non_finite = true;
    }
    LeaderEstimate<S> leader;
    if (config_.mode == ControlMode::LeaderFollower) {
      leader = leader_.update(input.leader, input.now, out.events);
    }
    CycleStatus status = CycleStatus::Tracking;
    if (out.events.feedback_non_finite) {
      status = CycleStatus::HoldingNonFinite;
    } else if (config_.mode == ControlMode::LeaderFollower && !leader.available) {
      status = CycleStatus::WaitingForLeader;
    } else if (config_.mode == ControlMode::LeaderFollower && leader.stale) {
      status = CycleStatus::HoldingStaleLeader;
    }
    if (status == CycleStatus::Tracking) status = track(leader, out);
    if (status == CycleStatus::HoldingStaleLeader) hold(out);
    for (const Arm a : {Arm::Left, Arm::Right}) {
      ArmCommand<S, D, NJ>& command = out.arm[index(a)];
      if (!command.active) continue;
      command.joint_targets = commander_[index(a)].targets();
      command.commanded = state_[index(a)];
    }
    out.status = status;
    out.phase = phase();
  }

  // One planning step per active arm (left before right: Gauss-Seidel in synergistic mode). A
  // failure anywhere leaves every arm at its last safe targets.
  [[nodiscard]] CycleStatus track(const LeaderEstimate<S>& leader, CycleOutput<S, D, NJ>& out) {
    std::array<State, 2> next = state_;
    std::array<JointCommand<S, NJ>, 2> joint{};
    for (const Arm a : {Arm::Left, Arm::Right}) {
      if (!out.arm[index(a)].active) continue;
      predict_relative(a, leader);
      Vec<S, D> acceleration;
      bool refreshed = false;
      if (!is_ok(planner_[index(a)].plan(
              phase_time_, state_[index(a)], {relative_.data(), config_.horizon}, acceleration,
              out.arm[index(a)].reference, refreshed, config_.refactorize_every_cycle))) {
        return CycleStatus::HoldingNonFinite;
      }
      if (config_.mode == ControlMode::Synergistic && !is_ok(planner_[index(a)].roll_out_plan())) {
        return CycleStatus::HoldingNonFinite;
      }
      out.events.quadratic_refreshed = out.events.quadratic_refreshed || refreshed;
      State x = period_.A * state_[index(a)] + period_.B * acceleration;
      limit_speed(x);
      if (!is_ok(commander_[index(a)].command(x.template head<D>(), joint[index(a)]))) {
        return CycleStatus::HoldingNonFinite;
      }
      const JointCommand<S, NJ>& j = joint[index(a)];
      out.events.ik_unreachable = out.events.ik_unreachable || j.unreachable;
      out.events.joint_limited = out.events.joint_limited || j.limited;
      if (j.unreachable || j.limited) {
        // Where the arm can actually go: the commanded state follows it, so nothing winds up.
        x.template tail<D>() =
            (j.position - state_[index(a)].template head<D>()) / config_.control_period;
        x.template head<D>() = j.position;
      }
      if (!x.allFinite()) return CycleStatus::HoldingNonFinite;
      next[index(a)] = x;
    }
    for (const Arm a : {Arm::Left, Arm::Right}) {
      if (out.arm[index(a)].active) commander_[index(a)].commit(joint[index(a)]);
    }
    state_ = next;
    phase_time_ += config_.control_period;
    return finished() ? CycleStatus::Finished : CycleStatus::Tracking;
  }

  // The other arm at each knot of arm a's window (its relative frame's origin and its
  // relative-motion cost's): the leader at constant velocity, or the other arm's own latest plan
  // (the right arm's from the last cycle for the left arm, the left arm's from this cycle for the
  // right one: one Gauss-Seidel sweep per cycle, warm-started by the last).
  void predict_relative(Arm a, const LeaderEstimate<S>& leader) {
    const S step = planner_[index(a)].time_step();
    for (std::size_t i = 0; i < config_.horizon; ++i) {
      const S ahead = static_cast<S>(i) * step;
      State& relative = relative_[i];
      if (config_.mode == ControlMode::LeaderFollower) {
        relative << leader.position + ahead * leader.velocity, leader.velocity;
      } else if (config_.mode == ControlMode::Synergistic) {
        relative = planner_[index(other(a))].planned_at(phase_time_ + ahead);
      } else {
        relative.setZero();  // tracking: no relative frame
      }
    }
  }

  // Decelerates every active arm at the configured rate and holds it.
  void hold(CycleOutput<S, D, NJ>& out) {
    for (const Arm a : {Arm::Left, Arm::Right}) {
      if (!out.arm[index(a)].active) continue;
      State& x = state_[index(a)];
      const Vec<S, D> v = x.template tail<D>();
      const S speed = v.norm();
      const S slowdown = config_.hold_deceleration * config_.control_period;
      const Vec<S, D> slower =
          speed > slowdown ? Vec<S, D>(v * (S(1) - slowdown / speed)) : Vec<S, D>::Zero();
      State held = x;
      held.template head<D>() += config_.control_period * slower;
      held.template tail<D>() = slower;
      JointCommand<S, NJ> j;
      if (!is_ok(commander_[index(a)].command(held.template head<D>(), j))) continue;
      commander_[index(a)].commit(j);
      held.template head<D>() = j.position;
      x = held;
      out.arm[index(a)].reference = x;
    }
  }

  void limit_speed(State& x) const {
    const S speed = x.template tail<D>().norm();
    if (speed > config_.max_cartesian_speed)
      x.template tail<D>() *= config_.max_cartesian_speed / speed;
  }

  [[nodiscard]] bool finished() const {
    for (const Arm a : {Arm::Left, Arm::Right}) {
      if (!commands(config_, a)) continue;
      if (phase_time_ < planner_[index(a)].duration()) return false;
      if (state_[index(a)].template tail<D>().norm() > S(1e-3)) return false;
    }
    return true;
  }

  [[nodiscard]] S phase() const {
    const S duration =
        planner_[index(commands(config_, Arm::Left) ? Arm::Left : Arm::Right)].duration();
    const S s = phase_time_ / duration;
    return s > S(1) ? S(1) : s;
  }

  Model model_{};
  std::array<HorizonPlanner<S, K, P, N>, 2> planner_{};
  std::array<JointCommander<S, NJ>, 2> commander_{};
  std::array<State, 2> state_{};
  std::array<State, kSlots<N>> relative_{};  // the other arm, knot by knot
  LeaderMonitor<S> leader_{};
  LinearSystem<S, Nx, D> period_{};
  Config config_{};
  S phase_time_ = S(0);
  Clock clock_ = nullptr;
  bool configured_ = false;
  bool started_ = false;
};

}  // namespace birp::runtime
