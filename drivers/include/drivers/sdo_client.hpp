#pragma once

#include <cstdint>
#include <drivers/can_bus.hpp>
#include <drivers/sdo.hpp>

namespace birp::drivers {

enum class SdoTransferState : std::uint8_t { Idle, Pending, Done, Failed };

// One expedited SDO transfer at a time to one node, driven without blocking: start() sends the
// request, on_response() takes the server's frames, poll() turns silence into a timeout (and
// tells the server with an abort, as CiA 301 asks).
class SdoClient {
 public:
  void reset(std::uint8_t node);
  [[nodiscard]] Status start(const SdoRequest& request, std::int64_t now_ns,
                             std::int64_t timeout_ns, CanBus& bus);
  // A frame from 0x580 + node. Malformed frames are dropped (the transfer keeps waiting); an
  // answer for another object fails the transfer with ProtocolError.
  [[nodiscard]] Status on_response(const CanFrame& frame);
  void poll(std::int64_t now_ns, CanBus& bus);
  // Done or Failed -> Idle, ready for the next start().
  void acknowledge() { state_ = SdoTransferState::Idle; }

  [[nodiscard]] SdoTransferState state() const { return state_; }
  // Ok after Done; Timeout, SdoAborted or ProtocolError after Failed.
  [[nodiscard]] Status result() const { return result_; }
  [[nodiscard]] std::uint32_t value() const { return value_; }
  [[nodiscard]] std::uint32_t abort_code() const { return abort_code_; }
  [[nodiscard]] const SdoRequest& request() const { return request_; }

 private:
  void finish(Status result) {
    result_ = result;
    state_ = is_ok(result) ? SdoTransferState::Done : SdoTransferState::Failed;
  }

  std::uint8_t node_ = 0;
  SdoTransferState state_ = SdoTransferState::Idle;
  SdoRequest request_;
  std::int64_t deadline_ns_ = 0;
  Status result_ = Status::Ok;
  std::uint32_t value_ = 0;
  std::uint32_t abort_code_ = 0;
};

}  // namespace birp::drivers
