#pragma once

#include <array>

#include <birp/phase_model.hpp>
#include <birp/unit_quaternion.hpp>

namespace birp {

// A phase-conditioned TP-GMM over a hand's pose (docs/method-notes.md "Orientation"): the
// position model's PhaseModel at D = 6, whose 12 coordinates [p; u; v; w] are, for component k
// in frame j, a chart at the component's mean orientation base[k][j] there (u = Log_base(q)),
// plus those mean orientations.
template <typename S, int K, int P>
struct PoseModel {
  static constexpr int kPose = 6;
  using Chart = PhaseModel<S, kPose, K, P>;

  using Bases = std::array<std::array<Quaternion<S>, kSlots<P>>, kSlots<K>>;

  Chart chart{};
  Bases base = identity_bases();

 private:
  // Eigen's Quaternion() leaves its coefficients unset; unused slots hold the identity.
  [[nodiscard]] static Bases identity_bases() {
    Bases bases;
    for (auto& component : bases)
      component.fill(Quaternion<S>::Identity());
    return bases;
  }
};

}  // namespace birp
