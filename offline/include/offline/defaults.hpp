#pragma once

namespace birp::offline {

// The documented defaults of `birp fit` and `birp generate` (docs/method-notes.md, "Defaults":
// what each is and, for the sigmas, the sweep they were chosen by).
inline constexpr int kDefaultComponents = 5;
inline constexpr int kDefaultPhaseSamples = 100;
inline constexpr double kDefaultRegularizer = 1e-4;
inline constexpr double kDefaultEmTolerance = 1e-8;
inline constexpr int kDefaultEmIterations = 300;
inline constexpr double kDefaultSigmaRepr = 20.0;
inline constexpr double kDefaultSigmaCtrl = 100.0;
inline constexpr double kDefaultControlCost = 1e-2;
inline constexpr double kDefaultMinPrecision = 1e-2;
inline constexpr double kDefaultMaxPrecision = 1e6;
inline constexpr double kDefaultGenerationTolerance = 1e-4;
inline constexpr int kDefaultGenerationIterations = 500;
inline constexpr int kDefaultGenerationAcceleration = 10;  // Anderson memory of the sweeps
inline constexpr int kMaxGenerationAcceleration = 100;     // each kept difference is a motion

}  // namespace birp::offline
