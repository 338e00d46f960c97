#pragma once

// The layout of a model blob (docs/model-blob.md), shared by the reader here and the writer in
// offline/: every offset and size is defined once, in this file.

#include <array>
#include <cstddef>
#include <cstdint>

namespace birp::blob {

inline constexpr std::array<char, 8> kMagic{'B', 'I', 'R', 'P', 'M', 'O', 'D', 'L'};
// Format 2.0 adds pose models (orientation); position models are still written as 1.0, which
// 1.0 readers run, and read by this reader as 1.0 or 2.0.
inline constexpr std::uint16_t kVersionMajor = 2;
inline constexpr std::uint16_t kVersionMinor = 0;
inline constexpr std::uint16_t kPositionVersionMajor = 1;
inline constexpr std::uint32_t kByteOrderMark = 0x01020304U;
inline constexpr std::uint32_t kSwappedByteOrderMark =
    0x04030201U;                              // as a big-endian writer leaves it
inline constexpr std::uint8_t kRealSize = 4;  // binary32
inline constexpr std::size_t kMaxObjectIndex = 15;

// What the validator takes as a usable model (docs/model-blob.md, "Plausible magnitudes"): finite
// but absurd values (an offset of 1e38, a control cost of 1e38) make no motion, or one of 1e35 m.
// Positions and velocities are in the data's units: no task of a two-armed robot, nor the paper's
// 2-D examples, reaches this far from its origin.
inline constexpr double kMaxPlausiblePosition = 1e3;
inline constexpr double kMaxSlope = 1e6;  // d mean / ds: kMaxPlausiblePosition per 1/1000 of s
inline constexpr double kMaxVariance = kMaxPlausiblePosition * kMaxPlausiblePosition;
inline constexpr double kMaxDuration = 3600.0;      // s
inline constexpr double kMaxPhaseVariance = 100.0;  // s is in [0, 1]
inline constexpr double kPhaseMeanMin = -1.0;
inline constexpr double kPhaseMeanMax = 2.0;
inline constexpr double kMinControlCost = 1e-9;
inline constexpr double kMaxControlCost = 1e6;
inline constexpr double kMaxWeight = 1e6;  // sigma_ctrl and the frames' weights (sigma_repr)
inline constexpr double kMinPrecision = 1e-12;
inline constexpr double kMaxPrecision = 1e12;

// Header fields: byte offsets from the start of the blob.
inline constexpr std::size_t kMagicOffset = 0;
inline constexpr std::size_t kVersionMajorOffset = 8;
inline constexpr std::size_t kVersionMinorOffset = 10;
inline constexpr std::size_t kByteOrderOffset = 12;
inline constexpr std::size_t kTotalSizeOffset = 16;
inline constexpr std::size_t kDimensionOffset = 20;
inline constexpr std::size_t kSectionCountOffset = 21;
inline constexpr std::size_t kRealSizeOffset = 22;
inline constexpr std::size_t kStateOffset = 23;  // 2.0; reserved (ignored) in 1.0
inline constexpr std::size_t kDurationOffset = 24;
inline constexpr std::size_t kTimeStepOffset = 28;
inline constexpr std::size_t kPhaseSamplesOffset = 32;
inline constexpr std::size_t kControlCostOffset = 36;
inline constexpr std::size_t kSigmaCtrlOffset = 40;
inline constexpr std::size_t kMinPrecisionOffset = 44;
inline constexpr std::size_t kMaxPrecisionOffset = 48;
inline constexpr std::size_t kLabelOffset = 52;
inline constexpr std::size_t kLabelSize = 40;
inline constexpr std::size_t kHeaderSize = 96;

inline constexpr std::size_t kSectionHeaderSize = 4;  // role, K, P, reserved
inline constexpr std::size_t kFrameRecordSize = 8;    // kind, object, reserved u16, weight f32
inline constexpr std::size_t kChecksumSize = 4;

enum class SectionRole : std::uint8_t { LeftArm = 0, RightArm = 1, RelativeMotion = 2 };

// What a 2.0 blob's arm sections model: positions (as 1.0) or the hands' poses, whose states are
// the 12 tangent coordinates [p; u; v; w] of docs/method-notes.md "Orientation" (D = 3; the
// relative-motion section stays positions).
enum class StateKind : std::uint8_t { Positions = 0, Poses = 1 };
inline constexpr std::size_t kPosePositionDimension = 3;
inline constexpr std::size_t kQuaternionReals = 4;  // x, y, z, w (Eigen's coeffs order)
inline constexpr double kQuaternionNormTolerance = 1e-4;

// Reals per component: prior, phase mean, phase variance, then per frame the conditional's
// offset (2D), slope (2D) and covariance upper triangle, row by row (2D (2D + 1) / 2), and in a
// pose section the chart's base orientation.
[[nodiscard]] constexpr std::size_t reals_per_frame(std::size_t d, bool with_base = false) {
  return 2 * d + 2 * d + (2 * d) * (2 * d + 1) / 2 + (with_base ? kQuaternionReals : 0);
}
[[nodiscard]] constexpr std::size_t component_record_size(std::size_t d, std::size_t frames,
                                                          bool with_base = false) {
  return kRealSize * (3 + frames * reals_per_frame(d, with_base));
}
[[nodiscard]] constexpr std::size_t section_size(std::size_t d, std::size_t components,
                                                 std::size_t frames, bool with_base = false) {
  return kSectionHeaderSize + frames * kFrameRecordSize +
         components * component_record_size(d, frames, with_base);
}

}  // namespace birp::blob
