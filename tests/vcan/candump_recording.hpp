#pragma once

#include <drivers/monotonic_clock.hpp>
#include <drivers/socket_can_bus.hpp>
#include <fstream>
#include <string>

#include <gtest/gtest.h>

#include "child_process.hpp"

namespace birp::testing {

// Starts candump -L and waits until it demonstrably records (a marker frame shows up).
inline void start_recording(ChildProcess& candump, drivers::SocketCanBus& bus,
                            const std::string& interface, const std::string& log) {
  // An 8 MB receive buffer (seconds of traffic): a stalled emulated machine must not make
  // candump drop what it is there to witness.
  ASSERT_TRUE(candump.start({"candump", "-L", "-r", "8388608", interface}, log));
  drivers::CanFrame marker;
  marker.id = 0x1BADCAFE;  // extended: outside every CANopen identifier
  marker.extended = true;
  for (int tries = 0; tries < 500; ++tries) {
    ASSERT_EQ(bus.send(marker), drivers::Status::Ok);
    std::ifstream file(log);
    for (std::string line; std::getline(file, line);) {
      if (line.find("1BADCAFE#") != std::string::npos) return;
    }
    drivers::sleep_until_ns(drivers::monotonic_now_ns() + 20'000'000);
  }
  FAIL() << "candump never recorded";
}

}  // namespace birp::testing
