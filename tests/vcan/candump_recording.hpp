#pragma once

#include <cinttypes>
#include <cstdio>
#include <drivers/monotonic_clock.hpp>
#include <drivers/socket_can_bus.hpp>
#include <fstream>
#include <string>

#include <gtest/gtest.h>

#include "child_process.hpp"

namespace birp::testing {

// Extended identifiers, outside every CANopen one: they frame a recording.
inline constexpr std::uint32_t kRecordingStartMarker = 0x1BADCAFE;
inline constexpr std::uint32_t kRecordingEndMarker = 0x1BADCAFF;

// Whether a candump -L line is one of the markers (the prefix both share in candump's text).
inline bool is_marker_line(const std::string& line) {
  return line.find(" 1BADCAF") != std::string::npos;
}

// Sends `marker` until the recording shows it (candump flushes every frame it writes).
inline void send_marker_until_recorded(drivers::SocketCanBus& bus, std::uint32_t marker,
                                       const std::string& log) {
  drivers::CanFrame frame;
  frame.id = marker;
  frame.extended = true;
  char text[16];
  std::snprintf(text, sizeof text, "%08" PRIX32 "#", marker);
  for (int tries = 0; tries < 500; ++tries) {
    ASSERT_EQ(bus.send(frame), drivers::Status::Ok);
    std::ifstream file(log);
    for (std::string line; std::getline(file, line);) {
      if (line.find(text) != std::string::npos) return;
    }
    drivers::sleep_until_ns(drivers::monotonic_now_ns() + 20'000'000);
  }
  FAIL() << "candump never recorded " << text;
}

// Starts candump -L and waits until it demonstrably records (the start marker shows up). An
// 8 MB receive buffer (seconds of traffic): a stalled emulated machine must not make candump
// drop what it is there to witness.
inline void start_recording(ChildProcess& candump, drivers::SocketCanBus& bus,
                            const std::string& interface, const std::string& log) {
  ASSERT_TRUE(candump.start({"candump", "-L", "-r", "8388608", interface}, log, Scheduling::Device))
      << "cannot start candump";
  send_marker_until_recorded(bus, kRecordingStartMarker, log);
}

// Ends the recording once candump has written everything sent before (the end marker shows
// up: the socket delivers in order), so that a buffered tail is not lost to the signal.
inline void stop_recording(ChildProcess& candump, drivers::SocketCanBus& bus,
                           const std::string& log) {
  send_marker_until_recorded(bus, kRecordingEndMarker, log);
  EXPECT_EQ(candump.stop(), 0);
}

}  // namespace birp::testing
