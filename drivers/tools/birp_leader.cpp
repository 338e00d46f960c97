// birp-leader: streams a leader trajectory onto a CAN bus (docs/leader-pose-protocol.md).
#include <cstdio>
#include <drivers/leader_pose.hpp>
#include <drivers/monotonic_clock.hpp>
#include <drivers/socket_can_bus.hpp>
#include <drivers/stop_request.hpp>
#include <string>
#include <string_view>
#include <vector>

#include "tool_support.hpp"
#include "trajectory_csv.hpp"

namespace {

using namespace birp::drivers;

constexpr const char* kUsage = R"(usage: birp-leader --interface IF --file CSV --rate HZ [options]

Streams the leader's pose from a trajectory file onto a CAN bus at a fixed rate, sampling the
file by time (positions linear, orientations normalised-linear), in the leader-pose message
set version 1 (docs/leader-pose-protocol.md).

  --interface IF     CAN interface (e.g. vcan0)
  --file CSV         header time,x,y,z,qx,qy,qz,qw, SI units
  --rate HZ          poses per second
  --fd               one 48-byte CAN FD frame per pose (default: three classic frames)
  --base-id ID       first identifier of the set (default 0x680)
  --loop             start over at the end of the file
  --count N          stop after N poses
  --skip-every K     leave out every K-th pose (the sequence still counts it): gaps for tests
  --help
)";

struct Options {
  std::string interface;
  std::string file;
  double rate = 0.0;
  bool fd = false;
  bool loop = false;
  std::uint32_t base_id = kLeaderPoseDefaultBaseId;
  std::uint64_t count = 0;
  std::uint64_t skip_every = 0;
};

std::optional<int> parse(int argc, char** argv, Options& o) {
  CLI::App app("birp-leader");
  app.add_option("--interface", o.interface)->required();
  app.add_option("--file", o.file)->required();
  app.add_option("--rate", o.rate)->required()->check(CLI::PositiveNumber);
  app.add_flag("--fd", o.fd);
  app.add_option("--base-id", o.base_id)->check(CLI::Range(0, 0x7FC));
  app.add_flag("--loop", o.loop);
  app.add_option("--count", o.count);
  app.add_option("--skip-every", o.skip_every);
  return tools::parse_command_line(app, argc, argv, kUsage);
}

Status send_pose(SocketCanBus& bus, const LeaderPoseMessage& message, const Options& o) {
  const std::uint32_t base = o.base_id;
  if (o.fd) {
    CanFrame frame;
    if (const Status s = encode_leader_pose(message, base, frame); !is_ok(s)) return s;
    return bus.send(frame);
  }
  std::array<CanFrame, 3> frames{};
  if (const Status s = encode_leader_pose(message, base, frames); !is_ok(s)) return s;
  for (const CanFrame& frame : frames) {
    if (const Status s = bus.send(frame); !is_ok(s)) return s;
  }
  return Status::Ok;
}

}  // namespace

int main(int argc, char** argv) {
  Options o;
  if (const std::optional<int> status = parse(argc, argv, o)) return *status;
  std::vector<tools::TrajectorySample> samples;
  std::string error;
  if (!tools::read_trajectory_csv(o.file.c_str(), samples, error)) {
    std::fprintf(stderr, "error: %s\n", error.c_str());
    return 2;
  }
  SocketCanBus bus;
  if (!open_or_report(bus, o.interface.c_str(), o.fd)) return 1;
  install_stop_handlers();
  const double span = samples.back().time - samples.front().time;
  const auto period_ns = static_cast<std::int64_t>(1e9 / o.rate);
  const std::int64_t start = monotonic_now_ns();
  std::uint64_t sent = 0;
  std::uint64_t failed = 0;
  for (std::uint64_t k = 0; !stop_requested() && (o.count == 0 || k < o.count); ++k) {
    double t = static_cast<double>(k) / o.rate;
    if (t > span && !o.loop) break;
    if (o.loop && span > 0.0) t -= span * static_cast<double>(static_cast<std::uint64_t>(t / span));
    sleep_until_ns(start + static_cast<std::int64_t>(k) * period_ns);
    if (o.skip_every != 0 && (k + 1) % o.skip_every == 0) continue;
    LeaderPoseMessage message;
    message.pose = tools::sample_trajectory(samples, samples.front().time + t);
    message.sequence = static_cast<std::uint32_t>(k);
    message.timestamp_us = static_cast<std::uint64_t>((monotonic_now_ns() - start) / 1000);
    const Status s = send_pose(bus, message, o);
    if (s == Status::InvalidArgument) {
      std::fprintf(stderr, "error: pose %llu cannot be encoded (outside the classic range?)\n",
                   static_cast<unsigned long long>(k));
      return 1;
    }
    is_ok(s) ? ++sent : ++failed;
  }
  std::fprintf(stderr, "%llu poses sent, %llu refused by the bus\n",
               static_cast<unsigned long long>(sent), static_cast<unsigned long long>(failed));
  return failed == 0 ? 0 : 1;
}
