#pragma once

#include <cstdint>
#include <drivers/status.hpp>

namespace birp::drivers {

// SYNC timed by the kernel: a CAN broadcast manager (CAN_BCM) cyclic transmission, so the SYNC
// period does not depend on the user-space cycle's jitter. Set ArmConfig::produce_sync = false
// when one of these runs on the bus.
class BcmSyncProducer {
 public:
  BcmSyncProducer() = default;
  BcmSyncProducer(const BcmSyncProducer&) = delete;
  BcmSyncProducer& operator=(const BcmSyncProducer&) = delete;
  ~BcmSyncProducer();

  // IoError if the interface is missing or can-bcm is not loaded; InvalidArgument for a period
  // under 1 us.
  [[nodiscard]] Status start(const char* interface, std::int64_t period_ns);
  // Deletes the cyclic transmission (and closes the socket).
  void stop();
  [[nodiscard]] bool running() const { return fd_ >= 0; }

 private:
  int fd_ = -1;
};

}  // namespace birp::drivers
