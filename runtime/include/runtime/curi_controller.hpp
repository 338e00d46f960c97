#pragma once

#include <runtime/controller.hpp>

#include <birp/curi_arms.hpp>

namespace birp::runtime {

// The documented default instantiation for CURI: position D = 3, up to 8 components and 4 frames
// per arm model (start, end, an object, relative), a horizon of up to 100 steps, 7 joints, double
// precision (the controllers it targets, Cortex-A53 and Cortex-M7, have double-precision FPUs).
inline constexpr int kCuriComponents = 8;
inline constexpr int kCuriFrames = 4;
inline constexpr int kCuriHorizon = 100;
using CuriController =
    Controller<double, kCuriComponents, kCuriFrames, kCuriHorizon, curi::kArmJoints>;
using CuriChains = CuriController::Chains;

// A compact configuration for a microcontroller with 64 kB of flash and 128 kB of RAM (a
// Cortex-M7 or M4F; tests/mcu's compact image, numbers in docs/cross-compiling.md): float, up to
// 3 components and 3 frames per arm model (the golden test model's left arm has 2 components
// over start, end and relative frames, its right arm 3 over start and an object), the default
// horizon of 50 steps as its capacity, 7 joints.
inline constexpr int kCompactComponents = 3;
inline constexpr int kCompactFrames = 3;
inline constexpr int kCompactHorizon = 50;
using CompactCuriController =
    Controller<float, kCompactComponents, kCompactFrames, kCompactHorizon, curi::kArmJoints>;

// How this robot is built and what its hands hold: configuration, not constants (curi.md).
struct CuriArmSetup {
  curi::TorsoAngles torso{};
  curi::ArmMount mount = curi::ArmMount::V2;
  curi::Tool tool = curi::Tool::HandTcp;
};

[[nodiscard]] Status make_curi_chains(const CuriArmSetup& setup, CuriChains& out);

// curi::ready_posture for the controller's arm index.
[[nodiscard]] Vec<double, curi::kArmJoints> curi_ready_posture(Arm arm);

// ControllerConfig defaults with CURI's rest postures.
[[nodiscard]] ControllerConfig<double, curi::kArmJoints> curi_default_config();

}  // namespace birp::runtime
