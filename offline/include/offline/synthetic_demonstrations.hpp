#pragma once

#include <cstdint>
#include <offline/demonstration.hpp>
#include <string>

#include <Eigen/Core>

namespace birp::offline {

// The paper's synthetic demonstrations (method.md section 9): three demonstrations per arm,
// degree-4 Bezier curves (5 control points), 50 samples over kBezierDuration; the arms meet at
// the end. dimension 2 or 3.
inline constexpr int kBezierSamples = 50;
inline constexpr double kBezierDuration = 2.0;  // s: the curves carry no time; any fixed value
[[nodiscard]] DemonstrationSet bezier_demonstrations(int dimension);

// Points of the Bezier curve with control points as columns (D x 5 for degree 4).
[[nodiscard]] Eigen::MatrixXd bezier_curve(const Eigen::MatrixXd& control_points, int samples);

// Pouring, a leader-follower task in CURI's workspace (docs/demonstrations.md): the left hand
// carries a cup (object `cup`) from a varying start to a varying serving pose; the right hand
// holds the bottle and follows the cup, reaching a fixed pose relative to it (13 cm to the
// right, 17 cm above) three quarters of the way through and tilting to pour. 3 s +- 10 %, 100 Hz.
[[nodiscard]] DemonstrationSet pouring_demonstrations(int count, std::uint64_t seed);

// Carrying a box, a synergistic task: both hands reach the sides of a box (object `box`, 30 cm
// wide, varying position and yaw), carry it to a varying destination (its pose at the end,
// `box@end`), release it and withdraw. While they hold it the hands keep their grasp orientation
// on the box (the box's own) as it yaws. 4 s +- 10 %, 100 Hz.
[[nodiscard]] DemonstrationSet box_carrying_demonstrations(int count, std::uint64_t seed);

// `birp synth KIND`: bezier2d, bezier3d (the paper's fixed sets, which take no count or seed),
// pouring or box. Throws std::invalid_argument naming the kinds for another one.
inline constexpr int kDefaultSyntheticDemos = 6;
inline constexpr std::uint64_t kDefaultSyntheticSeed = 1;
[[nodiscard]] bool is_fixed_synthetic_set(const std::string& kind);
[[nodiscard]] DemonstrationSet synthetic_demonstrations(const std::string& kind, int count,
                                                        std::uint64_t seed);

}  // namespace birp::offline
