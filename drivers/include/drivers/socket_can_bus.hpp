#pragma once

#include <array>
#include <cstdint>
#include <drivers/can_bus.hpp>
#include <drivers/transmit_retry.hpp>

namespace birp::drivers {

struct SocketCanOptions {
  bool fd = false;            // CAN_RAW_FD_FRAMES: FD frames in and out (out: the FD MTU too)
  bool receive_own = false;   // CAN_RAW_RECV_OWN_MSGS
  bool report_errors = true;  // CAN_RAW_ERR_FILTER: controller problems, bus-off, restarts
  RetryPolicy retry;
};

// A CAN_RAW socket on one interface (Linux SocketCAN), non-blocking: receive() waits with
// poll(), never longer than its timeout; send() retries a full queue within RetryPolicy.
// Kernel receive timestamps (SO_TIMESTAMPNS) and receive-queue drops (SO_RXQ_OVFL) are kept.
class SocketCanBus final : public CanBus {
 public:
  SocketCanBus() = default;
  SocketCanBus(SocketCanBus&& other) noexcept;
  SocketCanBus& operator=(SocketCanBus&& other) noexcept;
  ~SocketCanBus() override;

  // IoError (errno kept in last_errno()) if the interface is missing or refuses the options.
  [[nodiscard]] Status open(const char* interface, const SocketCanOptions& options = {});
  void close();
  [[nodiscard]] bool is_open() const { return fd_ >= 0; }

  [[nodiscard]] Status send(const CanFrame& frame) override;
  [[nodiscard]] Status receive(CanFrame& frame, std::int64_t timeout_us) override;
  // At most kMaxFilters; InvalidArgument beyond.
  [[nodiscard]] Status set_filters(std::span<const CanFilter> filters) override;
  [[nodiscard]] BusState state() const override { return state_; }
  [[nodiscard]] BusCounters counters() const override { return counters_; }

  // The bound interface's MTU now (CAN_MTU 16, CANFD_MTU 72): FD frames cross it only at 72.
  [[nodiscard]] Status interface_mtu(int& mtu);

  [[nodiscard]] int last_errno() const { return last_errno_; }
  [[nodiscard]] int native_handle() const { return fd_; }

  static constexpr std::size_t kMaxFilters = 16;

 private:
  int fd_ = -1;
  unsigned interface_index_ = 0;
  SocketCanOptions options_;
  BusState state_ = BusState::ErrorActive;
  BusCounters counters_;
  int last_errno_ = 0;
};

// The controller state after one SocketCAN error frame (linux/can/error.h): bus-off, error
// passive, warning, or back to error active (restarted, or the controller says so).
[[nodiscard]] BusState bus_state_after(BusState current, const CanFrame& error_frame);

// For programs: opens the interface, or says on stderr why not (the errno text) and returns false.
[[nodiscard]] bool open_or_report(SocketCanBus& bus, const char* interface, bool fd);

}  // namespace birp::drivers
