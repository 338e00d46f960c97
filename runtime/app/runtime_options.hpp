#pragma once

#include <array>
#include <cmath>
#include <cstdint>
#include <drivers/bus_load.hpp>
#include <drivers/joint_scaling.hpp>
#include <optional>
#include <runtime/controller_config.hpp>
#include <string>
#include <string_view>
#include <vector>

#include <Eigen/Geometry>

#include <birp/bimanual_model.hpp>
#include <birp/curi_arms.hpp>
#include <birp/linear_algebra.hpp>
#include <birp/task_parameters.hpp>

namespace birp::runtime::app {

// An accepted range of a setting, the same from the command line and the configuration file.
struct Range {
  double min;
  double max;
};
inline constexpr Range kCycleUs{100, 1'000'000};
inline constexpr Range kHorizon{1, 100};
inline constexpr Range kLeaderBaseId{0, 0x7FC};
inline constexpr Range kBitrate{10'000, 8'000'000};
inline constexpr Range kHeartbeatMs{1, 60'000};
inline constexpr Range kFeedbackMissLimit{1, 100'000};
inline constexpr Range kPriority{1, 99};
inline constexpr Range kNodeId{1, 127};

// An object frame of the task: where the object is, and how it is turned (robot frame).
struct ObjectFrame {
  Vec<double, 3> position = Vec<double, 3>::Zero();
  Eigen::Quaterniond orientation = Eigen::Quaterniond::Identity();
};

// A task's quaternion as files and options write it, (x, y, z, w): taken, normalised, when its
// norm is 1 within kUnitQuaternionTolerance; otherwise none.
inline constexpr double kUnitQuaternionTolerance = 1e-3;
[[nodiscard]] inline std::optional<Eigen::Quaterniond> unit_quaternion(const Vec<double, 4>& xyzw) {
  if (std::abs(xyzw.norm() - 1.0) > kUnitQuaternionTolerance) return std::nullopt;
  return Eigen::Quaterniond(xyzw[3], xyzw[0], xyzw[1], xyzw[2]).normalized();
}

// One drive of an arm as the configuration file describes it, the same on each driven arm's bus
// (CURI's arms are the same drives, mirrored); without a [[joints]] list the runtime uses CURI's
// documented default map (drivers::curi_arm_config) and the joint limits of the robot
// description.
struct JointSettings {
  std::uint8_t node_id = 0;
  drivers::JointScaling scaling;
  double lower = 0.0;  // rad, within the robot description's limits
  double upper = 0.0;
};

// The control modes the robot program runs, by their names in settings (--mode, `mode`):
// leader-follower (one arm follows the leader's pose stream) and synergistic (both arms, each on
// its own bus). Tracking is the controller's, not a robot task's.
inline constexpr std::array<std::string_view, 2> kRobotModeNames{"leader-follower", "synergistic"};
[[nodiscard]] constexpr std::optional<ControlMode> robot_mode(std::string_view name) {
  if (name == kRobotModeNames[0]) return ControlMode::LeaderFollower;
  if (name == kRobotModeNames[1]) return ControlMode::Synergistic;
  return std::nullopt;
}

// birp-runtime's settings: the configuration file's, then the command line's over them
// (kUsage in runtime_options.cpp says what each one means).
struct RuntimeOptions {
  std::string config;  // the file read, if any
  std::string model;
  ControlMode mode = ControlMode::LeaderFollower;
  std::string follower_bus;  // leader-follower
  std::string leader_bus;
  std::optional<Arm> follower;
  std::array<std::string, 2> arm_bus{};  // synergistic: each arm's bus, indexed by index(Arm)
  OnlineCoordination coordination = OnlineCoordination::AsFitted;
  std::array<std::optional<Vec<double, 3>>, 2> start{};  // indexed by index(Arm)
  std::array<std::optional<Vec<double, 3>>, 2> end{};
  std::vector<ObjectFrame> objects;
  std::optional<std::array<JointSettings, curi::kArmJoints>> joints;
  std::int64_t cycle_ns = 4'000'000;
  std::size_t horizon = 50;
  double duration_s = 0.0;  // 0: until SIGINT / SIGTERM
  bool until_finished = false;
  bool check_only = false;  // validate everything, print the bus load, open no bus
  std::string log;
  double stale_ms = 50.0;
  double leader_rate_hz = 100.0;  // for the bus-load check when the leader shares the bus
  // The format the leader sends, for the same check and the interface's MTU (both are received).
  drivers::FrameFormat leader_format = drivers::FrameFormat::Classic;
  std::uint32_t leader_base_id = 0x680;
  std::uint32_t bitrate = 1'000'000;
  std::uint16_t heartbeat_ms = 100;
  std::uint16_t heartbeat_timeout_ms = 200;
  std::uint32_t feedback_miss_limit = 10;
  bool realtime = true;
  int priority = 80;
};

extern const char* const kUsage;

enum class ParseResult : std::uint8_t { Run, Help, BadInput };

// The configuration file (--config) first, then the other options over it. BadInput with the
// reason on stderr (naming the option, or the file, line and key).
[[nodiscard]] ParseResult parse_runtime_options(int argc, const char* const* argv,
                                                RuntimeOptions& options);

// The task frames as the controller takes them: hands' frames at their positions, object frames
// turned by their orientations (as offline's, docs/method-notes.md); frames not given stay at
// the origin (birp-runtime refuses a task without the frames its model uses), objects beyond
// the capacity are left out (birp-runtime refuses them first).
[[nodiscard]] TaskParameters<double, 3> task_parameters(const RuntimeOptions& options);

}  // namespace birp::runtime::app
