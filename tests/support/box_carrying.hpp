#pragma once

// What box-carrying demonstrations say the two hands must do, read off the demonstrations
// themselves (no constant of the synthetic generator): when the box is carried, how far apart
// the hands hold it, and where on the box each hand holds it. Shared by the in-process and the
// vcan box-carrying tests.
#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <vector>

#include <Eigen/Geometry>

namespace birp::testing {

// One demonstration, sample by sample over its own phase (sample k of T at k / (T - 1)).
struct CarryDemonstration {
  std::vector<Eigen::Vector3d> box;
  std::vector<Eigen::Quaterniond> box_orientation;
  std::array<std::vector<Eigen::Vector3d>, 2> hand;  // indexed by index(Arm)
};

struct DemonstratedCarry {
  // The phases in which every demonstration carries the box: from when it has travelled kLifted
  // from where it was picked up (off the table: the hands closed on it just before) until it
  // has less than kArrived left to travel to where it is placed (path lengths: the box may pass
  // close to where it ends before it gets there).
  double lifted = 0.0;
  double placed = 1.0;
  double width = 0.0;  // m, the hands' mean distance meanwhile
  // Each hand in the box's frame meanwhile (mean).
  std::array<Eigen::Vector3d, 2> grasp{Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero()};

  static constexpr double kLifted = 0.01;
  static constexpr double kArrived = 0.001;

  // Where each hand holds a box at `position`, turned by `orientation`.
  [[nodiscard]] Eigen::Vector3d hold(std::size_t hand, const Eigen::Vector3d& position,
                                     const Eigen::Quaterniond& orientation) const {
    return position + orientation * grasp[hand];
  }
};

inline DemonstratedCarry demonstrated_carry(const std::vector<CarryDemonstration>& demos) {
  DemonstratedCarry out;
  const auto phase = [](std::size_t k, std::size_t T) {
    return static_cast<double>(k) / static_cast<double>(T - 1);
  };
  for (const CarryDemonstration& d : demos) {
    const std::size_t T = d.box.size();
    std::vector<double> travelled(T, 0.0);
    for (std::size_t k = 1; k < T; ++k)
      travelled[k] = travelled[k - 1] + (d.box[k] - d.box[k - 1]).norm();
    std::size_t lift = T - 1;
    std::size_t rest = T - 1;
    for (std::size_t k = T; k-- > 0;) {
      if (travelled[k] > DemonstratedCarry::kLifted) lift = k;
      if (travelled.back() - travelled[k] < DemonstratedCarry::kArrived) rest = k;
    }
    out.lifted = std::max(out.lifted, phase(lift, T));
    out.placed = std::min(out.placed, phase(rest, T));
  }
  std::size_t n = 0;
  for (const CarryDemonstration& d : demos) {
    const std::size_t T = d.box.size();
    for (std::size_t k = 0; k < T; ++k) {
      if (phase(k, T) < out.lifted || phase(k, T) > out.placed) continue;
      out.width += (d.hand[0][k] - d.hand[1][k]).norm();
      for (std::size_t h = 0; h < 2; ++h)
        out.grasp[h] += d.box_orientation[k].conjugate() * (d.hand[h][k] - d.box[k]);
      ++n;
    }
  }
  out.width /= static_cast<double>(n);
  for (Eigen::Vector3d& g : out.grasp)
    g /= static_cast<double>(n);
  return out;
}

// The hands' distance minus the demonstrated one, accumulated over a stretch of the motion.
struct WidthDeviation {
  std::size_t samples = 0;
  double squares = 0.0;
  double max = 0.0;
  void add(double deviation) {
    squares += deviation * deviation;
    max = std::max(max, std::abs(deviation));
    ++samples;
  }
  [[nodiscard]] double rms() const {
    return samples == 0 ? 0.0 : std::sqrt(squares / static_cast<double>(samples));
  }
};

}  // namespace birp::testing
