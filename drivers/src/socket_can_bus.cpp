#include <algorithm>
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <ctime>
#include <drivers/monotonic_clock.hpp>
#include <drivers/socket_can_bus.hpp>
#include <linux/can.h>
#include <linux/can/error.h>
#include <linux/can/raw.h>
#include <net/if.h>
#include <poll.h>
#include <sys/ioctl.h>
#include <sys/socket.h>
#include <unistd.h>
#include <utility>

namespace birp::drivers {
namespace {

void sleep_us(std::int64_t us) {
  const timespec pause = to_timespec(us * 1000);
  nanosleep(&pause, nullptr);
}

canid_t native_id(const CanFrame& frame) {
  canid_t id = frame.id;
  if (frame.extended) id |= CAN_EFF_FLAG;
  if (frame.remote) id |= CAN_RTR_FLAG;
  if (frame.error) id |= CAN_ERR_FLAG;
  return id;
}

void from_native(canid_t id, const std::uint8_t* data, std::uint8_t length, CanFrame& frame) {
  frame.error = (id & CAN_ERR_FLAG) != 0;
  frame.extended = (id & CAN_EFF_FLAG) != 0;
  frame.remote = (id & CAN_RTR_FLAG) != 0;
  frame.id = id & (frame.error ? CAN_ERR_MASK : frame.extended ? CAN_EFF_MASK : CAN_SFF_MASK);
  frame.length = length;
  std::fill(frame.data.begin(), frame.data.end(), std::uint8_t{0});
  std::copy_n(data, length, frame.data.begin());
}

}  // namespace

BusState bus_state_after(BusState current, const CanFrame& error_frame) {
  if (!error_frame.error) return current;
  if ((error_frame.id & CAN_ERR_BUSOFF) != 0) return BusState::BusOff;
  if ((error_frame.id & CAN_ERR_RESTARTED) != 0) return BusState::ErrorActive;
  if ((error_frame.id & CAN_ERR_CRTL) != 0 && error_frame.length > 1) {
    const std::uint8_t crtl = error_frame.data[1];
    if ((crtl & (CAN_ERR_CRTL_RX_PASSIVE | CAN_ERR_CRTL_TX_PASSIVE)) != 0) {
      return BusState::ErrorPassive;
    }
    if ((crtl & (CAN_ERR_CRTL_RX_WARNING | CAN_ERR_CRTL_TX_WARNING)) != 0) return BusState::Warning;
    if ((crtl & CAN_ERR_CRTL_ACTIVE) != 0) return BusState::ErrorActive;
  }
  return current;
}

SocketCanBus::SocketCanBus(SocketCanBus&& other) noexcept
    : fd_(std::exchange(other.fd_, -1)),
      interface_index_(other.interface_index_),
      options_(other.options_),
      state_(other.state_),
      counters_(other.counters_),
      last_errno_(other.last_errno_) {}

SocketCanBus& SocketCanBus::operator=(SocketCanBus&& other) noexcept {
  if (this != &other) {
    close();
    fd_ = std::exchange(other.fd_, -1);
    interface_index_ = other.interface_index_;
    options_ = other.options_;
    state_ = other.state_;
    counters_ = other.counters_;
    last_errno_ = other.last_errno_;
  }
  return *this;
}

SocketCanBus::~SocketCanBus() {
  close();
}

void SocketCanBus::close() {
  if (fd_ >= 0) ::close(fd_);
  fd_ = -1;
}

Status SocketCanBus::open(const char* interface, const SocketCanOptions& options) {
  close();
  *this = SocketCanBus{};
  const auto fail = [this](int fd) {
    last_errno_ = errno;
    if (fd >= 0) ::close(fd);
    return Status::IoError;
  };
  const unsigned index = if_nametoindex(interface);
  if (index == 0) return fail(-1);
  const int fd = socket(PF_CAN, SOCK_RAW | SOCK_NONBLOCK | SOCK_CLOEXEC, CAN_RAW);
  if (fd < 0) return fail(-1);
  const int on = 1;
  const int fd_frames = options.fd ? 1 : 0;
  const int own = options.receive_own ? 1 : 0;
  const can_err_mask_t errors =
      options.report_errors
          ? (CAN_ERR_TX_TIMEOUT | CAN_ERR_CRTL | CAN_ERR_BUSOFF | CAN_ERR_RESTARTED)
          : 0U;
  if (setsockopt(fd, SOL_CAN_RAW, CAN_RAW_FD_FRAMES, &fd_frames, sizeof fd_frames) != 0 ||
      setsockopt(fd, SOL_CAN_RAW, CAN_RAW_RECV_OWN_MSGS, &own, sizeof own) != 0 ||
      setsockopt(fd, SOL_CAN_RAW, CAN_RAW_ERR_FILTER, &errors, sizeof errors) != 0 ||
      setsockopt(fd, SOL_SOCKET, SO_TIMESTAMPNS, &on, sizeof on) != 0 ||
      setsockopt(fd, SOL_SOCKET, SO_RXQ_OVFL, &on, sizeof on) != 0) {
    return fail(fd);
  }
  sockaddr_can address{};
  address.can_family = AF_CAN;
  address.can_ifindex = static_cast<int>(index);
  if (bind(fd, reinterpret_cast<const sockaddr*>(&address), sizeof address) != 0) return fail(fd);
  fd_ = fd;
  interface_index_ = index;
  options_ = options;
  return Status::Ok;
}

Status SocketCanBus::interface_mtu(int& mtu) {
  if (fd_ < 0) return Status::NotReady;
  ifreq request{};
  if (if_indextoname(interface_index_, request.ifr_name) == nullptr ||
      ioctl(fd_, SIOCGIFMTU, &request) != 0) {
    last_errno_ = errno;
    return Status::IoError;
  }
  mtu = request.ifr_mtu;
  return Status::Ok;
}

Status SocketCanBus::send(const CanFrame& frame) {
  if (fd_ < 0) return Status::NotReady;
  if (!is_well_formed(frame) || frame.error || (frame.fd && !options_.fd)) {
    return Status::InvalidArgument;
  }
  canfd_frame native{};
  native.can_id = native_id(frame);
  native.len = frame.length;
  if (frame.fd && frame.bit_rate_switch) native.flags = CANFD_BRS;
  std::copy_n(frame.data.begin(), frame.length, native.data);
  const std::size_t size = frame.fd ? CANFD_MTU : CAN_MTU;  // can_frame is canfd_frame's prefix
  const auto write_once = [&] {
    const ssize_t written = ::write(fd_, &native, size);
    if (written == static_cast<ssize_t>(size)) return WriteOutcome::Written;
    if (written < 0 && (errno == ENOBUFS || errno == EAGAIN)) return WriteOutcome::Busy;
    last_errno_ = written < 0 ? errno : EIO;
    return WriteOutcome::Failed;
  };
  return transmit_with_retry(write_once, sleep_us, options_.retry, counters_);
}

Status SocketCanBus::receive(CanFrame& frame, std::int64_t timeout_us) {
  if (fd_ < 0) return Status::NotReady;
  canfd_frame native{};
  iovec io{&native, sizeof native};
  alignas(cmsghdr)
      std::array<char, CMSG_SPACE(sizeof(timespec)) + CMSG_SPACE(sizeof(std::uint32_t))>
          control{};
  msghdr message{};
  message.msg_iov = &io;
  message.msg_iovlen = 1;
  message.msg_control = control.data();
  message.msg_controllen = control.size();
  ssize_t got = recvmsg(fd_, &message, MSG_DONTWAIT);
  if (got < 0 && errno == EAGAIN && timeout_us > 0) {
    pollfd waiting{fd_, POLLIN, 0};
    const timespec limit = to_timespec(timeout_us * 1000);
    if (ppoll(&waiting, 1, &limit, nullptr) > 0) {
      message.msg_controllen = control.size();
      got = recvmsg(fd_, &message, MSG_DONTWAIT);
    }
  }
  if (got < 0) {
    if (errno == EAGAIN || errno == EINTR) return Status::Timeout;
    last_errno_ = errno;
    return Status::IoError;
  }
  if (got != CAN_MTU && got != CANFD_MTU) return Status::Malformed;
  const bool fd = got == CANFD_MTU;
  const std::uint8_t length = std::min<std::uint8_t>(native.len, fd ? 64 : 8);
  from_native(native.can_id, native.data, length, frame);
  frame.fd = fd;
  frame.bit_rate_switch = fd && (native.flags & CANFD_BRS) != 0;
  frame.timestamp_ns = 0;
  for (cmsghdr* c = CMSG_FIRSTHDR(&message); c != nullptr; c = CMSG_NXTHDR(&message, c)) {
    if (c->cmsg_level != SOL_SOCKET) continue;
    if (c->cmsg_type == SCM_TIMESTAMPNS) {
      timespec stamp{};
      std::memcpy(&stamp, CMSG_DATA(c), sizeof stamp);
      frame.timestamp_ns = std::int64_t{stamp.tv_sec} * 1'000'000'000 + stamp.tv_nsec;
    } else if (c->cmsg_type == SO_RXQ_OVFL) {
      std::uint32_t dropped = 0;
      std::memcpy(&dropped, CMSG_DATA(c), sizeof dropped);
      counters_.rx_overflow = dropped;
    }
  }
  ++counters_.received;
  if (frame.error) {
    ++counters_.error_frames;
    state_ = bus_state_after(state_, frame);
  }
  return Status::Ok;
}

Status SocketCanBus::set_filters(std::span<const CanFilter> filters) {
  if (fd_ < 0) return Status::NotReady;
  if (filters.size() > kMaxFilters) return Status::InvalidArgument;
  std::array<can_filter, kMaxFilters> native{};
  for (std::size_t i = 0; i < filters.size(); ++i) {
    const CanFilter& f = filters[i];
    // The EFF flag in both id and mask keeps standard and extended filters apart.
    native[i].can_id = f.id | (f.extended ? CAN_EFF_FLAG : 0U);
    native[i].can_mask = f.mask | CAN_EFF_FLAG | CAN_RTR_FLAG;
  }
  // No filters at all: the kernel's default, everything.
  can_filter all{0, 0};
  const void* table = filters.empty() ? static_cast<const void*>(&all) : native.data();
  const auto bytes =
      static_cast<socklen_t>(sizeof(can_filter) * std::max<std::size_t>(filters.size(), 1));
  if (setsockopt(fd_, SOL_CAN_RAW, CAN_RAW_FILTER, table, bytes) != 0) {
    last_errno_ = errno;
    return Status::IoError;
  }
  return Status::Ok;
}

bool open_or_report(SocketCanBus& bus, const char* interface, bool fd) {
  SocketCanOptions options;
  options.fd = fd;
  if (is_ok(bus.open(interface, options))) return true;
  std::fprintf(stderr, "error: cannot open CAN interface %s%s: %s\n", interface,
               fd ? " for CAN FD" : "", std::strerror(bus.last_errno()));
  return false;
}

}  // namespace birp::drivers
