#pragma once

#include <string>

#include <Eigen/Core>
#include <Eigen/Geometry>

namespace birp::offline {

// From the motion-capture frame to the robot's: p_robot = rotation * p_capture + offset (metres),
// q_robot = rotation * q_capture. A configuration of the import, never a constant in the code.
struct RobotMapping {
  Eigen::Matrix3d rotation = Eigen::Matrix3d::Identity();
  Eigen::Vector3d offset = Eigen::Vector3d::Zero();

  [[nodiscard]] Eigen::Vector3d position(const Eigen::Vector3d& capture) const {
    return rotation * capture + offset;
  }
  [[nodiscard]] Eigen::Quaterniond orientation(const Eigen::Quaterniond& capture) const {
    return Eigen::Quaterniond(rotation) * capture;
  }
};

// Motive's Y-up global frame to a Z-up floor frame facing the demonstrator's front: x_robot =
// -Z, y_robot = -X (the demonstrator's left), z_robot = Y. Checked on the real take: the body
// named Left lies at +y.
[[nodiscard]] Eigen::Matrix3d y_up_to_z_up();

// "yup-to-zup", "identity", or rotations about the axes applied in order to capture
// coordinates, "y:-90" or "x:90,z:-90" (degrees). Throws std::invalid_argument.
[[nodiscard]] Eigen::Matrix3d parse_rotation(const std::string& text);

}  // namespace birp::offline
