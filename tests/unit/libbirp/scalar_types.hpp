#pragma once

#include <limits>

#include <gtest/gtest.h>

namespace birp::testing {

using Scalars = ::testing::Types<float, double>;

// A tolerance a small multiple of the scalar's precision: `ulps` machine epsilons times `scale`.
template <typename S>
[[nodiscard]] double eps_tolerance(double ulps, double scale = 1.0) {
  return ulps * static_cast<double>(std::numeric_limits<S>::epsilon()) * scale;
}

}  // namespace birp::testing
