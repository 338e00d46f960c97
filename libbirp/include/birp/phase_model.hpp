#pragma once

#include <array>
#include <cstdint>

#include <birp/affine_conditional.hpp>

namespace birp {

// What a frame of a model is attached to. The model holds only the kind; the task supplies the
// pose (TaskParameters) when the model is used.
enum class FrameKind : std::uint8_t {
  Start = 0,          // the arm's own start pose
  End = 1,            // the arm's own end (goal) pose
  Object = 2,         // the pose of object `object` of the task
  Relative = 3,       // the other arm's state [x; xdot] at every step: the relative frame
  RelativeStart = 4,  // relative-motion model: x_left - x_right at the start
  RelativeEnd = 5,    // relative-motion model: x_left - x_right at the end
};

template <typename S>
struct ModelFrame {
  FrameKind kind = FrameKind::Start;
  std::uint8_t object = 0;  // for FrameKind::Object
  S weight = S(1);          // the expert's exponent in the product: sigma_repr for Relative
};

// One component of a phase-conditioned TP-GMM: its prior, its marginal over the phase s, and
// in every frame j the conditional p(zeta_j | s) of its Gaussian over [s; zeta_j] (GMR form:
// mean affine in s, constant covariance; method.md section 4).
template <typename S, int D, int P>
struct PhaseComponent {
  S prior = S(0);
  S phase_mean = S(0);
  S phase_variance = S(1);
  std::array<AffineConditional<S, 1, 2 * D>, kSlots<P>> in_frame{};
};

// A TP-GMM over one arm's (or the relative motion's) state xi = [x; xdot] in R^2D with the phase
// as input: at most K components and P frames (fixed capacity), `components` and `frames` used.
template <typename S, int D, int K, int P>
struct PhaseModel {
  static constexpr int kDimension = D;
  static constexpr int kState = 2 * D;
  static constexpr int kMaxComponents = K;
  static constexpr int kMaxFrames = P;

  std::size_t components = 0;
  std::size_t frames = 0;
  std::array<ModelFrame<S>, kSlots<P>> frame{};
  std::array<PhaseComponent<S, D, P>, kSlots<K>> component{};

  [[nodiscard]] bool has_frame(FrameKind kind) const {
    for (std::size_t j = 0; j < frames; ++j) {
      if (frame[j].kind == kind) return true;
    }
    return false;
  }
};

}  // namespace birp
