#pragma once

#include <cstdint>

namespace birp::drivers {

// Every fallible drivers call returns one of these by value (no exceptions on the robot).
enum class Status : std::uint8_t {
  Ok = 0,
  Timeout,          // nothing arrived (or no answer came) within the time allowed
  TxBufferFull,     // the interface kept refusing a frame after the bounded retries
  Malformed,        // bytes that do not decode: wrong length, version, range or value
  Ignored,          // a well-formed frame that is not addressed to this receiver
  InvalidArgument,  // a configuration or argument outside its documented range
  IoError,          // the operating system refused (socket, bind, interface)
  SdoAborted,       // the SDO server answered with an abort code
  ProtocolError,    // an answer that does not fit the request (index, command specifier)
  BusOff,           // the CAN controller went bus-off
  DoesNotFit,       // a bus configuration whose worst-case load exceeds the limit
  DriveFault,       // a drive reported or showed a fault
  NotReady,         // the call needs a state that has not been reached
};

[[nodiscard]] constexpr bool is_ok(Status status) {
  return status == Status::Ok;
}

// A stable, human-readable name for logs and tool messages.
[[nodiscard]] const char* to_string(Status status);

}  // namespace birp::drivers
