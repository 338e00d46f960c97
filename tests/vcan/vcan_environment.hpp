#pragma once

#include <cstdlib>
#include <drivers/monotonic_clock.hpp>
#include <drivers/nmt.hpp>
#include <drivers/socket_can_bus.hpp>
#include <string>
#include <unistd.h>

#include <gtest/gtest.h>

namespace birp::testing {

// The interface run-in-vcan made for this run. A vcan test started any other way fails here,
// loudly: it never passes without having touched a bus.
inline std::string vcan_interface() {
  const char* name = std::getenv("BIRP_CAN_IF");
  if (name == nullptr || *name == '\0') {
    ADD_FAILURE() << "BIRP_CAN_IF is not set: run vcan tests through tests/vcan/run-in-vcan";
    return "birp-no-vcan";
  }
  return name;
}

// The program the test runs: the build's (`built`), or, with BIRP_PROGRAMS_DIR set, the one of
// that name in it (the programs as a package installed them: vm-arm64.runtime_from_package).
inline std::string program(const char* built, const char* name) {
  const char* dir = std::getenv("BIRP_PROGRAMS_DIR");
  return dir != nullptr && *dir != '\0' ? std::string(dir) + "/" + name : built;
}

// Where a test leaves its recordings (the build tree's test folder).
inline std::string output_path(const std::string& name) {
  return std::string(BIRP_VCAN_OUTPUT_DIR) + "/" + name;
}

// Fast local storage for recordings written while the bus is busy ($TMPDIR, else /tmp).
inline std::string local_path(const std::string& name) {
  const char* tmp = std::getenv("TMPDIR");
  // The process in the name: shards of a test program may share the host's /tmp.
  return std::string(tmp != nullptr && *tmp != '\0' ? tmp : "/tmp") + "/" +
         std::to_string(getpid()) + "-" + name;
}

inline drivers::SocketCanBus open_vcan(bool fd = false) {
  drivers::SocketCanBus bus;
  drivers::SocketCanOptions options;
  options.fd = fd;
  EXPECT_EQ(bus.open(vcan_interface().c_str(), options), drivers::Status::Ok)
      << "errno " << bus.last_errno();
  return bus;
}

// Waits until `count` distinct nodes from first_node on sent their boot-up message.
inline bool wait_for_boot_ups(drivers::SocketCanBus& bus, std::uint8_t first_node,
                              std::size_t count, std::int64_t timeout_ns) {
  const std::int64_t deadline = drivers::monotonic_now_ns() + timeout_ns;
  std::uint64_t seen = 0;
  const std::uint64_t all = (std::uint64_t{1} << count) - 1;
  drivers::CanFrame frame;
  while (seen != all && drivers::monotonic_now_ns() < deadline) {
    if (!is_ok(bus.receive(frame, 10'000))) continue;
    std::uint8_t node = 0;
    drivers::NmtState state = drivers::NmtState::Operational;
    if (is_ok(drivers::decode_heartbeat(frame, node, state)) &&
        state == drivers::NmtState::BootUp && node >= first_node && node < first_node + count) {
      seen |= std::uint64_t{1} << (node - first_node);
    }
  }
  return seen == all;
}

}  // namespace birp::testing
