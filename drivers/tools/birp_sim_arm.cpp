// birp-sim-arm: a CURI arm of virtual CiA 402 drives on a CAN interface (see drivers/README.md).
#include <array>
#include <cstdio>
#include <cstring>
#include <drivers/arm_config.hpp>
#include <drivers/cob_id.hpp>
#include <drivers/monotonic_clock.hpp>
#include <drivers/simulated_arm.hpp>
#include <drivers/socket_can_bus.hpp>
#include <drivers/stop_request.hpp>
#include <drivers/system_integer.hpp>
#include <string>
#include <string_view>
#include <vector>

#include "joint_limits_csv.hpp"
#include "tool_support.hpp"

namespace {

using namespace birp::drivers;

constexpr const char* kUsage = R"(usage: birp-sim-arm --interface IF [options]

A CURI arm of virtual CiA 402 drives (CANopen CiA 301 + 402, cyclic synchronous position) on a
CAN interface, until SIGINT/SIGTERM or --duration. Encoder scaling: CURI's default map.

  --interface IF       CAN interface (e.g. vcan0)
  --first-node N       node ID of the first drive (default 1)
  --joints N           number of drives (default 7, at most 8)
  --limits FILE        CSV, one line per joint: min,max,max_velocity[,initial] (rad, rad/s);
                       without it: +-pi, 2 rad/s, starting at 0
  --fault SPEC         inject a fault, repeatable. SPEC is KIND:NODE[@SYNCS]: after SYNCS
                       SYNCs in operation enabled (default 0), KIND is one of
                       dropoff (goes silent), heartbeat-stop (PDOs go on), emcy (EMCY
                       0x2310 + fault), silent-fault (the fault without EMCY),
                       following-error (the joint sticks), refuse-mode (never confirms
                       0x6060 = 8)
  --fd                 open the interface for CAN FD (drives answer FD PDOs)
  --duration SECONDS   stop after this long
  --help
)";

bool parse_fault(std::string_view spec, const SimulatedArmConfig& config,
                 std::array<FaultInjection, kMaxJoints>& faults) {
  const std::size_t colon = spec.find(':');
  if (colon == std::string_view::npos) return false;
  const std::string_view kind = spec.substr(0, colon);
  std::string_view rest = spec.substr(colon + 1);
  std::uint64_t syncs = 0;
  if (const std::size_t at = rest.find('@'); at != std::string_view::npos) {
    if (!tools::parse_unsigned(rest.substr(at + 1), syncs) || syncs > UINT32_MAX) return false;
    rest = rest.substr(0, at);
  }
  std::uint64_t node = 0;
  if (!tools::parse_unsigned(rest, node) || node < config.first_node ||
      node >= config.first_node + config.joint_count) {
    return false;
  }
  FaultInjection fault;
  fault.after_syncs = static_cast<std::uint32_t>(syncs);
  if (kind == "dropoff")
    fault.kind = InjectedFault::DropOff;
  else if (kind == "heartbeat-stop")
    fault.kind = InjectedFault::HeartbeatStops;
  else if (kind == "emcy")
    fault.kind = InjectedFault::Emergency;
  else if (kind == "silent-fault")
    fault.kind = InjectedFault::SilentFault;
  else if (kind == "following-error")
    fault.kind = InjectedFault::FollowingError;
  else if (kind == "refuse-mode")
    fault.kind = InjectedFault::RefuseMode;
  else
    return false;
  faults[to_system_integer<std::size_t>(node - config.first_node)] = fault;
  return true;
}

}  // namespace

int main(int argc, char** argv) {
  std::string interface;
  std::string limits;
  bool fd = false;
  double duration = 0.0;
  SimulatedArmConfig config;
  std::vector<std::string> fault_specs;
  CLI::App app("birp-sim-arm");
  app.add_option("--interface", interface)->required();
  unsigned first_node = config.first_node;  // not the uint8_t itself: CLI11 reads chars as text
  app.add_option("--first-node", first_node)->check(CLI::Range(1U, unsigned{kMaxNodeId}));
  app.add_option("--joints", config.joint_count)->check(CLI::Range(std::size_t{1}, kMaxJoints));
  app.add_option("--limits", limits);
  app.add_option("--fault", fault_specs);
  app.add_flag("--fd", fd);
  app.add_option("--duration", duration)->check(CLI::NonNegativeNumber);
  if (const std::optional<int> status = tools::parse_command_line(app, argc, argv, kUsage)) {
    return *status;
  }
  config.first_node = static_cast<std::uint8_t>(first_node);
  if (const std::size_t last = config.first_node + config.joint_count - 1; last > kMaxNodeId) {
    std::fprintf(stderr, "error: the drives would take node IDs %u to %zu; CANopen's end at %u\n",
                 unsigned{config.first_node}, last, unsigned{kMaxNodeId});
    return 2;
  }
  const ArmConfig curi = curi_arm_config();
  for (std::size_t j = 0; j < kMaxJoints; ++j)
    config.joints[j].scaling = curi.joints[0].scaling;
  if (std::string error;
      !limits.empty() && !tools::read_joint_limits(limits.c_str(), config, error)) {
    std::fprintf(stderr, "error: %s\n", error.c_str());
    return 2;
  }
  for (const std::string& spec : fault_specs) {
    if (!parse_fault(spec, config, config.faults)) {
      std::fprintf(stderr, "error: bad --fault %s\n", spec.c_str());
      return 2;
    }
  }
  SocketCanBus bus;
  if (!open_or_report(bus, interface.c_str(), fd)) return 1;
  install_stop_handlers();
  SimulatedArm arm(bus);
  const std::int64_t start = monotonic_now_ns();
  if (!is_ok(arm.power_on(config, start))) {
    std::fprintf(stderr, "error: the joint limits or node IDs do not make an arm\n");
    return 2;
  }
  const auto end = static_cast<std::int64_t>(duration * 1e9);
  CanFrame frame;
  while (!stop_requested() && (end == 0 || monotonic_now_ns() - start < end)) {
    const Status received = bus.receive(frame, 1000);
    const std::int64_t now = monotonic_now_ns();
    if (is_ok(received)) arm.on_frame(frame, now);
    arm.poll(now);
  }
  for (std::size_t j = 0; j < arm.joint_count(); ++j) {
    const SimulatedDrive& d = arm.drive(j);
    std::fprintf(stderr,
                 "node %u: %s, position %.6f rad, %llu SYNCs, %llu RPDOs, %llu SDO requests "
                 "(%llu aborted), %llu frames ignored%s\n",
                 d.node(), cia402::to_string(d.state()), d.position(),
                 static_cast<unsigned long long>(d.counters().syncs),
                 static_cast<unsigned long long>(d.counters().rpdos),
                 static_cast<unsigned long long>(d.counters().sdo_requests),
                 static_cast<unsigned long long>(d.counters().sdo_aborts),
                 static_cast<unsigned long long>(d.counters().ignored),
                 d.silent() ? ", silent" : "");
  }
  return 0;
}
