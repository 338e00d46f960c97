#pragma once

#include <type_traits>

#include <birp/bimanual_model.hpp>
#include <birp/pose_model.hpp>

namespace birp {

// What a pose model blob (format 2.0, docs/model-blob.md) holds: one pose model per hand, and
// optionally the relative-motion model over positions (c = x_left - x_right, as in
// BimanualModel: coordination in control stays positional), timing and tracking parameters.
template <typename S, int K, int P>
struct BimanualPoseModel {
  using Pose = PoseModel<S, K, P>;
  using Relative = PhaseModel<S, 3, K, P>;
  static constexpr std::size_t kLabelSize = BimanualModel<S, 3, K, P>::kLabelSize;

  std::array<Pose, 2> arm{};  // indexed by index(Arm)
  Relative relative{};
  bool has_relative_model = false;
  ModelTiming<S> timing{};
  TrackingParameters<S> tracking{};
  std::array<char, kLabelSize> label{};  // NUL-padded ASCII, for humans

  [[nodiscard]] const Pose& of(Arm a) const { return arm[index(a)]; }
  [[nodiscard]] Pose& of(Arm a) { return arm[index(a)]; }
};

template <typename Model>
inline constexpr bool is_pose_model = false;
template <typename S, int K, int P>
inline constexpr bool is_pose_model<BimanualPoseModel<S, K, P>> = true;

// Hand h's phase model (a pose model's chart) and base orientations (nullptr for a position
// model): for the code that reads or writes both kinds of model alike. Model may be const.
template <typename Model>
[[nodiscard]] auto& arm_chart(Model& model, std::size_t h) {
  if constexpr (is_pose_model<std::remove_const_t<Model>>) {
    return model.arm[h].chart;
  } else {
    return model.arm[h];
  }
}
template <typename Model>
[[nodiscard]] auto arm_bases(Model& model, std::size_t h) {
  if constexpr (is_pose_model<std::remove_const_t<Model>>) {
    return &model.arm[h].base;
  } else {
    return nullptr;
  }
}

}  // namespace birp
