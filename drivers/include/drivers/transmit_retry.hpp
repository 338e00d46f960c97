#pragma once

#include <cstdint>
#include <drivers/can_bus.hpp>

namespace birp::drivers {

// How long a send may keep trying when the interface's queue is full (ENOBUFS) or the socket
// buffer is (EAGAIN): attempts in all, waiting first_wait_us, then twice that, ... in between.
// The defaults bound one send to 150 us of waiting.
struct RetryPolicy {
  std::uint32_t attempts = 3;
  std::int64_t first_wait_us = 50;
};

enum class WriteOutcome : std::uint8_t { Written, Busy, Failed };

// Runs write() until it is Written or Failed or the attempts are spent, calling wait(us) (a
// sleep, never a spin) between tries; every wait and every give-up is counted.
template <typename Write, typename Wait>
[[nodiscard]] Status transmit_with_retry(Write&& write, Wait&& wait, const RetryPolicy& policy,
                                         BusCounters& counters) {
  std::int64_t wait_us = policy.first_wait_us;
  for (std::uint32_t attempt = 1;; ++attempt) {
    switch (write()) {
      case WriteOutcome::Written:
        ++counters.sent;
        return Status::Ok;
      case WriteOutcome::Failed:
        return Status::IoError;
      case WriteOutcome::Busy:
        break;
    }
    if (attempt >= policy.attempts) {
      ++counters.tx_dropped;
      return Status::TxBufferFull;
    }
    ++counters.tx_retries;
    wait(wait_us);
    wait_us *= 2;
  }
}

}  // namespace birp::drivers
