#include <drivers/cob_id.hpp>
#include <drivers/nmt.hpp>

namespace birp::drivers {

CanFrame nmt_command_frame(NmtCommand command, std::uint8_t node) {
  CanFrame frame;
  frame.id = cob_id(FunctionCode::Nmt, 0);
  frame.length = 2;
  frame.data[0] = static_cast<std::uint8_t>(command);
  frame.data[1] = node;
  return frame;
}

Status decode_nmt_command(const CanFrame& frame, NmtCommand& command, std::uint8_t& node) {
  if (frame.id != cob_id(FunctionCode::Nmt, 0) || frame.extended || frame.remote) {
    return Status::Ignored;
  }
  if (frame.length != 2 || frame.data[1] > kMaxNodeId) return Status::Malformed;
  switch (frame.data[0]) {
    case 0x01:
    case 0x02:
    case 0x80:
    case 0x81:
    case 0x82:
      command = static_cast<NmtCommand>(frame.data[0]);
      node = frame.data[1];
      return Status::Ok;
    default:
      return Status::Malformed;
  }
}

CanFrame heartbeat_frame(std::uint8_t node, NmtState state) {
  CanFrame frame;
  frame.id = cob_id(FunctionCode::Heartbeat, node);
  frame.length = 1;
  frame.data[0] = static_cast<std::uint8_t>(state);
  return frame;
}

Status decode_heartbeat(const CanFrame& frame, std::uint8_t& node, NmtState& state) {
  const std::uint32_t base = static_cast<std::uint32_t>(FunctionCode::Heartbeat);
  if (frame.extended || frame.id <= base || frame.id > base + kMaxNodeId) return Status::Ignored;
  if (frame.length != 1 || frame.remote) return Status::Malformed;
  switch (frame.data[0] & 0x7FU) {  // bit 7 is the toggle of the old node guarding
    case 0x00:
    case 0x04:
    case 0x05:
    case 0x7F:
      node = static_cast<std::uint8_t>(frame.id - base);
      state = static_cast<NmtState>(frame.data[0] & 0x7FU);
      return Status::Ok;
    default:
      return Status::Malformed;
  }
}

CanFrame sync_frame() {
  CanFrame frame;
  frame.id = cob_id(FunctionCode::Sync, 0);
  return frame;
}

bool is_sync(const CanFrame& frame) {
  return frame.id == cob_id(FunctionCode::Sync, 0) && !frame.extended && !frame.remote &&
         frame.length <= 1;
}

}  // namespace birp::drivers
