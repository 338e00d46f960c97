#pragma once

#include <cstdint>

namespace birp::drivers::cia402 {

// The CiA 402 power state machine, shared by the master (which reads states from the statusword
// and picks controlword commands) and the simulated drives (which apply commands). Both sides
// are tables in cia402.cpp.
enum class State : std::uint8_t {
  NotReadyToSwitchOn,
  SwitchOnDisabled,
  ReadyToSwitchOn,
  SwitchedOn,
  OperationEnabled,
  QuickStopActive,
  FaultReactionActive,
  Fault,
};

// Controlword commands (bits 0-3 and 7). DisableOperation and SwitchOn share a bit pattern
// (the device tells them apart by its state), so decoding yields SwitchOn for both.
enum class Command : std::uint8_t {
  Shutdown,
  SwitchOn,
  DisableOperation,
  EnableOperation,
  DisableVoltage,
  QuickStop,
  FaultReset,
};

// Object dictionary indices of the profile (the ones this project uses).
inline constexpr std::uint16_t kControlword = 0x6040;
inline constexpr std::uint16_t kStatusword = 0x6041;
inline constexpr std::uint16_t kQuickStopOption = 0x605A;
inline constexpr std::uint16_t kModesOfOperation = 0x6060;
inline constexpr std::uint16_t kModesOfOperationDisplay = 0x6061;
inline constexpr std::uint16_t kPositionActual = 0x6064;
inline constexpr std::uint16_t kFollowingErrorWindow = 0x6065;
inline constexpr std::uint16_t kFollowingErrorTimeout = 0x6066;
inline constexpr std::uint16_t kTargetPosition = 0x607A;
inline constexpr std::uint16_t kSoftwarePositionLimit = 0x607D;
inline constexpr std::uint16_t kInterpolationPeriod = 0x60C2;
inline constexpr std::uint16_t kSupportedModes = 0x6502;
inline constexpr std::int8_t kCyclicSynchronousPosition = 8;
// 0x1000 of a CiA 402 servo drive: profile 402 (0x0192), type servo (0x0002).
inline constexpr std::uint32_t kServoDeviceType = 0x0002'0192;

// Statusword bits beyond the state pattern.
inline constexpr std::uint16_t kVoltageEnabled = 1U << 4U;
inline constexpr std::uint16_t kWarning = 1U << 7U;
inline constexpr std::uint16_t kRemote = 1U << 9U;
inline constexpr std::uint16_t kTargetReached = 1U << 10U;
inline constexpr std::uint16_t kInternalLimitActive = 1U << 11U;
inline constexpr std::uint16_t kFollowingTarget = 1U << 12U;  // CSP: drive follows the target
inline constexpr std::uint16_t kFollowingError = 1U << 13U;

[[nodiscard]] State decode_statusword(std::uint16_t statusword);
// The state's bit pattern (bits 0-3, 5, 6); the caller ORs in the other bits.
[[nodiscard]] std::uint16_t statusword_bits(State state);

[[nodiscard]] std::uint16_t encode_command(Command command);
// previous_controlword is needed because Fault reset acts on the rising edge of bit 7.
[[nodiscard]] Command decode_controlword(std::uint16_t controlword,
                                         std::uint16_t previous_controlword);

// Device side: the state after a command (transitions 2-16 of CiA 402; unchanged otherwise).
[[nodiscard]] State device_transition(State state, Command command);
// Master side: the command that moves a drive one transition toward goal (goal is one of
// SwitchOnDisabled, OperationEnabled, QuickStopActive). Fault states are held: resetting them
// is the caller's explicit decision.
[[nodiscard]] Command command_toward(State state, State goal);

[[nodiscard]] const char* to_string(State state);

}  // namespace birp::drivers::cia402
