// birp-leader: streams a leader trajectory onto a CAN bus (docs/leader-pose-protocol.md).
#include <cstdio>
#include <drivers/leader_pose.hpp>
#include <drivers/monotonic_clock.hpp>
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
  const char* interface = nullptr;
  const char* file = nullptr;
  double rate = 0.0;
  bool fd = false;
  bool loop = false;
  std::uint64_t base_id = kLeaderPoseDefaultBaseId;
  std::uint64_t count = 0;
  std::uint64_t skip_every = 0;
};

bool parse(int argc, char** argv, Options& o) {
  for (int i = 1; i < argc; ++i) {
    const std::string_view arg = argv[i];
    const bool has_value = i + 1 < argc;
    if (arg == "--interface" && has_value)
      o.interface = argv[++i];
    else if (arg == "--file" && has_value)
      o.file = argv[++i];
    else if (arg == "--rate" && has_value && tools::parse_double(argv[++i], o.rate) && o.rate > 0) {
    } else if (arg == "--fd")
      o.fd = true;
    else if (arg == "--loop")
      o.loop = true;
    else if (arg == "--base-id" && has_value && tools::parse_unsigned(argv[++i], o.base_id)) {
    } else if (arg == "--count" && has_value && tools::parse_unsigned(argv[++i], o.count)) {
    } else if (arg == "--skip-every" && has_value &&
               tools::parse_unsigned(argv[++i], o.skip_every)) {
    } else {
      std::fprintf(stderr, "error: bad or incomplete option %s\n", argv[i]);
      return false;
    }
  }
  if (o.interface == nullptr || o.file == nullptr || o.rate <= 0.0) {
    std::fprintf(stderr, "error: --interface, --file and --rate are required\n");
    return false;
  }
  return true;
}

Status send_pose(SocketCanBus& bus, const LeaderPoseMessage& message, const Options& o) {
  const auto base = static_cast<std::uint32_t>(o.base_id);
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
  if (argc == 2 && std::string_view(argv[1]) == "--help") {
    std::fputs(kUsage, stdout);
    return 0;
  }
  Options o;
  if (!parse(argc, argv, o)) {
    std::fputs(kUsage, stderr);
    return 2;
  }
  std::vector<tools::TrajectorySample> samples;
  std::string error;
  if (!tools::read_trajectory_csv(o.file, samples, error)) {
    std::fprintf(stderr, "error: %s\n", error.c_str());
    return 2;
  }
  SocketCanBus bus;
  if (!tools::open_bus(bus, o.interface, o.fd)) return 1;
  tools::install_stop_handlers();
  const double span = samples.back().time - samples.front().time;
  const auto period_ns = static_cast<std::int64_t>(1e9 / o.rate);
  const std::int64_t start = monotonic_now_ns();
  std::uint64_t sent = 0;
  std::uint64_t failed = 0;
  for (std::uint64_t k = 0; tools::g_stop_requested == 0 && (o.count == 0 || k < o.count); ++k) {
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
