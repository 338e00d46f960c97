#pragma once

#include <string>

#include <nlohmann/json.hpp>

#include <birp/rigid_transform.hpp>

namespace birp::cli {

// A pose as `birp fk` prints it: "position", "quaternion" [x, y, z, w] and "rotation" (rows),
// every number exact (JSON) or to the micrometre and microradian (text).
[[nodiscard]] nlohmann::json pose_json(const RigidTransform<double>& pose);
[[nodiscard]] std::string pose_text(const RigidTransform<double>& pose);

}  // namespace birp::cli
