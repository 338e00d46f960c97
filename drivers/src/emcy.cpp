#include <drivers/byte_order.hpp>
#include <drivers/cob_id.hpp>
#include <drivers/emcy.hpp>

namespace birp::drivers {

CanFrame encode_emcy(std::uint8_t node, const Emcy& emcy) {
  CanFrame frame;
  frame.id = cob_id(FunctionCode::Emcy, node);
  frame.length = 8;
  put_le<std::uint16_t>(frame.data, 0, emcy.code);
  frame.data[2] = emcy.error_register;
  for (std::size_t i = 0; i < emcy.vendor.size(); ++i)
    frame.data[3 + i] = emcy.vendor[i];
  return frame;
}

Status decode_emcy(const CanFrame& frame, std::uint8_t& node, Emcy& emcy) {
  const std::uint32_t base = static_cast<std::uint32_t>(FunctionCode::Emcy);
  if (frame.extended || frame.id <= base || frame.id > base + kMaxNodeId) return Status::Ignored;
  if (frame.length != 8 || frame.remote || frame.fd) return Status::Malformed;
  node = static_cast<std::uint8_t>(frame.id - base);
  emcy.code = get_le<std::uint16_t>(frame.data, 0);
  emcy.error_register = frame.data[2];
  for (std::size_t i = 0; i < emcy.vendor.size(); ++i)
    emcy.vendor[i] = frame.data[3 + i];
  return Status::Ok;
}

}  // namespace birp::drivers
