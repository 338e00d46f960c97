#include <drivers/cob_id.hpp>
#include <drivers/simulated_arm.hpp>

namespace birp::drivers {

Status SimulatedArm::power_on(const SimulatedArmConfig& config, std::int64_t now_ns) {
  if (config.joint_count == 0 || config.joint_count > kMaxJoints ||
      !is_valid_node_id(config.first_node) ||
      config.first_node + config.joint_count - 1 > kMaxNodeId) {
    return Status::InvalidArgument;
  }
  for (std::size_t i = 0; i < config.joint_count; ++i) {
    const SimulatedJoint& joint = config.joints[i];
    std::int32_t counts = 0;
    const bool inside = joint.min_position <= joint.initial_position &&
                        joint.initial_position <= joint.max_position;
    if (!is_ok(validate(joint.scaling)) || !inside || !(joint.max_velocity > 0.0) ||
        !is_ok(to_counts(joint.scaling, joint.min_position, counts)) ||
        !is_ok(to_counts(joint.scaling, joint.max_position, counts))) {
      return Status::InvalidArgument;
    }
  }
  joint_count_ = config.joint_count;
  for (std::size_t i = 0; i < joint_count_; ++i) {
    drives_[i].power_on(static_cast<std::uint8_t>(config.first_node + i), config.joints[i],
                        config.faults[i], now_ns, bus_);
  }
  return Status::Ok;
}

void SimulatedArm::on_frame(const CanFrame& frame, std::int64_t now_ns) {
  for (std::size_t i = 0; i < joint_count_; ++i)
    drives_[i].on_frame(frame, now_ns, bus_);
}

void SimulatedArm::poll(std::int64_t now_ns) {
  for (std::size_t i = 0; i < joint_count_; ++i)
    drives_[i].poll(now_ns, bus_);
}

}  // namespace birp::drivers
