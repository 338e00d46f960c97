#pragma once

#include <cstdint>
#include <drivers/can_frame.hpp>
#include <drivers/status.hpp>
#include <span>

namespace birp::drivers {

// Accepts a frame when (frame.id & mask) == (id & mask) and the identifier widths agree.
struct CanFilter {
  std::uint32_t id = 0;
  std::uint32_t mask = 0;
  bool extended = false;
};

// The controller's fault confinement state, as its error reports tell it.
enum class BusState : std::uint8_t { ErrorActive, Warning, ErrorPassive, BusOff };

struct BusCounters {
  std::uint64_t sent = 0;
  std::uint64_t received = 0;
  std::uint64_t error_frames = 0;
  std::uint64_t tx_retries = 0;   // waits after the interface refused a frame (ENOBUFS, EAGAIN)
  std::uint64_t tx_dropped = 0;   // frames given up after the bounded retries
  std::uint64_t rx_overflow = 0;  // frames the kernel dropped because we read too slowly
};

// A CAN bus endpoint. Implementations: SocketCanBus (Linux), the tests' in-memory bus.
class CanBus {
 public:
  CanBus() = default;
  CanBus(const CanBus&) = delete;
  CanBus& operator=(const CanBus&) = delete;
  virtual ~CanBus() = default;

  // Queues one frame; never blocks longer than the bounded retry of the implementation.
  [[nodiscard]] virtual Status send(const CanFrame& frame) = 0;
  // Waits at most timeout_us (0: just looks) for one frame. Error reports come back as frames
  // with error set, after the bus state has been updated from them. Timeout when none came.
  [[nodiscard]] virtual Status receive(CanFrame& frame, std::int64_t timeout_us) = 0;
  // Replaces the acceptance filters (empty: accept every data frame).
  [[nodiscard]] virtual Status set_filters(std::span<const CanFilter> filters) = 0;
  [[nodiscard]] virtual BusState state() const = 0;
  [[nodiscard]] virtual BusCounters counters() const = 0;

 protected:
  CanBus(CanBus&&) = default;
  CanBus& operator=(CanBus&&) = default;
};

}  // namespace birp::drivers
