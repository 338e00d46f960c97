#include <drivers/byte_order.hpp>
#include <drivers/cob_id.hpp>
#include <drivers/sdo.hpp>

namespace birp::drivers {
namespace {

// Command specifiers (top three bits of byte 0) of each direction. Data travels with the
// download request and with the upload response.
struct Direction {
  FunctionCode code;
  std::uint8_t download;
  std::uint8_t upload;
  SdoKind with_data;
};
constexpr Direction kRequest{FunctionCode::SdoRx, 1, 2, SdoKind::Download};
constexpr Direction kResponse{FunctionCode::SdoTx, 3, 2, SdoKind::Upload};
constexpr std::uint8_t kAbort = 4;

CanFrame sdo_frame(std::uint32_t id, std::uint8_t command, std::uint16_t index,
                   std::uint8_t subindex, std::uint32_t value) {
  CanFrame frame;
  frame.id = id;
  frame.length = 8;
  frame.data[0] = command;
  put_le<std::uint16_t>(frame.data, 1, index);
  frame.data[3] = subindex;
  put_le<std::uint32_t>(frame.data, 4, value);
  return frame;
}

// Byte 0 of an expedited transfer carrying size bytes: e = 1, s = 1, n = 4 - size.
std::uint8_t expedited(std::uint8_t specifier, std::uint8_t size) {
  return static_cast<std::uint8_t>((unsigned{specifier} << 5U) | ((4U - size) << 2U) | 0x03U);
}

// Size and value of an expedited payload; size 0 when the sender did not indicate it.
Status expedited_payload(const CanFrame& frame, std::uint8_t& size, std::uint32_t& value) {
  const std::uint8_t command = frame.data[0];
  if ((command & 0x02U) == 0) return Status::Malformed;  // segmented: not supported
  size = (command & 0x01U) != 0 ? static_cast<std::uint8_t>(4U - ((command >> 2U) & 0x03U)) : 0;
  value = get_le<std::uint32_t>(frame.data, 4);
  if (size != 0 && size < 4) value &= (1U << (8U * size)) - 1U;
  return Status::Ok;
}

bool has_sdo_shape(const CanFrame& frame) {
  return frame.length == 8 && !frame.extended && !frame.remote && !frame.fd;
}

CanFrame encode(const Direction& direction, std::uint8_t node, const SdoMessage& message) {
  const std::uint32_t id = cob_id(direction.code, node);
  if (message.kind == SdoKind::Abort) {
    return sdo_frame(id, kAbort << 5U, message.index, message.subindex, message.abort_code);
  }
  const std::uint8_t specifier =
      message.kind == SdoKind::Download ? direction.download : direction.upload;
  if (message.kind == direction.with_data) {
    return sdo_frame(id, expedited(specifier, message.size), message.index, message.subindex,
                     message.value);
  }
  return sdo_frame(id, static_cast<std::uint8_t>(specifier << 5U), message.index, message.subindex,
                   0);
}

Status decode(const Direction& direction, const CanFrame& frame, SdoMessage& message) {
  if (!has_sdo_shape(frame)) return Status::Malformed;
  message.index = get_le<std::uint16_t>(frame.data, 1);
  message.subindex = frame.data[3];
  const std::uint8_t specifier = frame.data[0] >> 5U;
  if (specifier == kAbort) {
    message.kind = SdoKind::Abort;
    message.abort_code = get_le<std::uint32_t>(frame.data, 4);
    return Status::Ok;
  }
  if (specifier != direction.download && specifier != direction.upload) return Status::Malformed;
  message.kind = specifier == direction.download ? SdoKind::Download : SdoKind::Upload;
  message.size = 0;
  if (message.kind != direction.with_data) return Status::Ok;
  return expedited_payload(frame, message.size, message.value);
}

}  // namespace

CanFrame encode_sdo_request(std::uint8_t node, const SdoRequest& request) {
  return encode(kRequest, node, request);
}

Status decode_sdo_request(const CanFrame& frame, SdoRequest& request) {
  return decode(kRequest, frame, request);
}

CanFrame encode_sdo_response(std::uint8_t node, const SdoResponse& response) {
  return encode(kResponse, node, response);
}

Status decode_sdo_response(const CanFrame& frame, SdoResponse& response) {
  return decode(kResponse, frame, response);
}

}  // namespace birp::drivers
