#include <drivers/arm_config.hpp>
#include <numbers>

namespace birp::drivers {

ArmConfig curi_arm_config() {
  ArmConfig config;
  config.joint_count = 7;
  constexpr double kEncoderIncrementsPerTurn = 524288.0;  // 2^19
  for (std::size_t i = 0; i < config.joint_count; ++i) {
    config.joints[i].node_id = static_cast<std::uint8_t>(i + 1);
    config.joints[i].scaling = {kEncoderIncrementsPerTurn / (2.0 * std::numbers::pi), 100.0, 0.0,
                                1};
  }
  return config;
}

BusLoadConfig bus_load_config(const ArmConfig& config) {
  BusLoadConfig load;
  load.joints = config.joint_count;
  load.cycle_rate_hz =
      config.cycle_period_ns > 0 ? 1e9 / static_cast<double>(config.cycle_period_ns) : 0.0;
  load.nominal_bitrate = config.nominal_bitrate;
  load.data_bitrate = config.data_bitrate;
  load.format = config.format;
  load.heartbeat_period_s = config.heartbeat_period_ms * 1e-3;
  load.max_load = config.max_bus_load;
  return load;
}

}  // namespace birp::drivers
