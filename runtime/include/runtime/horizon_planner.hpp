#pragma once

#include <array>
#include <span>

#include <birp/bimanual_model.hpp>
#include <birp/linear_quadratic_tracker.hpp>
#include <birp/phase_reference.hpp>

namespace birp::runtime {

// One arm's receding-horizon planner: the reference over the next `horizon` steps of the
// model's time step, and the Riccati tracking step from the current Cartesian state.
//
// The window's precisions Q_i depend only on the phase (method-notes, "The tracking
// precision") and are taken on the model's phase grid, so the window's quadratic part (the
// Riccati factorisation) changes only when the phase crosses a grid step — and the next window
// is known in advance. It is therefore factorised in the background: a few Riccati steps per
// cycle into a second buffer during the current grid step, swapped in when the phase gets there
// (`refreshed`). Every cycle recomputes only the linear terms, from references at the exact
// phases, with the relative frame predicted at constant velocity. The worst-case cycle is thus
// the linear pass plus a slice, not a whole factorisation. The first window is factorised by
// prime(), outside the cycle.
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
    motion_ = motion;
    motion_precision_ = precision;
    const S duration = time_step * static_cast<S>(motion.size() - 1);
    return prepare(time_step, duration, motion.size(), control_cost, horizon, control_period);
  }

  // Factorises the window at `time` now (task start, outside the cycle).
  [[nodiscard]] Status prime(S time) {
    if (!ready_) return Status::InvalidArgument;
    if (!std::isfinite(time)) return Status::NonFinite;
    if (const Status s = factorize_window(grid_index(time)); !is_ok(s)) return s;
    begin_preparation();
    return Status::Ok;
  }

  // Plans from state x at `time` (s on the reference's clock) with the relative frame at
  // `relative` ([x; xdot] of the other arm, ignored without a relative frame). Writes the first
  // control (an acceleration) and the reference at `time`. force_refactorize recomputes the
  // whole quadratic part now (what rotating frames would need; the worst case).
  [[nodiscard]] Status plan(S time, const State& x, const State& relative, Vec<S, D>& acceleration,
                            State& reference, bool& refreshed, bool force_refactorize = false) {
    refreshed = false;
    if (!ready_) return Status::InvalidArgument;
    if (!std::isfinite(time) || !x.allFinite() || !relative.allFinite()) return Status::NonFinite;
    const long first = motion_.empty() ? grid_index(time) : 0;
    if (force_refactorize || window_first_ < 0 || first != window_first_) {
      const bool prepared = !force_refactorize && window_first_ >= 0 &&
                            first == window_first_ + 1 && preparing_ == first && next_step_ < 0;
      if (prepared) {
        active_ = 1 - active_;
        window_first_ = first;
      } else if (const Status s = factorize_window(first); !is_ok(s)) {
        return s;
      }
      refreshed = true;
      cancel_preparation();  // used, or for another window
    }
    // A window factorised every cycle has no next one to prepare; otherwise prepare the next
    // window if nothing is (after a refresh, or after cycles that refactorised everything).
    if (!force_refactorize && preparing_ < 0) begin_preparation();
    if (const Status s = advance_preparation(slice_); !is_ok(s)) return s;
    for (std::size_t i = 0; i < horizon_; ++i) {
      const S t = time + static_cast<S>(i) * step_;
      State predicted = relative;
      predicted.template head<D>() += (static_cast<S>(i) * step_) * relative.template tail<D>();
      State mu;
      if (const Status s = reference_at(t, predicted, mu); !is_ok(s)) return s;
      if (i == 0) reference = mu;
      information_[i] = precision_at(window_first_ + static_cast<long>(i)) * mu;
    }
    const std::span<Step> steps{steps_[static_cast<std::size_t>(active_)].data(), horizon_ - 1};
    if (const Status s = update_targets<S, Nx, D>(system_, {information_.data(), horizon_}, steps);
        !is_ok(s)) {
      return s;
    }
    acceleration = optimal_control(steps[0], x);
    return acceleration.allFinite() ? Status::Ok : Status::NonFinite;
  }

  [[nodiscard]] S duration() const { return duration_; }
  [[nodiscard]] S time_step() const { return step_; }
  // Riccati steps computed per cycle in the background.
  [[nodiscard]] std::size_t slice() const { return slice_; }
  // Windows factorised all at once (prime(), forced, or a background preparation not ready).
  [[nodiscard]] std::size_t whole_factorizations() const { return whole_factorizations_; }

 private:
  [[nodiscard]] Status prepare(S step, S duration, std::size_t samples, S control_cost,
                               std::size_t horizon, S control_period) {
    ready_ = false;
    window_first_ = -1;
    cancel_preparation();
    if (horizon < 2 || horizon > kSlots<N>) return Status::CapacityExceeded;
    if (!(control_cost > S(0)) || !(duration > S(0)) || !(control_period > S(0)) || samples < 2) {
      return Status::InvalidArgument;
    }
    if (const Status s = make_double_integrator<S, D>(step, system_); !is_ok(s)) return s;
    step_ = step;
    duration_ = duration;
    last_index_ = static_cast<long>(samples) - 1;
    horizon_ = horizon;
    control_cost_ = Mat<S, D, D>::Identity() * control_cost;
    // Spread a window's horizon - 1 Riccati steps over the cycles of one grid step, with a
    // cycle to spare.
    const auto cycles = static_cast<std::size_t>(std::floor(step / control_period));
    const std::size_t spread = cycles > 2 ? cycles - 1 : 1;
    slice_ = (horizon_ - 1 + spread - 1) / spread;
    ready_ = true;
    return Status::Ok;
  }

  [[nodiscard]] long grid_index(S time) const {
    const long index = static_cast<long>(std::floor(time / step_));
    return index < 0 ? 0 : (index > last_index_ ? last_index_ : index);
  }

  // Q at a grid index, stored in a ring over the active and the next window's indices.
  [[nodiscard]] Mat<S, Nx, Nx>& precision_at(long grid) {
    return ring_[static_cast<std::size_t>(grid) % kSlots<N + 1>];
  }

  [[nodiscard]] Status compute_precision(long grid) {
    Mat<S, Nx, Nx>& out = precision_at(grid);
    if (!motion_.empty()) {
      out = motion_precision_;
      return Status::Ok;
    }
    const long clamped = grid > last_index_ ? last_index_ : grid;
    PhaseWeights<S, K> w;
    if (const Status s = reference_.weights_at(static_cast<S>(clamped) * step_ / duration_, w);
        !is_ok(s)) {
      return s;
    }
    return reference_.precision(w, out);
  }

  // The window starting at grid step `first`, all at once, into the active buffer.
  [[nodiscard]] Status factorize_window(long first) {
    window_first_ = -1;
    ++whole_factorizations_;
    for (std::size_t i = 0; i < horizon_; ++i) {
      if (const Status s = compute_precision(first + static_cast<long>(i)); !is_ok(s)) return s;
    }
    Mat<S, Nx, Nx> value = precision_at(first + static_cast<long>(horizon_) - 1);
    for (std::size_t i = horizon_ - 1; i-- > 0;) {
      if (const Status s = riccati_step<S, Nx, D>(system_, control_cost_,
                                                  precision_at(first + static_cast<long>(i)), value,
                                                  steps_[static_cast<std::size_t>(active_)][i]);
          !is_ok(s)) {
        return s;
      }
    }
    window_first_ = first;
    return Status::Ok;
  }

  // Starts factorising the window after the active one into the other buffer (nothing to
  // prepare for a motion, whose window never changes, or at the end of the grid).
  void begin_preparation() {
    cancel_preparation();
    if (!motion_.empty() || window_first_ >= last_index_) return;
    const long first = window_first_ + 1;
    const long last = first + static_cast<long>(horizon_) - 1;
    if (!is_ok(compute_precision(last))) return;  // prepared synchronously when needed instead
    value_ = precision_at(last);
    preparing_ = first;
    next_step_ = static_cast<long>(horizon_) - 2;
  }

  void cancel_preparation() {
    preparing_ = -1;
    next_step_ = -1;
  }

  [[nodiscard]] Status advance_preparation(std::size_t count) {
    auto& steps = steps_[static_cast<std::size_t>(1 - active_)];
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

  PhaseReference<S, D, K, P> reference_{};
  std::span<const State> motion_{};
  Mat<S, Nx, Nx> motion_precision_ = Mat<S, Nx, Nx>::Identity();
  std::array<Mat<S, Nx, Nx>, kSlots<N + 1>> ring_{};
  std::array<std::array<Step, kSlots<N - 1>>, 2> steps_{};  // active and in preparation
  std::array<State, kSlots<N>> information_{};
  LinearSystem<S, Nx, D> system_{};
  Mat<S, D, D> control_cost_ = Mat<S, D, D>::Identity();
  Mat<S, Nx, Nx> value_ = Mat<S, Nx, Nx>::Zero();  // the preparation's running P
  S step_ = S(0.01);
  S duration_ = S(1);
  long last_index_ = 1;
  long window_first_ = -1;
  long preparing_ = -1;  // first grid index of the window being prepared
  long next_step_ = -1;  // its next Riccati step to compute (counting down; -1: done)
  int active_ = 0;
  std::size_t horizon_ = 2;
  std::size_t slice_ = 1;
  std::size_t whole_factorizations_ = 0;
  bool ready_ = false;
};

}  // namespace birp::runtime
