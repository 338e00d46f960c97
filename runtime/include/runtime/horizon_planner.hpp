#pragma once

#include <array>
#include <span>

#include <birp/linear_quadratic_tracker.hpp>
#include <birp/phase_reference.hpp>

namespace birp::runtime {

// One arm's receding-horizon planner: the reference over the next `horizon` steps of the
// model's time step, and the Riccati tracking step from the current Cartesian state.
//
// The precisions Q_i of the window depend only on the phase (method-notes, "The tracking
// precision"); they are taken on the model's phase grid, so the window's quadratic part (the
// Riccati factorisation) changes only when the phase crosses a grid step: it is then shifted by
// one and refactorised (quadratic_refreshed), and in every other cycle only the linear terms are
// recomputed, from references at the exact phases. The relative frame is predicted at constant
// velocity over the horizon.
template <typename S, int K, int P, int N>
class HorizonPlanner {
 public:
  static constexpr int D = 3;
  static constexpr int Nx = 2 * D;
  using State = Vec<S, Nx>;

  // The reference comes from a phase model bound to the task.
  [[nodiscard]] Status bind_model(const PhaseModel<S, D, K, P>& model,
                                  std::span<const TaskFrame<S, D>> frames,
                                  const ModelTiming<S>& timing,
                                  const TrackingParameters<S>& tracking, std::size_t horizon) {
    motion_ = {};
    if (const Status s =
            reference_.bind(model, frames, tracking.min_precision, tracking.max_precision);
        !is_ok(s)) {
      return s;
    }
    return prepare(timing.time_step, timing.duration, timing.phase_samples, tracking.control_cost,
                   horizon);
  }

  // The reference is a pre-generated motion (states every time_step from t = 0), tracked with a
  // constant precision.
  [[nodiscard]] Status bind_motion(std::span<const State> motion, S time_step,
                                   const Mat<S, Nx, Nx>& precision, S control_cost,
                                   std::size_t horizon) {
    if (motion.size() < 2) return Status::InvalidArgument;
    for (const State& x : motion) {
      if (!x.allFinite()) return Status::NonFinite;
    }
    if (const Status s = check_psd<S, Nx>(precision); !is_ok(s)) return s;
    motion_ = motion;
    motion_precision_ = precision;
    const S duration = time_step * static_cast<S>(motion.size() - 1);
    return prepare(time_step, duration, motion.size(), control_cost, horizon);
  }

  // Plans from state x at `time` (s on the reference's clock) with the relative frame at
  // `relative` ([x; xdot] of the other arm, ignored without a relative frame). Writes the first
  // control (an acceleration) and the reference at `time`.
  [[nodiscard]] Status plan(S time, const State& x, const State& relative, Vec<S, D>& acceleration,
                            State& reference, bool& refreshed, bool force_refresh = false) {
    refreshed = false;
    if (!ready_) return Status::InvalidArgument;
    if (!std::isfinite(time) || !x.allFinite() || !relative.allFinite()) return Status::NonFinite;
    const long first = grid_index(time);
    if (force_refresh) window_first_ = -1;
    if (window_first_ < 0 || (motion_.empty() && first != window_first_)) {
      if (const Status s = refresh(first); !is_ok(s)) return s;
      refreshed = true;
    }
    for (std::size_t i = 0; i < horizon_; ++i) {
      const S t = time + static_cast<S>(i) * step_;
      State predicted = relative;
      predicted.template head<D>() += (static_cast<S>(i) * step_) * relative.template tail<D>();
      State mu;
      if (const Status s = reference_at(t, predicted, mu); !is_ok(s)) return s;
      if (i == 0) reference = mu;
      information_[i] = precision_[i] * mu;
    }
    if (const Status s = tracker_.update_targets({information_.data(), horizon_}); !is_ok(s)) {
      return s;
    }
    acceleration = tracker_.first_control(x);
    return acceleration.allFinite() ? Status::Ok : Status::NonFinite;
  }

  [[nodiscard]] S duration() const { return duration_; }
  [[nodiscard]] S time_step() const { return step_; }
  [[nodiscard]] bool uses_relative_frame() const {
    return motion_.empty() && reference_.uses_relative_frame();
  }

 private:
  [[nodiscard]] Status prepare(S step, S duration, std::size_t samples, S control_cost,
                               std::size_t horizon) {
    ready_ = false;
    window_first_ = -1;
    if (horizon < 2 || horizon > kSlots<N>) return Status::CapacityExceeded;
    if (!(control_cost > S(0)) || !(duration > S(0)) || samples < 2) return Status::InvalidArgument;
    if (const Status s = make_double_integrator<S, D>(step, system_); !is_ok(s)) return s;
    step_ = step;
    duration_ = duration;
    last_index_ = static_cast<long>(samples) - 1;
    horizon_ = horizon;
    control_cost_ = Mat<S, D, D>::Identity() * control_cost;
    ready_ = true;
    return Status::Ok;
  }

  [[nodiscard]] long grid_index(S time) const {
    const long index = static_cast<long>(std::floor(time / step_));
    return index < 0 ? 0 : (index > last_index_ ? last_index_ : index);
  }

  // Q over the window starting at grid step `first`: shifted by one step when the window moved
  // by one, recomputed otherwise; then the quadratic part.
  [[nodiscard]] Status refresh(long first) {
    const bool shift = window_first_ >= 0 && first == window_first_ + 1;
    for (std::size_t i = 0; i < horizon_; ++i) {
      if (shift && i + 1 < horizon_) {
        precision_[i] = precision_[i + 1];
        continue;
      }
      const long index = first + static_cast<long>(i);
      if (const Status s = precision_at(index > last_index_ ? last_index_ : index, precision_[i]);
          !is_ok(s)) {
        return s;
      }
    }
    if (const Status s = tracker_.factorize(system_, control_cost_, {precision_.data(), horizon_});
        !is_ok(s)) {
      window_first_ = -1;
      return s;
    }
    window_first_ = first;
    return Status::Ok;
  }

  [[nodiscard]] Status precision_at(long index, Mat<S, Nx, Nx>& out) const {
    if (!motion_.empty()) {
      out = motion_precision_;
      return Status::Ok;
    }
    PhaseWeights<S, K> w;
    if (const Status s = reference_.weights_at(static_cast<S>(index) * step_ / duration_, w);
        !is_ok(s)) {
      return s;
    }
    return reference_.precision(w, out);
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
  FixedHorizonTracker<S, Nx, D, N> tracker_{};
  std::array<Mat<S, Nx, Nx>, kSlots<N>> precision_{};
  std::array<State, kSlots<N>> information_{};
  LinearSystem<S, Nx, D> system_{};
  Mat<S, D, D> control_cost_ = Mat<S, D, D>::Identity();
  S step_ = S(0.01);
  S duration_ = S(1);
  long last_index_ = 1;
  long window_first_ = -1;
  std::size_t horizon_ = 2;
  bool ready_ = false;
};

}  // namespace birp::runtime
