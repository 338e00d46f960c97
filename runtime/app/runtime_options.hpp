#pragma once

#include <array>
#include <cstdint>
#include <drivers/bus_load.hpp>
#include <optional>
#include <string>
#include <vector>

#include <birp/bimanual_model.hpp>
#include <birp/linear_algebra.hpp>

namespace birp::runtime::app {

// birp-runtime's command line (kUsage in runtime_options.cpp says what each one means).
struct RuntimeOptions {
  std::string model;
  std::string follower_bus;
  std::string leader_bus;
  std::optional<Arm> follower;
  std::array<std::optional<Vec<double, 3>>, 2> start{};  // indexed by index(Arm)
  std::array<std::optional<Vec<double, 3>>, 2> end{};
  std::vector<Vec<double, 3>> objects;
  std::int64_t cycle_ns = 4'000'000;
  std::size_t horizon = 50;
  double duration_s = 0.0;  // 0: until SIGINT / SIGTERM
  bool until_finished = false;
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

// False with the reason on stderr for anything it cannot take.
[[nodiscard]] bool parse_runtime_options(int argc, char** argv, RuntimeOptions& options);

}  // namespace birp::runtime::app
