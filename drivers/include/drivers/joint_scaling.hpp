#pragma once

#include <cstdint>
#include <drivers/status.hpp>

namespace birp::drivers {

// Joint angle (rad, SI) <-> drive position (encoder increments):
//   counts = direction * counts_per_radian * gear_ratio * (angle - offset)
// counts_per_radian is the encoder's resolution on the motor side, gear_ratio the motor turns
// per joint turn, offset the joint angle at count 0, direction +1 or -1 (mounting).
struct JointScaling {
  double counts_per_radian = 1.0;
  double gear_ratio = 1.0;
  double offset = 0.0;
  int direction = 1;
};

// InvalidArgument unless the factors are finite and positive and direction is +1 or -1.
[[nodiscard]] Status validate(const JointScaling& scaling);
// InvalidArgument for a non-finite angle or one whose count does not fit 32 bits.
[[nodiscard]] Status to_counts(const JointScaling& scaling, double angle, std::int32_t& counts);
[[nodiscard]] double to_radians(const JointScaling& scaling, std::int32_t counts);
// Increments per radian of joint angle (always positive): for windows and tolerances.
[[nodiscard]] double counts_per_joint_radian(const JointScaling& scaling);

}  // namespace birp::drivers
