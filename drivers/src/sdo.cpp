#include <drivers/byte_order.hpp>
#include <drivers/cob_id.hpp>
#include <drivers/sdo.hpp>

namespace birp::drivers {
namespace {

// Command specifiers in the top three bits of byte 0.
constexpr std::uint8_t kInitiateDownloadRequest = 1;
constexpr std::uint8_t kInitiateUploadRequest = 2;
constexpr std::uint8_t kInitiateUploadResponse = 2;
constexpr std::uint8_t kInitiateDownloadResponse = 3;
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
  return static_cast<std::uint8_t>((specifier << 5U) | ((4U - size) << 2U) | 0x03U);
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

}  // namespace

CanFrame encode_sdo_request(std::uint8_t node, const SdoRequest& request) {
  const std::uint32_t id = cob_id(FunctionCode::SdoRequest, node);
  switch (request.kind) {
    case SdoKind::Download:
      return sdo_frame(id, expedited(kInitiateDownloadRequest, request.size), request.index,
                       request.subindex, request.value);
    case SdoKind::Upload:
      return sdo_frame(id, kInitiateUploadRequest << 5U, request.index, request.subindex, 0);
    case SdoKind::Abort:
      break;
  }
  return sdo_frame(id, kAbort << 5U, request.index, request.subindex, request.abort_code);
}

Status decode_sdo_request(const CanFrame& frame, SdoRequest& request) {
  if (!has_sdo_shape(frame)) return Status::Malformed;
  request.index = get_le<std::uint16_t>(frame.data, 1);
  request.subindex = frame.data[3];
  switch (frame.data[0] >> 5U) {
    case kInitiateDownloadRequest:
      request.kind = SdoKind::Download;
      return expedited_payload(frame, request.size, request.value);
    case kInitiateUploadRequest:
      request.kind = SdoKind::Upload;
      request.size = 0;
      return Status::Ok;
    case kAbort:
      request.kind = SdoKind::Abort;
      request.abort_code = get_le<std::uint32_t>(frame.data, 4);
      return Status::Ok;
    default:
      return Status::Malformed;
  }
}

CanFrame encode_sdo_response(std::uint8_t node, const SdoResponse& response) {
  const std::uint32_t id = cob_id(FunctionCode::SdoResponse, node);
  switch (response.kind) {
    case SdoKind::Download:
      return sdo_frame(id, kInitiateDownloadResponse << 5U, response.index, response.subindex, 0);
    case SdoKind::Upload:
      return sdo_frame(id, expedited(kInitiateUploadResponse, response.size), response.index,
                       response.subindex, response.value);
    case SdoKind::Abort:
      break;
  }
  return sdo_frame(id, kAbort << 5U, response.index, response.subindex, response.abort_code);
}

Status decode_sdo_response(const CanFrame& frame, SdoResponse& response) {
  if (!has_sdo_shape(frame)) return Status::Malformed;
  response.index = get_le<std::uint16_t>(frame.data, 1);
  response.subindex = frame.data[3];
  switch (frame.data[0] >> 5U) {
    case kInitiateDownloadResponse:
      response.kind = SdoKind::Download;
      return Status::Ok;
    case kInitiateUploadResponse:
      response.kind = SdoKind::Upload;
      return expedited_payload(frame, response.size, response.value);
    case kAbort:
      response.kind = SdoKind::Abort;
      response.abort_code = get_le<std::uint32_t>(frame.data, 4);
      return Status::Ok;
    default:
      return Status::Malformed;
  }
}

}  // namespace birp::drivers
