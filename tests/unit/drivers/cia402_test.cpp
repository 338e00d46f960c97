#include <array>
#include <drivers/cia402.hpp>

#include <gtest/gtest.h>

namespace birp::drivers::cia402 {
namespace {

constexpr std::array<State, 8> kStates{State::NotReadyToSwitchOn,  State::SwitchOnDisabled,
                                       State::ReadyToSwitchOn,     State::SwitchedOn,
                                       State::OperationEnabled,    State::QuickStopActive,
                                       State::FaultReactionActive, State::Fault};

// What a drive does with a master's command: it only sees the controlword bits.
State over_the_bus(State state, Command command) {
  return device_transition(state, decode_controlword(encode_command(command), 0));
}

TEST(Cia402, StatuswordPatternsDecodeToTheirStates) {
  EXPECT_EQ(decode_statusword(0x0250), State::SwitchOnDisabled);
  EXPECT_EQ(decode_statusword(0x0231), State::ReadyToSwitchOn);
  EXPECT_EQ(decode_statusword(0x0233), State::SwitchedOn);
  EXPECT_EQ(decode_statusword(0x1237), State::OperationEnabled);
  EXPECT_EQ(decode_statusword(0x0217), State::QuickStopActive);
  EXPECT_EQ(decode_statusword(0x021F), State::FaultReactionActive);
  EXPECT_EQ(decode_statusword(0x0218), State::Fault);
  for (State state : kStates) {
    EXPECT_EQ(decode_statusword(statusword_bits(state)), state) << to_string(state);
  }
}

TEST(Cia402, ControlwordCommandsDecodeAsEncoded) {
  for (Command command : {Command::Shutdown, Command::SwitchOn, Command::EnableOperation,
                          Command::DisableVoltage, Command::QuickStop}) {
    EXPECT_EQ(decode_controlword(encode_command(command), 0), command);
  }
  EXPECT_EQ(decode_controlword(encode_command(Command::DisableOperation), 0), Command::SwitchOn);
  // Fault reset acts on the rising edge of bit 7 only.
  EXPECT_EQ(decode_controlword(0x0080, 0x0000), Command::FaultReset);
  EXPECT_EQ(decode_controlword(0x0080, 0x0080), Command::DisableVoltage);
}

TEST(Cia402, TheMasterTableReachesEachGoalFromEveryNonFaultState) {
  for (State goal : {State::OperationEnabled, State::SwitchOnDisabled, State::QuickStopActive}) {
    for (State start : kStates) {
      if (start == State::Fault || start == State::FaultReactionActive ||
          start == State::NotReadyToSwitchOn) {
        continue;
      }
      State state = start;
      for (int step = 0; step < 6 && state != goal; ++step) {
        state = over_the_bus(state, command_toward(state, goal));
      }
      // Quick stop from a state without power ends in switch on disabled (transitions 7, 10).
      const bool quick_stop_unpowered = goal == State::QuickStopActive &&
                                        start != State::OperationEnabled &&
                                        start != State::QuickStopActive;
      EXPECT_EQ(state, quick_stop_unpowered ? State::SwitchOnDisabled : goal)
          << to_string(start) << " -> " << to_string(goal);
    }
  }
}

TEST(Cia402, FaultIsHeldUntilAFaultReset) {
  for (State goal : {State::OperationEnabled, State::SwitchOnDisabled, State::QuickStopActive}) {
    EXPECT_EQ(over_the_bus(State::Fault, command_toward(State::Fault, goal)), State::Fault);
  }
  EXPECT_EQ(device_transition(State::Fault, Command::FaultReset), State::SwitchOnDisabled);
}

TEST(Cia402, OrderlyDisableGoesThroughSwitchedOnAndReadyToSwitchOn) {
  State state = State::OperationEnabled;
  std::array<State, 3> seen{};
  for (State& s : seen) {
    state = over_the_bus(state, command_toward(state, State::SwitchOnDisabled));
    s = state;
  }
  EXPECT_EQ(seen[0], State::SwitchedOn);
  EXPECT_EQ(seen[1], State::ReadyToSwitchOn);
  EXPECT_EQ(seen[2], State::SwitchOnDisabled);
}

}  // namespace
}  // namespace birp::drivers::cia402
