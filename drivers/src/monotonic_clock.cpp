#include <cerrno>
#include <ctime>
#include <drivers/monotonic_clock.hpp>
#include <drivers/system_integer.hpp>

namespace birp::drivers {

std::int64_t monotonic_now_ns() {
  timespec now{};
  clock_gettime(CLOCK_MONOTONIC, &now);
  return std::int64_t{now.tv_sec} * 1'000'000'000 + now.tv_nsec;
}

timespec to_timespec(std::int64_t ns) {
  timespec t{};
  t.tv_sec = to_system_integer<decltype(t.tv_sec)>(ns / 1'000'000'000);
  t.tv_nsec = to_system_integer<decltype(t.tv_nsec)>(ns % 1'000'000'000);
  return t;
}

void sleep_until_ns(std::int64_t deadline_ns) {
  const timespec deadline = to_timespec(deadline_ns);
  while (clock_nanosleep(CLOCK_MONOTONIC, TIMER_ABSTIME, &deadline, nullptr) == EINTR) {
  }
}

}  // namespace birp::drivers
