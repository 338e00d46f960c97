#include <numbers>
#include <offline/robot_mapping.hpp>
#include <offline/text_fields.hpp>
#include <stdexcept>

namespace birp::offline {

Eigen::Matrix3d y_up_to_z_up() {
  Eigen::Matrix3d r;
  r << 0, 0, -1,  //
      -1, 0, 0,   //
      0, 1, 0;
  return r;
}

Eigen::Matrix3d parse_rotation(const std::string& text) {
  if (text == "yup-to-zup") return y_up_to_z_up();
  if (text == "identity") return Eigen::Matrix3d::Identity();
  Eigen::Matrix3d r = Eigen::Matrix3d::Identity();
  for (const std::string_view step : split_fields(text)) {
    double degrees = 0.0;
    if (step.size() < 3 || step[1] != ':' || !parse_number(step.substr(2), degrees)) {
      throw std::invalid_argument("rotation '" + text +
                                  "': expected yup-to-zup, identity or AXIS:DEGREES[,...]");
    }
    Eigen::Vector3d axis;
    switch (step[0]) {
      case 'x':
        axis = Eigen::Vector3d::UnitX();
        break;
      case 'y':
        axis = Eigen::Vector3d::UnitY();
        break;
      case 'z':
        axis = Eigen::Vector3d::UnitZ();
        break;
      default:
        throw std::invalid_argument("rotation '" + text + "': axis must be x, y or z");
    }
    r = Eigen::AngleAxisd(degrees * std::numbers::pi / 180.0, axis).toRotationMatrix() * r;
  }
  return r;
}

}  // namespace birp::offline
