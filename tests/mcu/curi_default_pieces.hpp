#pragma once

// libbirp's fixed-size pieces in the CURI default configuration, as the runtime's cycle holds
// them: one arm's position-velocity state (D = 3), K = 8 components with P = 4 frames each, a
// horizon of N = 100, CURI's left arm. A stand-in for the runtime's Controller: when that lands,
// footprint_main.cpp instantiates the Controller instead and this file goes.

#include <array>

#include <birp/curi_arms.hpp>
#include <birp/inverse_kinematics.hpp>
#include <birp/linear_quadratic_tracker.hpp>
#include <birp/product_of_experts.hpp>

namespace birp::mcu {

inline constexpr int kPositionAxes = 3;
inline constexpr int kState = 2 * kPositionAxes;
inline constexpr int kComponents = 8;
inline constexpr int kFrames = 4;
inline constexpr int kHorizon = 100;
inline constexpr int kJoints = curi::kArmJoints;

// The scalar a core computes in natively: double with a double-precision FPU (Cortex-M7's
// FPv5-D16, every A-profile core), float with a single-precision one (Cortex-M4F's FPv4-SP).
#if defined(__ARM_FP) && (__ARM_FP & 0x8) == 0
using CuriScalar = float;
#else
using CuriScalar = double;
#endif

template <typename S>
struct CuriDefaultPieces {
  std::array<ProductOfExperts<S, kState, kFrames>, kComponents> products;
  FixedHorizonTracker<S, kState, kPositionAxes, kHorizon> tracker;
  LinearSystem<S, kState, kPositionAxes> system;
  Mat<S, kPositionAxes, kPositionAxes> control_cost =
      Mat<S, kPositionAxes, kPositionAxes>::Identity();
  SerialChain<S, kJoints> arm;
  IkOptions<S, kJoints> ik_options;
};

}  // namespace birp::mcu
