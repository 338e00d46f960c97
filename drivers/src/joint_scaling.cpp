#include <cmath>
#include <drivers/joint_scaling.hpp>
#include <limits>

namespace birp::drivers {

Status validate(const JointScaling& scaling) {
  const bool positive = std::isfinite(scaling.counts_per_radian) &&
                        std::isfinite(scaling.gear_ratio) && scaling.counts_per_radian > 0.0 &&
                        scaling.gear_ratio > 0.0;
  const bool direction = scaling.direction == 1 || scaling.direction == -1;
  return positive && direction && std::isfinite(scaling.offset) ? Status::Ok
                                                                : Status::InvalidArgument;
}

double counts_per_joint_radian(const JointScaling& scaling) {
  return scaling.counts_per_radian * scaling.gear_ratio;
}

Status to_counts(const JointScaling& scaling, double angle, std::int32_t& counts) {
  const double value = std::round(static_cast<double>(scaling.direction) *
                                  counts_per_joint_radian(scaling) * (angle - scaling.offset));
  constexpr double kLow = std::numeric_limits<std::int32_t>::min();
  constexpr double kHigh = std::numeric_limits<std::int32_t>::max();
  if (!std::isfinite(value) || value < kLow || value > kHigh) return Status::InvalidArgument;
  counts = static_cast<std::int32_t>(value);
  return Status::Ok;
}

double to_radians(const JointScaling& scaling, std::int32_t counts) {
  return scaling.offset + static_cast<double>(counts) / (static_cast<double>(scaling.direction) *
                                                         counts_per_joint_radian(scaling));
}

}  // namespace birp::drivers
