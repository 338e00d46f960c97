#pragma once

#include <array>
#include <cassert>
#include <span>

#include <birp/bimanual_model.hpp>
#include <birp/linear_quadratic_tracker.hpp>
#include <birp/phase_reference.hpp>

namespace birp::runtime {

// One arm's receding-horizon planner: the reference over the next `horizon` steps of the
// model's time step from now, and the Riccati tracking step from the current Cartesian state.
//
// Every knot t_i = t + i dt of the window takes its precision and its mean at its own phase.
// The precision Q depends only on the phase (method-notes, "The tracking precision"), so the
// quadratic part of a window whose knots lie on the model's phase grid changes only from one
// grid step to the next, and is known in advance. Between grid steps g and g + 1 the knots sit
// a fraction f of a step after the grid's: a cycle blends the gains of the grid windows at g and
// g + 1 by f (and Q at every knot alike), which is exact on the grid, continuous across it, and
// off it agrees with the exact factorisation to first order in Q's change over a step. Grid
// windows are factorised in the background, a few Riccati steps per cycle, the window at g + 2
// while the phase is between g and g + 1. Every cycle recomputes only the blend and the linear
// terms, from references at the knots' phases, each with the relative frame given for it (the
// leader predicted, or the other arm's own plan: roll_out_plan() makes it). force_refactorize
// instead factorises the window at the knots' own precisions (the worst case). The first windows
// are factorised by prime(), outside the cycle.
//
// couple() adds the relative-motion cost (control-level coordination, method.md section 6):
// with the other arm's state x_o at a knot, sigma |x_l - x_r - mu_c|^2_{Q_c} is this arm's
// tracking of x_o + mu_c (left arm) or x_o - mu_c (right arm) at the precision C = sigma Q_c.
// Q + C depends on the phase only, like Q, so the grid windows stay valid; a knot's information
// becomes Q_i mu_i + C_i (target_i - mu_i), Q_i the sum. Alternating the two coupled arms, each
// from the other's latest plan, is block Gauss-Seidel on the stacked two-arm problem.
template <typename S, int K, int P, int N>
class HorizonPlanner {
 public:
  static constexpr int D = 3;
  static constexpr int Nx = 2 * D;
  using State = Vec<S, Nx>;
  using Step = TrackerStep<S, Nx, D>;

  // The reference comes from a phase model bound to the task. control_period sets how many
  // cycles a grid step lasts, and so how finely the background factorisation is sliced.
  [[nodiscard]] Status bind_model(const PhaseModel<S, D, K, P>& model,
                                  std::span<const TaskFrame<S, D>> frames,
                                  const ModelTiming<S>& timing,
                                  const TrackingParameters<S>& tracking, std::size_t horizon,
                                  S control_period) {
    motion_ = {};
    coupling_weight_ = S(0);
    if (const Status s =
            reference_.bind(model, frames, tracking.min_precision, tracking.max_precision);
        !is_ok(s)) {
      return s;
    }
    return prepare(timing.time_step, timing.duration, timing.phase_samples, tracking.control_cost,
                   horizon, control_period);
  }

  // The reference is a pre-generated motion (states every time_step from t = 0), tracked with a
  // constant precision (so one factorisation serves the whole task).
  [[nodiscard]] Status bind_motion(std::span<const State> motion, S time_step,
                                   const Mat<S, Nx, Nx>& precision, S control_cost,
                                   std::size_t horizon, S control_period) {
    if (motion.size() < 2) return Status::InvalidArgument;
    for (const State& x : motion) {
      if (!x.allFinite()) return Status::NonFinite;
    }
    if (const Status s = check_psd<S, Nx>(precision); !is_ok(s)) return s;
    coupling_weight_ = S(0);
    motion_ = motion;
    motion_precision_ = precision;
    const S duration = time_step * static_cast<S>(motion.size() - 1);
    return prepare(time_step, duration, motion.size(), control_cost, horizon, control_period);
  }

  // After bind_model(): this planner is arm `arm` of a pair coupled by the relative-motion model
  // (c = x_left - x_right) bound to `frames`, weighted by tracking.sigma_ctrl (positive) and its
  // precision bounded like the arm's. Undone by the next bind.
  [[nodiscard]] Status couple(const PhaseModel<S, D, K, P>& relative_motion,
                              std::span<const TaskFrame<S, D>> frames,
                              const TrackingParameters<S>& tracking, Arm arm) {
    coupling_weight_ = S(0);
    forget_windows();
    if (!ready_ || !motion_.empty()) return Status::InvalidArgument;
    if (!std::isfinite(tracking.sigma_ctrl)) return Status::NonFinite;
    if (!(tracking.sigma_ctrl > S(0))) return Status::InvalidArgument;
    if (const Status s =
            coupling_.bind(relative_motion, frames, tracking.min_precision, tracking.max_precision);
        !is_ok(s)) {
      return s;
    }
    if (coupling_.uses_relative_frame()) return Status::InvalidArgument;
    coupling_weight_ = tracking.sigma_ctrl;
    coupling_sign_ = arm == Arm::Left ? S(1) : S(-1);
    return Status::Ok;
  }

  [[nodiscard]] bool coupled() const { return coupling_weight_ > S(0); }

  // Factorises the grid windows a cycle at `time` blends now (task start, outside the cycle).
  [[nodiscard]] Status prime(S time) {
    if (!ready_) return Status::InvalidArgument;
    if (!std::isfinite(time)) return Status::NonFinite;
    forget_windows();
    const long first = grid_index(time);
    if (const Status s = hold_windows(first); !is_ok(s)) return s;
    window_first_ = first;
    begin_preparation(first);
    return Status::Ok;
  }

  // Plans from state x at `time` (s on the reference's clock) with the other arm at knot i
  // (time + i time_step()) at relative[i] ([x; xdot]: the relative frame's origin and, coupled,
  // the relative-motion cost's; ignored without either; at least horizon() of them). Writes the
  // first control (an acceleration) and the reference at `time`; `refreshed` when the grid windows
  // changed or the window was factorised whole.
  [[nodiscard]] Status plan(S time, const State& x, std::span<const State> relative,
                            Vec<S, D>& acceleration, State& reference, bool& refreshed,
                            bool force_refactorize = false) {
    refreshed = false;
    if (!ready_ || relative.size() < horizon_) return Status::InvalidArgument;
    if (!std::isfinite(time) || !x.allFinite()) return Status::NonFinite;
    for (std::size_t i = 0; i < horizon_; ++i) {
      if (!relative[i].allFinite()) return Status::NonFinite;
      const S ahead = static_cast<S>(i) * step_;
      if (const Status s = reference_at(time + ahead, relative[i], mean_[i]); !is_ok(s)) return s;
      if (const Status s = coupling_gap_at(time + ahead, relative[i], mean_[i], gap_[i]);
          !is_ok(s)) {
        return s;
      }
    }
    reference = mean_[0];
    // The grid windows are kept current in every cycle, so that the worst case stays one
    // factorisation when cycles stop refactorising.
    const long first = grid_index(time);
    if (first != window_first_) {
      // Anything but the next grid step (time going back, or jumping ahead) starts afresh: the
      // ring of precisions only holds the windows the phase came through last.
      if (first != window_first_ + 1) forget_windows();
      window_first_ = -1;  // until both windows are held
      if (const Status s = hold_windows(first); !is_ok(s)) return s;
      window_first_ = first;
      refreshed = true;
    }
    begin_preparation(first);
    if (const Status s = advance_preparation(slice_); !is_ok(s)) return s;
    const std::span<Step> steps{window_.data(), horizon_ - 1};
    if (force_refactorize) {
      if (const Status s = factorize_at_knots(time, steps); !is_ok(s)) return s;
      refreshed = true;
    } else {
      blend_windows(time, first, steps);
    }
    if (const Status s = update_targets<S, Nx, D>(system_, {information_.data(), horizon_}, steps);
        !is_ok(s)) {
      return s;
    }
    acceleration = optimal_control(steps[0], x);
    if (!acceleration.allFinite()) return Status::NonFinite;
    plan_time_ = time;
    plan_start_ = x;
    rolled_out_ = false;
    return Status::Ok;
  }

  // The last plan rolled out over its window (the states its controls lead to, one per knot),
  // for planned_at(): what the other arm of a synergistic task takes as its relative frame.
  // Once per plan(); a leader-follower cycle does without.
  // A roll-out that fails leaves the plan's start held still, never a half-written plan.
  [[nodiscard]] Status roll_out_plan() {
    if (rolled_out_) return Status::Ok;
    planned_time_ = plan_time_;
    rolled_out_ = true;
    const Status s = roll_out<S, Nx, D>(system_, plan_start_, {window_.data(), horizon_ - 1},
                                        {planned_.data(), horizon_}, {});
    if (!is_ok(s)) hold_plan(plan_time_, plan_start_);
    return s;
  }

  // The plan is x held still from `time` (before the first roll_out_plan()).
  void hold_plan(S time, const State& x) {
    planned_time_ = time;
    State still = x;
    still.template tail<D>().setZero();
    planned_.fill(still);
  }

  // The rolled-out plan's state at time t: interpolated between its knots, held before the
  // first and continued at constant velocity after the last.
  [[nodiscard]] State planned_at(S t) const {
    const S position = (t - planned_time_) / step_;
    if (!(position > S(0))) return planned_[0];
    const std::size_t last = horizon_ - 1;
    if (position >= static_cast<S>(last)) {
      State out = planned_[last];
      out.template head<D>() +=
          (t - planned_time_ - static_cast<S>(last) * step_) * planned_[last].template tail<D>();
      return out;
    }
    const auto below = static_cast<std::size_t>(position);
    const S f = position - static_cast<S>(below);
    return (S(1) - f) * planned_[below] + f * planned_[below + 1];
  }

  [[nodiscard]] S duration() const { return duration_; }
  [[nodiscard]] S time_step() const { return step_; }
  // Riccati steps computed per cycle in the background.
  [[nodiscard]] std::size_t slice() const { return slice_; }
  // Grid windows factorised all at once (by prime(), two but in the last grid step or for a
  // motion, or when the phase jumped or the background preparation was not ready); forced
  // cycles' factorisations at the knots are not counted.
  [[nodiscard]] std::size_t whole_factorizations() const { return whole_factorizations_; }

 private:
  // Grid windows live in buffer g mod 3: the two a cycle blends and the one in preparation.
  static constexpr std::size_t kBuffers = 3;

  [[nodiscard]] Status prepare(S step, S duration, std::size_t samples, S control_cost,
                               std::size_t horizon, S control_period) {
    ready_ = false;
    forget_windows();
    if (horizon < 2 || horizon > kSlots<N>) return Status::CapacityExceeded;
    if (!(control_cost > S(0)) || !(duration > S(0)) || !(control_period > S(0)) || samples < 2) {
      return Status::InvalidArgument;
    }
    if (const Status s = make_double_integrator<S, D>(step, system_); !is_ok(s)) return s;
    step_ = step;
    duration_ = duration;
    last_index_ = static_cast<long>(samples) - 1;
    horizon_ = horizon;
    hold_plan(S(0), State::Zero());
    rolled_out_ = true;  // no plan to roll out yet
    control_cost_ = Mat<S, D, D>::Identity() * control_cost;
    // Spread a window's horizon - 1 Riccati steps over the cycles of one grid step, with a
    // cycle to spare.
    const auto cycles = static_cast<std::size_t>(std::floor(step / control_period));
    const std::size_t spread = cycles > 2 ? cycles - 1 : 1;
    slice_ = (horizon_ - 1 + spread - 1) / spread;
    ready_ = true;
    return Status::Ok;
  }

  // The grid step the phase is in (0 for a motion, whose window never changes).
  [[nodiscard]] long grid_index(S time) const {
    if (!motion_.empty()) return 0;
    const long index = static_cast<long>(std::floor(time / step_));
    return index < 0 ? 0 : (index > last_index_ ? last_index_ : index);
  }

  // The grid window starting at grid step g (past the end, the last one: its knots all sit at
  // the end of the phase).
  [[nodiscard]] long window_of(long g) const {
    if (!motion_.empty()) return 0;
    return g > last_index_ ? last_index_ : g;
  }

  [[nodiscard]] static std::size_t buffer_of(long window) {
    return static_cast<std::size_t>(window) % kBuffers;
  }

  // Q and C at a grid index, stored in rings over the indices the blended and the prepared
  // windows use (g to g + horizon + 1).
  [[nodiscard]] static std::size_t ring_slot(long grid) {
    return static_cast<std::size_t>(grid) % kSlots<N + 2>;
  }
  [[nodiscard]] Mat<S, Nx, Nx>& precision_at(long grid) { return ring_[ring_slot(grid)]; }
  [[nodiscard]] Mat<S, Nx, Nx>& coupling_at(long grid) { return coupling_ring_[ring_slot(grid)]; }

  // Q (coupled: the sum with C) and C at time t (s on the reference's clock; a motion's Q is
  // constant).
  [[nodiscard]] Status precision_at_time(S t, Mat<S, Nx, Nx>& out, Mat<S, Nx, Nx>& coupling) const {
    if (!motion_.empty()) {
      out = motion_precision_;
      return Status::Ok;
    }
    PhaseWeights<S, K> w;
    if (const Status s = reference_.weights_at(t / duration_, w); !is_ok(s)) return s;
    if (const Status s = reference_.precision(w, out); !is_ok(s)) return s;
    if (!coupled()) return Status::Ok;
    if (const Status s = coupling_.weights_at(t / duration_, w); !is_ok(s)) return s;
    if (const Status s = coupling_.precision(w, coupling); !is_ok(s)) return s;
    coupling *= coupling_weight_;
    out += coupling;
    return out.allFinite() ? Status::Ok : Status::NonFinite;
  }

  [[nodiscard]] Status compute_precision(long grid) {
    const long clamped = grid > last_index_ ? last_index_ : grid;
    return precision_at_time(static_cast<S>(clamped) * step_, precision_at(grid),
                             coupling_at(grid));
  }

  // The windows at grid steps `first` and `first + 1`, from the background preparation or, when
  // it has not got there, factorised whole now.
  [[nodiscard]] Status hold_windows(long first) {
    for (const long window : {window_of(first), window_of(first + 1)}) {
      if (held_[buffer_of(window)] == window) continue;
      if (preparing_ == window && next_step_ < 0) {
        held_[buffer_of(window)] = window;
        cancel_preparation();
        continue;
      }
      if (const Status s = factorize_window(window); !is_ok(s)) return s;
    }
    return Status::Ok;
  }

  // The grid window `window`, all at once, into its buffer.
  [[nodiscard]] Status factorize_window(long window) {
    const std::size_t b = buffer_of(window);
    if (preparing_ >= 0 && buffer_of(preparing_) == b) cancel_preparation();
    held_[b] = -1;
    ++whole_factorizations_;
    for (std::size_t i = 0; i < horizon_; ++i) {
      if (const Status s = compute_precision(window + static_cast<long>(i)); !is_ok(s)) return s;
    }
    Mat<S, Nx, Nx> value = precision_at(window + static_cast<long>(horizon_) - 1);
    for (std::size_t i = horizon_ - 1; i-- > 0;) {
      if (const Status s = riccati_step<S, Nx, D>(system_, control_cost_,
                                                  precision_at(window + static_cast<long>(i)),
                                                  value, steps_[b][i]);
          !is_ok(s)) {
        return s;
      }
    }
    held_[b] = window;
    return Status::Ok;
  }

  // Starts factorising the window after the two blended ones, unless it is held or being
  // prepared already (nothing to prepare for a motion, or at the end of the grid).
  void begin_preparation(long first) {
    const long window = window_of(first + 2);
    if (window == window_of(first + 1) || held_[buffer_of(window)] == window ||
        preparing_ == window) {
      return;
    }
    cancel_preparation();
    const long last = window + static_cast<long>(horizon_) - 1;
    if (!is_ok(compute_precision(last))) return;  // factorised whole when needed instead
    held_[buffer_of(window)] = -1;
    value_ = precision_at(last);
    preparing_ = window;
    next_step_ = static_cast<long>(horizon_) - 2;
  }

  // No grid window held, none being prepared.
  void forget_windows() {
    held_.fill(-1);
    window_first_ = -1;
    cancel_preparation();
  }

  void cancel_preparation() {
    preparing_ = -1;
    next_step_ = -1;
  }

  [[nodiscard]] Status advance_preparation(std::size_t count) {
    if (preparing_ < 0) return Status::Ok;
    assert(held_[buffer_of(preparing_)] == -1);  // a buffer being written holds no window
    auto& steps = steps_[buffer_of(preparing_)];
    for (std::size_t c = 0; c < count && next_step_ >= 0; ++c, --next_step_) {
      if (const Status s =
              riccati_step<S, Nx, D>(system_, control_cost_, precision_at(preparing_ + next_step_),
                                     value_, steps[static_cast<std::size_t>(next_step_)]);
          !is_ok(s)) {
        cancel_preparation();
        return s;
      }
    }
    return Status::Ok;
  }

  // The gains of the grid windows at `first` and `first + 1` blended by where the phase is
  // between them, and Q at every knot alike: the knots' information q_i = Q_i mu_i.
  void blend_windows(S time, long first, std::span<Step> out) {
    const long a = window_of(first);
    const long b = window_of(first + 1);
    S f = a == b ? S(0) : time / step_ - static_cast<S>(first);
    f = f < S(0) ? S(0) : (f > S(1) ? S(1) : f);
    const auto& from = steps_[buffer_of(a)];
    const auto& to = steps_[buffer_of(b)];
    for (std::size_t i = 0; i < out.size(); ++i) {
      out[i].feedback = (S(1) - f) * from[i].feedback + f * to[i].feedback;
      out[i].hessian_inverse = (S(1) - f) * from[i].hessian_inverse + f * to[i].hessian_inverse;
    }
    for (std::size_t i = 0; i < horizon_; ++i) {
      const long k = a + static_cast<long>(i);
      const Mat<S, Nx, Nx> q = (S(1) - f) * precision_at(k) + f * precision_at(k + (b - a));
      information_[i].noalias() = q * mean_[i];
      if (coupled()) {
        const Mat<S, Nx, Nx> c = (S(1) - f) * coupling_at(k) + f * coupling_at(k + (b - a));
        information_[i].noalias() += c * gap_[i];
      }
    }
  }

  // The window factorised at the knots' own precisions, Q(t + i dt) (the exact quadratic part).
  [[nodiscard]] Status factorize_at_knots(S time, std::span<Step> out) {
    return factorize_tracking<S, Nx, D>(
        system_, control_cost_,
        [&](std::size_t i, Mat<S, Nx, Nx>& q) {
          Mat<S, Nx, Nx> c;
          if (const Status s = precision_at_time(time + static_cast<S>(i) * step_, q, c);
              !is_ok(s)) {
            return s;
          }
          information_[i].noalias() = q * mean_[i];
          if (coupled()) information_[i].noalias() += c * gap_[i];
          return Status::Ok;
        },
        out);
  }

  [[nodiscard]] Status reference_at(S t, const State& relative, State& out) const {
    if (!motion_.empty()) {
      const S position = (t < S(0) ? S(0) : t) / step_;
      const auto below = static_cast<std::size_t>(std::floor(position));
      if (below + 1 >= motion_.size()) {
        out = motion_.back();
        out.template tail<D>().setZero();  // the motion has ended: hold its last position
        return Status::Ok;
      }
      const S f = position - static_cast<S>(below);
      out = (S(1) - f) * motion_[below] + f * motion_[below + 1];
      return Status::Ok;
    }
    PhaseWeights<S, K> w;
    if (const Status s = reference_.weights_at(t / duration_, w); !is_ok(s)) return s;
    out = reference_.mean(w, relative);
    return Status::Ok;
  }

  // Coupled: where the relative-motion cost wants the arm at time t, from the other arm's state
  // there, relative to the arm's own reference `mean` (gap_ of the knot).
  [[nodiscard]] Status coupling_gap_at(S t, const State& other_arm, const State& mean,
                                       State& out) const {
    if (!coupled()) return Status::Ok;
    PhaseWeights<S, K> w;
    if (const Status s = coupling_.weights_at(t / duration_, w); !is_ok(s)) return s;
    out = other_arm + coupling_sign_ * coupling_.mean(w, State::Zero()) - mean;
    return out.allFinite() ? Status::Ok : Status::NonFinite;
  }

  PhaseReference<S, D, K, P> reference_{};
  PhaseReference<S, D, K, P> coupling_{};  // the relative-motion model, when coupled
  std::span<const State> motion_{};
  Mat<S, Nx, Nx> motion_precision_;  // with motion_
  std::array<Mat<S, Nx, Nx>, kSlots<N + 2>> ring_{};
  std::array<Mat<S, Nx, Nx>, kSlots<N + 2>> coupling_ring_{};      // C by grid index, when coupled
  std::array<std::array<Step, kSlots<N - 1>>, kBuffers> steps_{};  // grid windows by buffer_of
  std::array<long, kBuffers> held_{-1, -1, -1};                    // the window each holds
  std::array<Step, kSlots<N - 1>> window_{};  // this cycle's: blended or factorised at the knots
  std::array<State, kSlots<N>> mean_{};
  std::array<State, kSlots<N>> gap_{};  // coupled: the relative-motion target - mean_, by knot
  std::array<State, kSlots<N>> information_{};
  std::array<State, kSlots<N>> planned_{};  // the rolled-out plan, knot by knot from planned_time_
  S planned_time_ = S(0);
  State plan_start_;  // the last plan()'s state and time
  S plan_time_ = S(0);
  bool rolled_out_ = true;  // planned_ is the last plan()'s (or there is none)
  LinearSystem<S, Nx, D> system_{};
  Mat<S, D, D> control_cost_;  // from prepare()
  S coupling_weight_ = S(0);   // sigma_ctrl when coupled, else 0
  S coupling_sign_ = S(1);     // +1 for the left arm (c = x_left - x_right), -1 for the right
  Mat<S, Nx, Nx> value_;       // the preparation's running P, from begin_preparation()
  S step_ = S(0.01);
  S duration_ = S(1);
  long last_index_ = 1;
  long window_first_ = -1;  // the grid step of the blended windows
  long preparing_ = -1;     // the window being prepared
  long next_step_ = -1;     // its next Riccati step to compute (counting down; -1: done)
  std::size_t horizon_ = 2;
  std::size_t slice_ = 1;
  std::size_t whole_factorizations_ = 0;
  bool ready_ = false;
};

}  // namespace birp::runtime
