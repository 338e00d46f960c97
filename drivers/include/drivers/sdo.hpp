#pragma once

#include <cstdint>
#include <drivers/can_frame.hpp>
#include <drivers/status.hpp>

namespace birp::drivers {

// SDO abort codes (CiA 301) used by our client and the simulated drives' server.
enum class SdoAbortCode : std::uint32_t {
  None = 0,
  Timeout = 0x0504'0000,
  InvalidCommand = 0x0504'0001,
  UnsupportedAccess = 0x0601'0000,
  WriteOnly = 0x0601'0001,
  ReadOnly = 0x0601'0002,
  NoObject = 0x0602'0000,
  CannotMap = 0x0604'0041,
  MappingTooLong = 0x0604'0042,
  LengthMismatch = 0x0607'0010,
  NoSubindex = 0x0609'0011,
  ValueRange = 0x0609'0030,
  General = 0x0800'0000,
  DeviceState = 0x0800'0022,
};

// Expedited transfers only (at most 4 data bytes): what CiA 402 configuration needs.
enum class SdoKind : std::uint8_t { Download, Upload, Abort };

// One SDO frame's meaning. From client to server (a request): write value of size bytes
// (Download), read (Upload), or abort. From server to client (a response): download confirmed
// (Download), upload data (Upload, size 0 when the server did not indicate it), or abort.
struct SdoMessage {
  SdoKind kind = SdoKind::Upload;
  std::uint16_t index = 0;
  std::uint8_t subindex = 0;
  std::uint8_t size = 0;  // 1..4 where the frame carries data
  std::uint32_t value = 0;
  std::uint32_t abort_code = 0;
};
using SdoRequest = SdoMessage;
using SdoResponse = SdoMessage;

[[nodiscard]] CanFrame encode_sdo_request(std::uint8_t node, const SdoRequest& request);
// Malformed for anything but an 8-byte expedited request or abort; index and subindex are
// filled in whenever the frame had 8 bytes so that a server can abort the right object.
[[nodiscard]] Status decode_sdo_request(const CanFrame& frame, SdoRequest& request);

[[nodiscard]] CanFrame encode_sdo_response(std::uint8_t node, const SdoResponse& response);
[[nodiscard]] Status decode_sdo_response(const CanFrame& frame, SdoResponse& response);

}  // namespace birp::drivers
