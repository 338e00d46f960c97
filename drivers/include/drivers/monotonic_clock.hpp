#pragma once

#include <cstdint>
#include <ctime>

namespace birp::drivers {

// CLOCK_MONOTONIC in nanoseconds: the time base the master, the receiver and the tools share.
[[nodiscard]] std::int64_t monotonic_now_ns();
// Sleeps until the absolute monotonic time (for paced loops in tools and tests).
void sleep_until_ns(std::int64_t deadline_ns);
// A duration or a CLOCK_MONOTONIC time in nanoseconds as the kernel's timespec.
[[nodiscard]] timespec to_timespec(std::int64_t ns);

}  // namespace birp::drivers
