#pragma once

#include <vector>

#include <Eigen/Core>
#include <nlohmann/json.hpp>

namespace birp::offline {

// A vector as a JSON array of its numbers, in order (what every JSON output writes for one).
[[nodiscard]] inline nlohmann::json json_array(const Eigen::VectorXd& v) {
  return std::vector<double>(v.data(), v.data() + v.size());
}

}  // namespace birp::offline
