#pragma once

#include <array>
#include <span>

#include <birp/bounded_precision.hpp>
#include <birp/phase_model.hpp>
#include <birp/phase_weights.hpp>
#include <birp/product_of_experts.hpp>
#include <birp/task_frame.hpp>

namespace birp {

// A phase model bound to a task: the reference (the moment-matched mean of the per-component
// products of experts) and its tracking precision at any phase, for any position of the
// relative frame, at the cost of a few matrix-vector products (method.md sections 5 and 7).
//
// bind() does all the work that depends only on the frames' rotations and on the fixed frames'
// positions: per component the product's precision Lambda_k and, because every expert's mean is
// affine in s and in the relative frame's origin b_c, the product's mean in the form
//   mu_k(s, b_c) = m0_k + m1_k s + G_k b_c.
// mean() then costs K small matrix-vector products. The tracking precision is
// Q(s) = bounded((sum_k h_k(s) Sigma_k)^-1) with Sigma_k = Lambda_k^-1: it depends on the phase
// only (docs/method-notes.md, "The tracking precision"), so a tracker's quadratic part stays
// valid while frames only translate.
template <typename S, int D, int K, int P>
class PhaseReference {
 public:
  static constexpr int N = 2 * D;
  using Model = PhaseModel<S, D, K, P>;

  // frames: one per model frame (resolve_frames); the Relative slot's rotation is used, its
  // origin is not. min/max_precision bound Q (bounded_precision).
  [[nodiscard]] Status bind(const Model& model, std::span<const TaskFrame<S, D>> frames,
                            S min_precision, S max_precision) {
    bound_ = false;
    if (model.components == 0 || model.components > kSlots<K> || model.frames == 0 ||
        model.frames > kSlots<P> || frames.size() != model.frames) {
      return Status::InvalidArgument;
    }
    if (!std::isfinite(min_precision) || !std::isfinite(max_precision)) return Status::NonFinite;
    if (!(min_precision > S(0)) || !(max_precision >= min_precision))
      return Status::InvalidArgument;
    relative_ = -1;
    for (std::size_t j = 0; j < model.frames; ++j) {
      if (const Status s = validate(frames[j]); !is_ok(s)) return s;
      if (model.frame[j].kind == FrameKind::Relative) {
        if (relative_ >= 0) return Status::InvalidArgument;  // one relative frame at most
        relative_ = static_cast<int>(j);
      }
    }
    std::array<Mat<S, N, N>, kSlots<P>> precisions;
    std::array<S, kSlots<P>> weights{};
    for (std::size_t k = 0; k < model.components; ++k) {
      const PhaseComponent<S, D, P>& c = model.component[k];
      if (const Status s = PhasePrior<S>::make(c.prior, c.phase_mean, c.phase_variance, phase_[k]);
          !is_ok(s)) {
        return s;
      }
      for (std::size_t j = 0; j < model.frames; ++j) {
        Mat<S, N, N> precision;
        if (const Status s = invert_positive_definite<S, N>(c.in_frame[j].covariance, precision);
            !is_ok(s)) {
          return s;
        }
        precisions[j] = rotate_to_world(frames[j], precision);
        weights[j] = model.frame[j].weight;
      }
      ProductOfExperts<S, N, P> product;
      if (const Status s = product.set_precisions({precisions.data(), model.frames},
                                                  {weights.data(), model.frames});
          !is_ok(s)) {
        return s;
      }
      Vec<S, N> offset = Vec<S, N>::Zero();  // information at s = 0, b_c = 0
      Vec<S, N> slope = Vec<S, N>::Zero();   // its derivative in s
      for (std::size_t j = 0; j < model.frames; ++j) {
        const Mat<S, N, N>& weighted = product.weighted_precision(j);
        const AffineConditional<S, 1, N>& conditional = c.in_frame[j];
        // The relative frame's origin enters per step through G, never from `frames`.
        const bool moving = static_cast<int>(j) == relative_;
        offset += weighted * (moving ? rotate_to_world(frames[j], conditional.offset)
                                     : mean_to_world(frames[j], conditional.offset));
        slope += weighted * rotate_to_world(frames[j], Vec<S, N>(conditional.slope.col(0)));
      }
      Bound& b = component_[k];
      b.mean_offset = product.factor().solve(offset);
      b.mean_slope = product.factor().solve(slope);
      b.relative_gain = relative_ >= 0 ? product.factor().solve(product.weighted_precision(
                                             static_cast<std::size_t>(relative_)))
                                       : Mat<S, N, N>::Zero();
      b.covariance = product.covariance();
    }
    components_ = model.components;
    min_precision_ = min_precision;
    max_precision_ = max_precision;
    bound_ = true;
    return Status::Ok;
  }

  [[nodiscard]] Status weights_at(S phase, PhaseWeights<S, K>& out) const {
    if (!bound_) return Status::InvalidArgument;
    return phase_weights<S, K>({phase_.data(), components_}, phase, out);
  }

  // The reference state at those weights with the relative frame at relative_origin (the other
  // arm's [x; xdot]; ignored by a model without a relative frame).
  [[nodiscard]] Vec<S, N> mean(const PhaseWeights<S, K>& w,
                               const Vec<S, N>& relative_origin) const {
    Vec<S, N> out = Vec<S, N>::Zero();
    for (std::size_t k = 0; k < components_; ++k) {
      const Bound& b = component_[k];
      out += w.h[k] * (b.mean_offset + b.mean_slope * w.phase + b.relative_gain * relative_origin);
    }
    return out;
  }

  // Q at those weights.
  [[nodiscard]] Status precision(const PhaseWeights<S, K>& w, Mat<S, N, N>& out) const {
    if (!bound_) return Status::InvalidArgument;
    Mat<S, N, N> covariance = w.h[0] * component_[0].covariance;  // bound: one component at least
    for (std::size_t k = 1; k < components_; ++k)
      covariance += w.h[k] * component_[k].covariance;
    symmetrize(covariance);
    return bounded_symmetric_precision<S, N>(covariance, min_precision_, max_precision_, out);
  }

  [[nodiscard]] bool bound() const { return bound_; }
  [[nodiscard]] bool uses_relative_frame() const { return relative_ >= 0; }

 private:
  struct Bound {
    Vec<S, N> mean_offset = Vec<S, N>::Zero();           // m0
    Vec<S, N> mean_slope = Vec<S, N>::Zero();            // m1
    Mat<S, N, N> relative_gain = Mat<S, N, N>::Zero();   // G
    Mat<S, N, N> covariance = Mat<S, N, N>::Identity();  // Sigma_k = Lambda_k^-1
  };

  std::array<Bound, kSlots<K>> component_{};
  std::array<PhasePrior<S>, kSlots<K>> phase_{};
  std::size_t components_ = 0;
  int relative_ = -1;
  S min_precision_ = S(1);
  S max_precision_ = S(1);
  bool bound_ = false;
};

}  // namespace birp
