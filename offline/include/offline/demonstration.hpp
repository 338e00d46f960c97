#pragma once

#include <array>
#include <string>
#include <vector>

#include <Eigen/Core>
#include <Eigen/Geometry>

namespace birp::offline {

// The motion of one body (a hand or an object) over a demonstration: robot frame, SI units.
struct BodyTrack {
  Eigen::MatrixXd position;                     // D x n
  std::vector<Eigen::Quaterniond> orientation;  // n, or empty when orientation is not recorded
};

// One demonstration: both hands and the objects, sampled at the same instants.
struct Demonstration {
  int id = 0;
  std::vector<double> time;        // n instants, s, strictly increasing
  std::array<BodyTrack, 2> arm;    // indexed by birp::index(Arm): left, right
  std::vector<BodyTrack> objects;  // in DemonstrationSet::object_names order

  [[nodiscard]] std::size_t samples() const { return time.size(); }
  [[nodiscard]] double duration() const { return time.back() - time.front(); }
};

// Demonstrations of one task (docs/demonstrations.md): the unit every command reads and writes.
struct DemonstrationSet {
  int dimension = 3;             // D, the position dimension: 2 or 3
  bool has_orientation = false;  // every body carries a quaternion per sample
  std::vector<std::string> object_names;
  std::vector<Demonstration> demos;
};

// Throws std::invalid_argument naming the first inconsistency: dimension, sizes, time order,
// non-finite values, non-unit quaternions, object names.
void validate(const DemonstrationSet& set);

// [A-Za-z][A-Za-z0-9_]*, and not a name the canonical columns use themselves.
[[nodiscard]] bool is_valid_object_name(const std::string& name);

}  // namespace birp::offline
