#pragma once

#include <offline/model_capacity.hpp>
#include <optional>
#include <vector>

#include <birp/phase_reference.hpp>

namespace birp::offline {

// One model's tracking targets on its phase grid s_t = t / (T - 1), through libbirp's
// PhaseReference (the runtime computes its reference the same way from the same blob): the
// precisions Q_t once, the means mu_t for any trajectory of the relative frame.
template <int D>
class PhaseTargets {
 public:
  static constexpr int N = 2 * D;
  using State = Vec<double, N>;
  using Precision = Mat<double, N, N>;

  // `arm` is the arm whose model it is; none for the relative-motion model.
  [[nodiscard]] Status bind(const OfflinePhaseModel<D>& model, const OfflineTask<D>& task,
                            std::optional<Arm> arm, const OfflineModel<D>& owner) {
    bound_ = false;
    std::array<TaskFrame<double, D>, kSlots<kMaxFrames>> frames;
    if (const Status s = arm ? resolve_frames(task, *arm, model, frames)
                             : resolve_relative_motion_frames(task, model, frames);
        !is_ok(s)) {
      return s;
    }
    const TrackingParameters<double>& tracking = owner.tracking;
    if (const Status s = reference_.bind(model, {frames.data(), model.frames},
                                         tracking.min_precision, tracking.max_precision);
        !is_ok(s)) {
      return s;
    }
    const std::size_t T = owner.timing.phase_samples;
    if (T < 2) return Status::InvalidArgument;
    weights_.resize(T);
    precision_.resize(T);
    for (std::size_t t = 0; t < T; ++t) {
      const double phase = static_cast<double>(t) / static_cast<double>(T - 1);
      if (const Status s = reference_.weights_at(phase, weights_[t]); !is_ok(s)) return s;
      if (const Status s = reference_.precision(weights_[t], precision_[t]); !is_ok(s)) return s;
    }
    bound_ = true;
    return Status::Ok;
  }

  // mu_t with the relative frame at relative[t] (the other arm's state); `relative` may be empty
  // for a model without a relative frame.
  [[nodiscard]] Status means(const std::vector<State>& relative, std::vector<State>& out) const {
    if (reference_.uses_relative_frame() && relative.size() != weights_.size()) {
      return Status::InvalidArgument;
    }
    out.resize(weights_.size());
    for (std::size_t t = 0; t < weights_.size(); ++t) {
      out[t] = reference_.mean(weights_[t], relative.empty() ? State::Zero().eval() : relative[t]);
      if (!out[t].allFinite()) return Status::NonFinite;
    }
    return Status::Ok;
  }

  [[nodiscard]] const std::vector<Precision>& precisions() const { return precision_; }
  [[nodiscard]] bool uses_relative_frame() const { return reference_.uses_relative_frame(); }
  [[nodiscard]] std::size_t steps() const { return weights_.size(); }
  [[nodiscard]] bool bound() const { return bound_; }
  void unbind() { bound_ = false; }  // keeps the storage for the next bind

 private:
  PhaseReference<double, D, kMaxComponents, kMaxFrames> reference_;
  std::vector<PhaseWeights<double, kMaxComponents>> weights_;
  std::vector<Precision> precision_;
  bool bound_ = false;
};

// The model without its relative frame (the fixed frames' product only), where the other arm's
// motion is not known yet; the model itself when it has none. InvalidArgument when the relative
// frame is its only frame.
template <int D>
[[nodiscard]] Status without_relative_frame(const OfflinePhaseModel<D>& model,
                                            OfflinePhaseModel<D>& out) {
  out = model;
  std::size_t kept = 0;
  for (std::size_t j = 0; j < model.frames; ++j) {
    if (model.frame[j].kind == FrameKind::Relative) continue;
    out.frame[kept] = model.frame[j];
    for (std::size_t k = 0; k < model.components; ++k)
      out.component[k].in_frame[kept] = model.component[k].in_frame[j];
    ++kept;
  }
  out.frames = kept;
  return kept == 0 ? Status::InvalidArgument : Status::Ok;
}

}  // namespace birp::offline
