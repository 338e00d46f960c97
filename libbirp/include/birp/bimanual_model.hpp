#pragma once

#include <birp/phase_model.hpp>

namespace birp {

enum class Arm : std::uint8_t { Left = 0, Right = 1 };

[[nodiscard]] constexpr Arm other(Arm arm) {
  return arm == Arm::Left ? Arm::Right : Arm::Left;
}
[[nodiscard]] constexpr std::size_t index(Arm arm) {
  return arm == Arm::Left ? 0 : 1;
}

// How the model's motions are timed and tracked. The phase grid is the one the model was fitted
// on: T samples over the demonstrations' mean duration.
template <typename S>
struct ModelTiming {
  S duration = S(1);      // s, the demonstrations' mean duration
  S time_step = S(0.01);  // s, duration / (phase_samples - 1): the tracker's step
  std::uint16_t phase_samples = 101;
};

template <typename S>
struct TrackingParameters {
  S control_cost = S(1e-2);   // r in R = r I (acceleration cost)
  S sigma_ctrl = S(0);        // weight of the relative-motion cost (0: not used)
  S min_precision = S(1e-2);  // floor of Q's eigenvalues (bounded_precision)
  S max_precision = S(1e6);   // ceiling of Q's eigenvalues
};

// Everything a model blob holds: one phase model per arm, optionally the relative-motion model
// (c = x_left - x_right, for coordination in control), timing and tracking parameters.
template <typename S, int D, int K, int P>
struct BimanualModel {
  using Phase = PhaseModel<S, D, K, P>;
  static constexpr std::size_t kLabelSize = 40;

  std::array<Phase, 2> arm{};  // indexed by index(Arm)
  Phase relative{};
  bool has_relative_model = false;
  ModelTiming<S> timing{};
  TrackingParameters<S> tracking{};
  std::array<char, kLabelSize> label{};  // NUL-padded ASCII, for humans

  [[nodiscard]] const Phase& of(Arm a) const { return arm[index(a)]; }
  [[nodiscard]] Phase& of(Arm a) { return arm[index(a)]; }
};

// Whether a phase model observes the other arm: a relative frame with a positive weight.
template <typename S, int D, int K, int P>
[[nodiscard]] bool uses_relative_frame(const PhaseModel<S, D, K, P>& model) {
  for (std::size_t j = 0; j < model.frames && j < model.frame.size(); ++j) {
    if (model.frame[j].kind == FrameKind::Relative && model.frame[j].weight > S(0)) return true;
  }
  return false;
}

// Whether the model's controller couples the arms by the relative-motion cost.
template <typename S, int D, int K, int P>
[[nodiscard]] bool uses_relative_motion(const BimanualModel<S, D, K, P>& model) {
  return model.has_relative_model && model.tracking.sigma_ctrl > S(0);
}

// The model's coordination in birp fit's terms: repr when an arm's model has a relative frame,
// ctrl when the relative-motion cost couples the arms, all for both, none for neither.
template <typename S, int D, int K, int P>
[[nodiscard]] const char* coordination_name(const BimanualModel<S, D, K, P>& model) {
  const bool repr = uses_relative_frame(model.arm[0]) || uses_relative_frame(model.arm[1]);
  const bool ctrl = uses_relative_motion(model);
  return repr ? (ctrl ? "all" : "repr") : (ctrl ? "ctrl" : "none");
}

}  // namespace birp
