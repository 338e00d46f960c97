#include <drivers/sdo_client.hpp>

namespace birp::drivers {

void SdoClient::reset(std::uint8_t node) {
  node_ = node;
  state_ = SdoTransferState::Idle;
}

Status SdoClient::start(const SdoRequest& request, std::int64_t now_ns, std::int64_t timeout_ns,
                        CanBus& bus) {
  if (state_ == SdoTransferState::Pending) return Status::NotReady;
  if (request.kind == SdoKind::Download && (request.size == 0 || request.size > 4)) {
    return Status::InvalidArgument;
  }
  request_ = request;
  value_ = 0;
  abort_code_ = 0;
  deadline_ns_ = now_ns + timeout_ns;
  const Status sent = bus.send(encode_sdo_request(node_, request));
  if (!is_ok(sent)) {
    finish(sent);
    return sent;
  }
  state_ = SdoTransferState::Pending;
  return Status::Ok;
}

Status SdoClient::on_response(const CanFrame& frame) {
  SdoResponse response;
  if (const Status s = decode_sdo_response(frame, response); !is_ok(s)) return s;
  if (state_ != SdoTransferState::Pending) return Status::Ignored;  // late or unsolicited
  if (response.index != request_.index || response.subindex != request_.subindex) {
    finish(Status::ProtocolError);
    return Status::ProtocolError;
  }
  if (response.kind == SdoKind::Abort) {
    abort_code_ = response.abort_code;
    finish(Status::SdoAborted);
    return Status::Ok;
  }
  if (response.kind != request_.kind) {
    finish(Status::ProtocolError);
    return Status::ProtocolError;
  }
  value_ = response.value;
  finish(Status::Ok);
  return Status::Ok;
}

void SdoClient::poll(std::int64_t now_ns, CanBus& bus) {
  if (state_ != SdoTransferState::Pending || now_ns < deadline_ns_) return;
  SdoRequest abort = request_;
  abort.kind = SdoKind::Abort;
  abort.abort_code = static_cast<std::uint32_t>(SdoAbortCode::Timeout);
  (void)bus.send(encode_sdo_request(node_, abort));  // best effort: we give up either way
  abort_code_ = abort.abort_code;
  finish(Status::Timeout);
}

}  // namespace birp::drivers
