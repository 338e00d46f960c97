#pragma once

#include <array>
#include <offline/anderson_acceleration.hpp>
#include <offline/defaults.hpp>
#include <offline/horizon_tracker.hpp>
#include <offline/phase_targets.hpp>
#include <string>
#include <vector>

#include <birp/coordinated_tracking.hpp>
#include <birp/linear_system.hpp>
#include <birp/model_blob_format.hpp>

namespace birp::offline {

// How the two arms' motions are generated (method.md section 6):
//   independent     each arm from its fixed frames only (no coordination);
//   leader-follower the leader's motion is given (or generated independently), the follower's
//                   relative frame follows it step by step;
//   synergistic     both unknown: start independent, then Gauss-Seidel leader-follower sweeps
//                   (new left from old right, new right from new left) to a tolerance, the
//                   sweeps Anderson-accelerated (AndersonAcceleration);
//   coordinated     both arms in one stacked Riccati problem with the relative-motion cost;
//   all             coordinated control with the relative frames, iterated like synergistic.
enum class GenerationMode { Independent, LeaderFollower, Synergistic, Coordinated, All };

[[nodiscard]] GenerationMode parse_generation_mode(const std::string& name);  // throws
[[nodiscard]] const char* to_string(GenerationMode mode);

struct GenerationOptions {
  GenerationMode mode = GenerationMode::Synergistic;
  Arm leader = Arm::Left;
  double tolerance = kDefaultGenerationTolerance;  // largest position change between sweeps
  int max_iterations = kDefaultGenerationIterations;
  int acceleration = kDefaultGenerationAcceleration;  // Anderson memory (0: plain sweeps), at
                                                      // most kMaxGenerationAcceleration
};

template <int D>
struct GeneratedMotion {
  std::array<std::vector<Vec<double, 2 * D>>, 2> states;  // [arm][t]: [x; xdot], T states
  double time_step = 0.0;
  int iterations = 1;     // the sweeps run (synergistic, all); 1 otherwise
  double residual = 0.0;  // the last sweep's largest position change
  bool converged = true;  // false: stopped by max_iterations
};

// An iteration cap of at least 1, a tolerance >= 0 and an acceleration memory in range.
[[nodiscard]] inline bool valid_generation_options(const GenerationOptions& options) {
  return options.max_iterations >= 1 && options.tolerance >= 0.0 && options.acceleration >= 0 &&
         options.acceleration <= kMaxGenerationAcceleration;
}

// The mode a model was fitted for: all, synergistic (relative frames), coordinated (relative-
// motion model) or independent.
template <int D>
[[nodiscard]] GenerationMode default_mode(const OfflineModel<D>& model) {
  const bool frames =
      model.arm[0].has_frame(FrameKind::Relative) || model.arm[1].has_frame(FrameKind::Relative);
  if (frames && model.has_relative_model) return GenerationMode::All;
  if (frames) return GenerationMode::Synergistic;
  return model.has_relative_model ? GenerationMode::Coordinated : GenerationMode::Independent;
}

namespace detail {

template <int D>
using States = std::vector<Vec<double, 2 * D>>;

template <int D>
double largest_position_change(const States<D>& a, const States<D>& b) {
  double largest = 0.0;
  for (std::size_t t = 0; t < a.size(); ++t)
    largest = std::max(largest, (a[t].template head<D>() - b[t].template head<D>()).norm());
  return largest;
}

// Both arms' motions as one vector (the accelerator's iterate) and back.
template <int D>
Eigen::VectorXd flatten(const std::array<States<D>, 2>& states) {
  constexpr Eigen::Index N = 2 * D;
  Eigen::VectorXd out(static_cast<Eigen::Index>(states[0].size() + states[1].size()) * N);
  Eigen::Index at = 0;
  for (const States<D>& arm : states) {
    for (const auto& x : arm) {
      out.segment<N>(at) = x;
      at += N;
    }
  }
  return out;
}

template <int D>
void unflatten(const Eigen::VectorXd& in, std::array<States<D>, 2>& states) {
  constexpr Eigen::Index N = 2 * D;
  Eigen::Index at = 0;
  for (States<D>& arm : states) {
    for (auto& x : arm) {
      x = in.segment<N>(at);
      at += N;
    }
  }
}

// Everything one generation needs: per arm the targets with and without the relative frame and
// a tracker, the relative-motion targets, and the stacked tracker of coordinated control. Each
// is bound or factorised when a mode first uses it; begin() forgets them but keeps their
// storage, so that the next generation writes into memory already touched.
template <int D>
class Generator {
 public:
  static constexpr int N = 2 * D;
  using State = Vec<double, N>;
  using Stacked = Vec<double, 2 * N>;

  [[nodiscard]] Status begin(const OfflineModel<D>& model, const OfflineTask<D>& task) {
    model_ = &model;
    task_ = &task;
    for (auto& per_arm : targets_) {
      for (PhaseTargets<D>& t : per_arm)
        t.unbind();
    }
    relative_.unbind();
    for (auto& per_arm : tracker_) {
      for (HorizonTracker<N, D>& t : per_arm)
        t.forget();
    }
    for (HorizonTracker<2 * N, 2 * D>& t : coordinated_)
      t.forget();
    if (const Status s = make_double_integrator<double, D>(model_->timing.time_step, system_);
        !is_ok(s)) {
      return s;
    }
    for (const Arm arm : {Arm::Left, Arm::Right}) {
      const std::size_t h = index(arm);
      x0_[h] = task_->start[h].origin;
      x0_[h].template tail<D>().setZero();
    }
    return Status::Ok;
  }

  // One arm tracking its reference, the relative frame at `other` (ignored without one).
  [[nodiscard]] Status track_arm(Arm arm, bool with_relative_frame, const States<D>& other,
                                 States<D>& out) {
    const std::size_t h = index(arm);
    const PhaseTargets<D>* targets = nullptr;
    if (const Status s = arm_targets(h, with_relative_frame, targets); !is_ok(s)) return s;
    States<D> mean;
    if (const Status s = targets->means(targets->uses_relative_frame() ? other : States<D>{}, mean);
        !is_ok(s)) {
      return s;
    }
    States<D> q(mean.size());
    for (std::size_t t = 0; t < mean.size(); ++t)
      q[t] = targets->precisions()[t] * mean[t];
    HorizonTracker<N, D>& tracker = tracker_[with_relative_frame][h];
    if (!tracker.factorized()) {
      const Mat<double, D, D> R = model_->tracking.control_cost * Mat<double, D, D>::Identity();
      if (const Status s = tracker.factorize(system_, R, targets->precisions()); !is_ok(s))
        return s;
    }
    return tracker.solve(q, x0_[h], out);
  }

  // Both arms in the stacked problem; arm h's relative frame (when used) at others[other(h)].
  [[nodiscard]] Status track_coordinated(bool with_relative_frames,
                                         const std::array<States<D>, 2>& others,
                                         std::array<States<D>, 2>& out) {
    if (!model_->has_relative_model) return Status::InvalidArgument;
    std::array<const PhaseTargets<D>*, 2> targets{};
    std::array<States<D>, 2> mean;
    for (std::size_t h = 0; h < 2; ++h) {
      if (const Status s = arm_targets(h, with_relative_frames, targets[h]); !is_ok(s)) return s;
      if (const Status s = targets[h]->means(
              targets[h]->uses_relative_frame() ? others[1 - h] : States<D>{}, mean[h]);
          !is_ok(s)) {
        return s;
      }
    }
    if (const Status s = bind_relative_motion(); !is_ok(s)) return s;
    States<D> relative_mean;
    if (const Status s = relative_.means({}, relative_mean); !is_ok(s)) return s;
    std::vector<Stacked> q(relative_mean.size());
    for (std::size_t t = 0; t < q.size(); ++t) {
      if (const Status s = coordinated_tracking_information<double, N>(
              targets[0]->precisions()[t] * mean[0][t], targets[1]->precisions()[t] * mean[1][t],
              relative_.precisions()[t] * relative_mean[t], model_->tracking.sigma_ctrl, q[t]);
          !is_ok(s)) {
        return s;
      }
    }
    Stacked x0;
    x0 << x0_[0], x0_[1];
    std::vector<Stacked> stacked;
    auto& tracker = coordinated_[with_relative_frames];
    if (!tracker.factorized()) {
      if (const Status s = factorize_coordinated(targets, tracker); !is_ok(s)) return s;
    }
    if (const Status s = tracker.solve(q, x0, stacked); !is_ok(s)) return s;
    for (std::size_t h = 0; h < 2; ++h) {
      out[h].resize(stacked.size());
      for (std::size_t t = 0; t < stacked.size(); ++t)
        out[h][t] = stacked[t].template segment<N>(static_cast<Eigen::Index>(h) * N);
    }
    return Status::Ok;
  }

 private:
  // Arm h's targets with its relative frame (its whole model) or without it.
  [[nodiscard]] Status arm_targets(std::size_t h, bool with_relative_frame,
                                   const PhaseTargets<D>*& out) {
    PhaseTargets<D>& targets = targets_[with_relative_frame][h];
    out = &targets;
    if (targets.bound()) return Status::Ok;
    const Arm arm = h == 0 ? Arm::Left : Arm::Right;
    if (with_relative_frame) return targets.bind(model_->of(arm), *task_, arm, *model_);
    OfflinePhaseModel<D> fixed_only;
    if (const Status s = without_relative_frame<D>(model_->of(arm), fixed_only); !is_ok(s))
      return s;
    return targets.bind(fixed_only, *task_, arm, *model_);
  }

  [[nodiscard]] Status bind_relative_motion() {
    if (relative_.bound()) return Status::Ok;
    return relative_.bind(model_->relative, *task_, std::nullopt, *model_);
  }

  // The stacked problem's quadratic part: its precisions do not depend on the targets' means.
  [[nodiscard]] Status factorize_coordinated(const std::array<const PhaseTargets<D>*, 2>& targets,
                                             HorizonTracker<2 * N, 2 * D>& tracker) const {
    const Mat<double, 2 * D, 2 * D> stacked_r =
        model_->tracking.control_cost * Mat<double, 2 * D, 2 * D>::Identity();
    return tracker.factorize(stack_systems(system_, system_), stacked_r, relative_.steps(),
                             [&](std::size_t t, Mat<double, 2 * N, 2 * N>& q) {
                               return coordinated_tracking_precision<double, N>(
                                   targets[0]->precisions()[t], targets[1]->precisions()[t],
                                   relative_.precisions()[t], model_->tracking.sigma_ctrl, q);
                             });
  }

  const OfflineModel<D>* model_ = nullptr;
  const OfflineTask<D>* task_ = nullptr;
  LinearSystem<double, N, D> system_;
  std::array<std::array<PhaseTargets<D>, 2>, 2> targets_;  // [with relative frame][arm]
  PhaseTargets<D> relative_;
  std::array<std::array<HorizonTracker<N, D>, 2>, 2> tracker_;  // [with relative frame][arm]
  std::array<HorizonTracker<2 * N, 2 * D>, 2> coordinated_;     // [with relative frames]
  std::array<State, 2> x0_{};
};

// generate_motion without its final check.
template <int D>
[[nodiscard]] Status generate_states(Generator<D>& generator, const OfflineModel<D>& model,
                                     const OfflineTask<D>& task, const GenerationOptions& options,
                                     const std::vector<Vec<double, 2 * D>>& leader,
                                     GeneratedMotion<D>& out) {
  if (!valid_generation_options(options)) return Status::InvalidArgument;
  if (const Status s = generator.begin(model, task); !is_ok(s)) return s;
  out = {};
  out.time_step = model.timing.time_step;
  auto& [left, right] = out.states;
  const States<D> none;
  switch (options.mode) {
    case GenerationMode::Independent:
      for (const Arm arm : {Arm::Left, Arm::Right}) {
        if (const Status s = generator.track_arm(arm, false, none, out.states[index(arm)]);
            !is_ok(s)) {
          return s;
        }
      }
      return Status::Ok;
    case GenerationMode::LeaderFollower: {
      const Arm follower = other(options.leader);
      States<D>& lead = out.states[index(options.leader)];
      if (leader.empty()) {
        if (const Status s = generator.track_arm(options.leader, false, none, lead); !is_ok(s)) {
          return s;
        }
      } else if (leader.size() != model.timing.phase_samples) {
        return Status::InvalidArgument;
      } else {
        lead = leader;
      }
      return generator.track_arm(follower, true, lead, out.states[index(follower)]);
    }
    case GenerationMode::Synergistic:
    case GenerationMode::All: {
      const bool all = options.mode == GenerationMode::All;
      if (all) {
        if (const Status s = generator.track_coordinated(false, {}, out.states); !is_ok(s))
          return s;
      } else {
        for (const Arm arm : {Arm::Left, Arm::Right}) {
          if (const Status s = generator.track_arm(arm, false, none, out.states[index(arm)]);
              !is_ok(s)) {
            return s;
          }
        }
      }
      out.converged = false;
      AndersonAcceleration acceleration(static_cast<std::size_t>(options.acceleration));
      for (out.iterations = 1; out.iterations <= options.max_iterations; ++out.iterations) {
        const std::array<States<D>, 2> previous = out.states;
        if (all) {
          if (const Status s = generator.track_coordinated(true, previous, out.states); !is_ok(s)) {
            return s;
          }
        } else {
          if (const Status s = generator.track_arm(Arm::Left, true, right, left); !is_ok(s))
            return s;
          if (const Status s = generator.track_arm(Arm::Right, true, left, right); !is_ok(s)) {
            return s;
          }
        }
        out.residual = std::max(largest_position_change<D>(left, previous[0]),
                                largest_position_change<D>(right, previous[1]));
        if (out.residual <= options.tolerance) {
          out.converged = true;
          return Status::Ok;
        }
        if (out.iterations < options.max_iterations) {
          unflatten<D>(acceleration.next(flatten<D>(previous), flatten<D>(out.states)), out.states);
        }
      }
      out.iterations = options.max_iterations;
      return Status::Ok;
    }
    case GenerationMode::Coordinated:
      return generator.track_coordinated(false, {}, out.states);
  }
  return Status::InvalidArgument;
}

}  // namespace detail

using blob::kMaxPlausiblePosition;

// Generates both arms' motions on the model's phase grid, starting at rest at the task's starts
// (method.md section 6). `leader` (leader-follower only, may be empty: then the leader's motion
// is generated from its fixed frames) holds the leader's T states. InvalidArgument for a mode
// the model cannot do (coordinated without a relative-motion model) or a leader of the wrong
// length or a motion farther than kMaxPlausiblePosition from the origin; NonFinite for one that
// left the floating-point range (both from an absurd task or leader: never an output); the
// failing libbirp call's status otherwise.
//
// The generator keeps its storage between calls: the next generation writes the targets, the
// Riccati steps and the buffers again instead of allocating and faulting them in again (on this
// project's machines first-touch page faults were more than half of a D = 7 generation). Keep
// one where many large motions are generated (generate_motion below makes a fresh one).
template <int D>
class MotionGenerator {
 public:
  [[nodiscard]] Status generate(const OfflineModel<D>& model, const OfflineTask<D>& task,
                                const GenerationOptions& options,
                                const std::vector<Vec<double, 2 * D>>& leader,
                                GeneratedMotion<D>& out) {
    if (const Status s = detail::generate_states<D>(generator_, model, task, options, leader, out);
        !is_ok(s)) {
      return s;
    }
    for (const detail::States<D>& states : out.states) {
      for (const Vec<double, 2 * D>& x : states) {
        if (!x.allFinite()) return Status::NonFinite;
        if (x.template head<D>().cwiseAbs().maxCoeff() > kMaxPlausiblePosition) {
          return Status::InvalidArgument;
        }
      }
    }
    return Status::Ok;
  }

 private:
  detail::Generator<D> generator_;
};

// One generation, with storage of its own.
template <int D>
[[nodiscard]] Status generate_motion(const OfflineModel<D>& model, const OfflineTask<D>& task,
                                     const GenerationOptions& options,
                                     const std::vector<Vec<double, 2 * D>>& leader,
                                     GeneratedMotion<D>& out) {
  MotionGenerator<D> generator;
  return generator.generate(model, task, options, leader, out);
}

extern template Status generate_motion<2>(const OfflineModel<2>&, const OfflineTask<2>&,
                                          const GenerationOptions&,
                                          const std::vector<Vec<double, 4>>&, GeneratedMotion<2>&);
extern template Status generate_motion<3>(const OfflineModel<3>&, const OfflineTask<3>&,
                                          const GenerationOptions&,
                                          const std::vector<Vec<double, 6>>&, GeneratedMotion<3>&);

}  // namespace birp::offline
