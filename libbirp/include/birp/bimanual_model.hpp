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

}  // namespace birp
