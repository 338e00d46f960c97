#include <array>
#include <drivers/cia402.hpp>

namespace birp::drivers::cia402 {
namespace {

// Statusword patterns (CiA 402 table "state coding").
struct StatePattern {
  std::uint16_t mask;
  std::uint16_t value;
  State state;
};
constexpr std::array<StatePattern, 8> kStatePatterns{{
    {0x004F, 0x0000, State::NotReadyToSwitchOn},
    {0x004F, 0x0040, State::SwitchOnDisabled},
    {0x006F, 0x0021, State::ReadyToSwitchOn},
    {0x006F, 0x0023, State::SwitchedOn},
    {0x006F, 0x0027, State::OperationEnabled},
    {0x006F, 0x0007, State::QuickStopActive},
    {0x004F, 0x000F, State::FaultReactionActive},
    {0x004F, 0x0008, State::Fault},
}};

// Device transitions: (from, command) -> to. Anything not listed leaves the state unchanged;
// transitions 0, 1, 13 and 14 are the device's own (power-up, fault detection).
struct Transition {
  State from;
  Command command;
  State to;
};
constexpr std::array<Transition, 16> kTransitions{{
    {State::SwitchOnDisabled, Command::Shutdown, State::ReadyToSwitchOn},         // 2
    {State::ReadyToSwitchOn, Command::SwitchOn, State::SwitchedOn},               // 3
    {State::ReadyToSwitchOn, Command::EnableOperation, State::OperationEnabled},  // 3 + 4
    {State::ReadyToSwitchOn, Command::DisableVoltage, State::SwitchOnDisabled},   // 7
    {State::ReadyToSwitchOn, Command::QuickStop, State::SwitchOnDisabled},        // 7
    {State::SwitchedOn, Command::EnableOperation, State::OperationEnabled},       // 4
    {State::SwitchedOn, Command::Shutdown, State::ReadyToSwitchOn},               // 6
    {State::SwitchedOn, Command::DisableVoltage, State::SwitchOnDisabled},        // 10
    {State::SwitchedOn, Command::QuickStop, State::SwitchOnDisabled},             // 10
    {State::OperationEnabled, Command::SwitchOn, State::SwitchedOn},       // 5: disable operation
    {State::OperationEnabled, Command::Shutdown, State::ReadyToSwitchOn},  // 8
    {State::OperationEnabled, Command::DisableVoltage, State::SwitchOnDisabled},  // 9
    {State::OperationEnabled, Command::QuickStop, State::QuickStopActive},        // 11
    {State::QuickStopActive, Command::DisableVoltage, State::SwitchOnDisabled},   // 12
    {State::QuickStopActive, Command::EnableOperation, State::OperationEnabled},  // 16
    {State::Fault, Command::FaultReset, State::SwitchOnDisabled},                 // 15
}};

// Master side: (state, goal) -> command. Missing pairs mean "hold": DisableVoltage.
struct Step {
  State state;
  State goal;
  Command command;
};
constexpr std::array<Step, 13> kSteps{{
    {State::SwitchOnDisabled, State::OperationEnabled, Command::Shutdown},
    {State::ReadyToSwitchOn, State::OperationEnabled, Command::SwitchOn},
    {State::SwitchedOn, State::OperationEnabled, Command::EnableOperation},
    {State::OperationEnabled, State::OperationEnabled, Command::EnableOperation},
    {State::QuickStopActive, State::OperationEnabled, Command::DisableVoltage},
    {State::OperationEnabled, State::SwitchOnDisabled, Command::DisableOperation},
    {State::SwitchedOn, State::SwitchOnDisabled, Command::Shutdown},
    {State::ReadyToSwitchOn, State::SwitchOnDisabled, Command::DisableVoltage},
    {State::OperationEnabled, State::QuickStopActive, Command::QuickStop},
    {State::QuickStopActive, State::QuickStopActive, Command::QuickStop},
    {State::SwitchedOn, State::QuickStopActive, Command::QuickStop},
    {State::ReadyToSwitchOn, State::QuickStopActive, Command::QuickStop},
    {State::SwitchOnDisabled, State::QuickStopActive, Command::DisableVoltage},
}};

}  // namespace

State decode_statusword(std::uint16_t statusword) {
  for (const StatePattern& p : kStatePatterns) {
    if ((statusword & p.mask) == p.value) return p.state;
  }
  return State::NotReadyToSwitchOn;  // patterns outside the table: treat as not ready
}

std::uint16_t statusword_bits(State state) {
  std::uint16_t bits = 0;
  for (const StatePattern& p : kStatePatterns) {
    if (p.state == state) bits = p.value;
  }
  // Bit 5 (quick stop) reads 1 while no quick stop is active, where the pattern leaves it free.
  const bool quick_stop_free = state == State::FaultReactionActive || state == State::Fault;
  return quick_stop_free ? static_cast<std::uint16_t>(bits | 0x0020U) : bits;
}

std::uint16_t encode_command(Command command) {
  switch (command) {
    case Command::Shutdown:
      return 0x0006;
    case Command::SwitchOn:
      return 0x0007;
    case Command::DisableOperation:
      return 0x0007;
    case Command::EnableOperation:
      return 0x000F;
    case Command::DisableVoltage:
      return 0x0000;
    case Command::QuickStop:
      return 0x0002;
    case Command::FaultReset:
      return 0x0080;
  }
  return 0x0000;
}

Command decode_controlword(std::uint16_t controlword, std::uint16_t previous_controlword) {
  if ((controlword & 0x0080U) != 0 && (previous_controlword & 0x0080U) == 0) {
    return Command::FaultReset;
  }
  if ((controlword & 0x0002U) == 0) return Command::DisableVoltage;  // xxxx xx0x
  if ((controlword & 0x0004U) == 0) return Command::QuickStop;       // xxxx x01x
  if ((controlword & 0x0001U) == 0) return Command::Shutdown;        // xxxx x110
  if ((controlword & 0x0008U) == 0) return Command::SwitchOn;        // xxxx 0111
  return Command::EnableOperation;                                   // xxxx 1111
}

State device_transition(State state, Command command) {
  for (const Transition& t : kTransitions) {
    if (t.from == state && t.command == command) return t.to;
  }
  return state;
}

Command command_toward(State state, State goal) {
  for (const Step& s : kSteps) {
    if (s.state == state && s.goal == goal) return s.command;
  }
  return Command::DisableVoltage;
}

const char* to_string(State state) {
  switch (state) {
    case State::NotReadyToSwitchOn:
      return "not ready to switch on";
    case State::SwitchOnDisabled:
      return "switch on disabled";
    case State::ReadyToSwitchOn:
      return "ready to switch on";
    case State::SwitchedOn:
      return "switched on";
    case State::OperationEnabled:
      return "operation enabled";
    case State::QuickStopActive:
      return "quick stop active";
    case State::FaultReactionActive:
      return "fault reaction active";
    case State::Fault:
      return "fault";
  }
  return "unknown";
}

}  // namespace birp::drivers::cia402
