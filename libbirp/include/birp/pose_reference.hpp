#pragma once

#include <array>
#include <span>

#include <birp/linear_algebra.hpp>
#include <birp/phase_weights.hpp>
#include <birp/pose_model.hpp>
#include <birp/pose_product_of_experts.hpp>
#include <birp/quaternion_mean.hpp>

namespace birp {

// A pose model bound to a task: the reference pose at any phase, for any pose of the relative
// frame (docs/method-notes.md "Orientation"). Per component, every frame's expert is its GMR
// mean at the phase put into the world and its precision turned with the frame; the experts are
// multiplied on the manifold (multiply_pose_experts); the components' products are mixed by
// their responsibilities, the orientation as their weighted Karcher mean. Unlike the position
// reference nothing is affine in the frames, so every evaluation iterates: K products.
//
// An expert's covariance lives in the tangent space at its component's base; it is used at the
// expert's mean Exp_base(u(s)), the body-axes identification u -> u of the two tangent spaces,
// which is exact at u = 0 and off by O(|u|) of the spread's orientation part otherwise.
template <typename S, int K, int P>
class PoseReference {
 public:
  static constexpr int T = kPoseTangent;
  using Model = PoseModel<S, K, P>;

  // frames: one per model frame; the Relative slot's is not used (see mean()). A model without
  // such a frame ignores the relative pose given to mean(). The model is read, not copied: it
  // must outlive the binding (it is the validated, const model of a controller).
  [[nodiscard]] Status bind(const Model& model, std::span<const PoseState<S>> frames) {
    bound_ = false;
    const auto& chart = model.chart;
    if (chart.components == 0 || chart.components > kSlots<K> || chart.frames == 0 ||
        chart.frames > kSlots<P> || frames.size() != chart.frames) {
      return Status::InvalidArgument;
    }
    relative_ = -1;
    for (std::size_t j = 0; j < chart.frames; ++j) {
      if (chart.frame[j].kind == FrameKind::Relative) {
        if (relative_ >= 0) return Status::InvalidArgument;  // one relative frame at most
        relative_ = static_cast<int>(j);
        continue;
      }
      if (const Status s = validate_frame(frames[j]); !is_ok(s)) return s;
      frame_[j] = frames[j];
      frame_[j].orientation.normalize();
    }
    for (std::size_t k = 0; k < chart.components; ++k) {
      const PhaseComponent<S, Model::kPose, P>& c = chart.component[k];
      if (const Status s = PhasePrior<S>::make(c.prior, c.phase_mean, c.phase_variance, phase_[k]);
          !is_ok(s)) {
        return s;
      }
      for (std::size_t j = 0; j < chart.frames; ++j) {
        if (!model.base[k][j].coeffs().allFinite()) return Status::NonFinite;
        if (const Status s =
                invert_positive_definite<S, T>(c.in_frame[j].covariance, precision_[k][j]);
            !is_ok(s)) {
          return s;
        }
        if (static_cast<int>(j) != relative_) {
          precision_[k][j] = pose_tangent_to_world(frame_[j], precision_[k][j]);
        }
      }
    }
    model_ = &model;
    bound_ = true;
    return Status::Ok;
  }

  [[nodiscard]] Status weights_at(S phase, PhaseWeights<S, K>& out) const {
    if (!bound_) return Status::InvalidArgument;
    return phase_weights<S, K>({phase_.data(), model_->chart.components}, phase, out);
  }

  // The reference at those weights with the relative frame at `relative` (the other hand's
  // state): its mean, and the responsibility-weighted sum of the components' covariances (each
  // in its own product's tangent space, identified u -> u as above). Components whose weight is
  // below 1e-9 are left out. The iteration's statuses pass through (NotConverged included).
  [[nodiscard]] Status mean(const PhaseWeights<S, K>& w, const PoseState<S>& relative,
                            const ManifoldIteration<S>& iteration, PoseGaussian<S>& out) const {
    if (!bound_) return Status::InvalidArgument;
    PoseState<S> leader = relative;
    if (relative_ >= 0) {
      if (const Status s = validate_frame(relative); !is_ok(s)) return s;
      leader.orientation.normalize();
    }
    const auto& chart = model_->chart;
    std::array<PoseExpert<S>, kSlots<P>> experts;
    std::array<Quaternion<S>, kSlots<K>> orientations;
    std::array<S, kSlots<K>> weights{};
    std::size_t used = 0;
    PoseGaussian<S> mixture;
    mixture.covariance.setZero();
    S total = S(0);
    for (std::size_t k = 0; k < chart.components; ++k) {
      if (!(w.h[k] >= S(1e-9))) continue;
      for (std::size_t j = 0; j < chart.frames; ++j) {
        const bool moving = static_cast<int>(j) == relative_;
        const PoseState<S>& frame = moving ? leader : frame_[j];
        const Vec<S, T> local = chart.component[k].in_frame[j].mean_at(w.phase);
        const PoseState<S> local_state =
            pose_exp(PoseState<S>{Vec<S, 3>::Zero(), model_->base[k][j]}, local);
        experts[j] = {pose_to_world(frame, local_state),
                      moving ? pose_tangent_to_world(frame, precision_[k][j]) : precision_[k][j],
                      chart.frame[j].weight};
      }
      PoseGaussian<S> product;
      if (const Status s =
              multiply_pose_experts<S, P>({experts.data(), chart.frames}, iteration, product);
          !is_ok(s)) {
        return s;
      }
      mixture.mean.position += w.h[k] * product.mean.position;
      mixture.mean.linear_velocity += w.h[k] * product.mean.linear_velocity;
      mixture.mean.angular_velocity += w.h[k] * product.mean.angular_velocity;
      mixture.covariance += w.h[k] * product.covariance;
      orientations[used] = product.mean.orientation;
      weights[used] = w.h[k];
      total += w.h[k];
      ++used;
    }
    if (used == 0) return Status::InvalidArgument;  // weights not from weights_at
    if (const Status s = quaternion_mean<S>({orientations.data(), used}, {weights.data(), used},
                                            iteration, mixture.mean.orientation);
        !is_ok(s)) {
      return s;
    }
    const S scale = S(1) / total;
    mixture.mean.position *= scale;
    mixture.mean.linear_velocity *= scale;
    mixture.mean.angular_velocity *= scale;
    mixture.covariance *= scale;
    symmetrize(mixture.covariance);
    out = mixture;
    return Status::Ok;
  }

  [[nodiscard]] bool bound() const { return bound_; }
  [[nodiscard]] bool uses_relative_frame() const { return relative_ >= 0; }

 private:
  // A frame's pose must be finite with a unit quaternion (to 1e-4, as decoded from a bus; it is
  // normalised before use).
  [[nodiscard]] static Status validate_frame(const PoseState<S>& frame) {
    if (!all_finite(frame)) return Status::NonFinite;
    if (std::abs(frame.orientation.norm() - S(1)) > S(1e-4)) return Status::InvalidArgument;
    return Status::Ok;
  }

  const Model* model_ = nullptr;
  std::array<PoseState<S>, kSlots<P>> frame_{};
  // Per component and frame the expert's precision: in the world for the fixed frames, in the
  // frame for the relative one (turned per evaluation).
  std::array<std::array<Mat<S, T, T>, kSlots<P>>, kSlots<K>> precision_{};
  std::array<PhasePrior<S>, kSlots<K>> phase_{};
  int relative_ = -1;
  bool bound_ = false;
};

}  // namespace birp
