// SocketCAN error frames (linux/can/error.h) to the controller state the bus reports.
#include <drivers/socket_can_bus.hpp>

#include <gtest/gtest.h>

namespace birp::drivers {
namespace {

CanFrame error_frame(std::uint32_t classes, std::uint8_t controller = 0) {
  CanFrame frame;
  frame.error = true;
  frame.id = classes;
  frame.length = 8;
  frame.data[1] = controller;
  return frame;
}

TEST(BusStateAfter, FollowsTheControllersReports) {
  constexpr std::uint32_t kCrtl = 0x04;
  constexpr std::uint32_t kBusOff = 0x40;
  constexpr std::uint32_t kRestarted = 0x100;
  BusState state = BusState::ErrorActive;
  state = bus_state_after(state, error_frame(kCrtl, 0x08));  // TX warning
  EXPECT_EQ(state, BusState::Warning);
  state = bus_state_after(state, error_frame(kCrtl, 0x10));  // RX passive
  EXPECT_EQ(state, BusState::ErrorPassive);
  state = bus_state_after(state, error_frame(kBusOff));
  EXPECT_EQ(state, BusState::BusOff);
  state = bus_state_after(state, error_frame(kRestarted));
  EXPECT_EQ(state, BusState::ErrorActive);
  state = bus_state_after(BusState::ErrorPassive, error_frame(kCrtl, 0x40));  // back to active
  EXPECT_EQ(state, BusState::ErrorActive);
  CanFrame data;
  data.id = 0x40;  // a data frame with the same bits is no error report
  EXPECT_EQ(bus_state_after(BusState::Warning, data), BusState::Warning);
}

}  // namespace
}  // namespace birp::drivers
