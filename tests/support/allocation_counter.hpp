#pragma once

#include <cstddef>

namespace birp::testing {

// Heap allocations made by this process so far (malloc family and, through it, operator new).
// Linking allocation_counter.cpp into a test binary replaces the allocator entry points; under
// AddressSanitizer it installs the sanitizer's allocation hook instead.
[[nodiscard]] std::size_t allocation_count();

// Counts the allocations made between its construction and allocations().
class AllocationScope {
 public:
  AllocationScope() : start_(allocation_count()) {}
  [[nodiscard]] std::size_t allocations() const { return allocation_count() - start_; }

 private:
  std::size_t start_;
};

}  // namespace birp::testing
