#pragma once

#include <type_traits>

namespace birp::drivers {

// A value for a field of an OS structure or a size whose integer type depends on the target
// (time_t, long: 64 bits like int64_t on LP64, where a cast would be useless, 32 bits on ILP32).
// The caller knows the value fits (a period, the seconds of a monotonic clock).
template <typename To, typename From>
[[nodiscard]] constexpr To to_system_integer(From v) {
  if constexpr (std::is_same_v<To, From>) {
    return v;
  } else {
    return static_cast<To>(v);
  }
}

}  // namespace birp::drivers
