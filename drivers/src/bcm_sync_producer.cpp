#include <array>
#include <cstring>
#include <drivers/bcm_sync_producer.hpp>
#include <drivers/nmt.hpp>
#include <drivers/system_integer.hpp>
#include <linux/can.h>
#include <linux/can/bcm.h>
#include <net/if.h>
#include <sys/socket.h>
#include <unistd.h>

namespace birp::drivers {
namespace {

// A bcm_msg_head followed by its frames (the head ends in a flexible array member).
struct BcmMessage {
  alignas(bcm_msg_head) std::array<std::uint8_t, sizeof(bcm_msg_head) + sizeof(can_frame)> bytes{};

  void set(const bcm_msg_head& head, const can_frame& frame) {
    std::memcpy(bytes.data(), &head, sizeof head);
    std::memcpy(bytes.data() + sizeof head, &frame, sizeof frame);
  }
};

}  // namespace

BcmSyncProducer::~BcmSyncProducer() {
  stop();
}

Status BcmSyncProducer::start(const char* interface, std::int64_t period_ns) {
  stop();
  if (period_ns < 1000) return Status::InvalidArgument;
  const unsigned index = if_nametoindex(interface);
  if (index == 0) return Status::IoError;
  const int fd = socket(PF_CAN, SOCK_DGRAM | SOCK_CLOEXEC, CAN_BCM);
  if (fd < 0) return Status::IoError;
  sockaddr_can address{};
  address.can_family = AF_CAN;
  address.can_ifindex = static_cast<int>(index);
  if (connect(fd, reinterpret_cast<const sockaddr*>(&address), sizeof address) != 0) {
    ::close(fd);
    return Status::IoError;
  }
  const CanFrame sync = sync_frame();
  bcm_msg_head head{};
  head.opcode = TX_SETUP;
  head.flags = SETTIMER | STARTTIMER;
  head.count = 0;  // no initial burst: ival2 from the start
  head.ival2.tv_sec = to_system_integer<decltype(head.ival2.tv_sec)>(period_ns / 1'000'000'000);
  head.ival2.tv_usec =
      to_system_integer<decltype(head.ival2.tv_usec)>((period_ns % 1'000'000'000) / 1000);
  head.can_id = sync.id;
  head.nframes = 1;
  can_frame frame{};
  frame.can_id = sync.id;
  frame.len = sync.length;
  BcmMessage message;
  message.set(head, frame);
  if (write(fd, message.bytes.data(), message.bytes.size()) !=
      static_cast<ssize_t>(message.bytes.size())) {
    ::close(fd);
    return Status::IoError;
  }
  fd_ = fd;
  return Status::Ok;
}

void BcmSyncProducer::stop() {
  if (fd_ < 0) return;
  bcm_msg_head head{};
  head.opcode = TX_DELETE;
  head.can_id = sync_frame().id;
  // Closing the socket deletes its cyclic jobs as well; the explicit delete stops it at once.
  (void)!write(fd_, &head, sizeof head);
  ::close(fd_);
  fd_ = -1;
}

}  // namespace birp::drivers
