#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <drivers/arm_config.hpp>
#include <drivers/can_bus.hpp>
#include <drivers/simulated_drive.hpp>

namespace birp::drivers {

struct SimulatedArmConfig {
  std::size_t joint_count = 7;
  std::uint8_t first_node = 1;  // drives take node IDs first_node, first_node + 1, ...
  std::array<SimulatedJoint, kMaxJoints> joints{};
  std::array<FaultInjection, kMaxJoints> faults{};
};

// Several simulated CiA 402 drives sharing one bus endpoint, as birp-sim-arm runs them.
class SimulatedArm {
 public:
  explicit SimulatedArm(CanBus& bus) : bus_(bus) {}

  // InvalidArgument for a joint count over kMaxJoints, node IDs past 127, bad scaling or an
  // initial position outside its limits. Each drive sends its boot-up message.
  [[nodiscard]] Status power_on(const SimulatedArmConfig& config, std::int64_t now_ns);
  void on_frame(const CanFrame& frame, std::int64_t now_ns);
  void poll(std::int64_t now_ns);

  [[nodiscard]] std::size_t joint_count() const { return joint_count_; }
  [[nodiscard]] const SimulatedDrive& drive(std::size_t index) const { return drives_[index]; }

 private:
  CanBus& bus_;
  std::size_t joint_count_ = 0;
  std::array<SimulatedDrive, kMaxJoints> drives_{};
};

}  // namespace birp::drivers
