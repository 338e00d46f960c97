#pragma once

#include <cstddef>
#include <cstdint>

// The stack's high-water mark: everything between the end of .bss and the stack pointer is
// painted with a pattern before the work, and afterwards the lowest overwritten word tells how
// deep the stack went (mps2.ld puts the stack at the top of RAM, growing down towards .bss). A
// run that overwrote the whole gap may have overflowed into .bss: stack_overflowed().

extern "C" {
extern std::uint32_t birp_data_start;  // mps2.ld
extern std::uint32_t birp_bss_end;
extern std::uint32_t birp_stack_top;
}

namespace birp::mcu {

inline constexpr std::uint32_t kStackPaint = 0xC5C5C5C5U;

// Below the caller's frame, with a margin for this function's own.
inline void paint_stack() {
  std::uintptr_t sp = 0;
  asm volatile("mov %0, sp" : "=r"(sp));
  for (auto* p = static_cast<volatile std::uint32_t*>(&birp_bss_end);
       reinterpret_cast<std::uintptr_t>(p) + 64U < sp; ++p) {
    *p = kStackPaint;
  }
}

[[nodiscard]] inline std::size_t stack_capacity() {
  return reinterpret_cast<std::uintptr_t>(&birp_stack_top) -
         reinterpret_cast<std::uintptr_t>(&birp_bss_end);
}

// Bytes between the top of RAM and the deepest word the stack wrote since paint_stack().
[[nodiscard]] inline std::size_t stack_used() {
  const auto* p = static_cast<const volatile std::uint32_t*>(&birp_bss_end);
  const auto* top = static_cast<const volatile std::uint32_t*>(&birp_stack_top);
  while (p < top && *p == kStackPaint)
    ++p;
  return reinterpret_cast<std::uintptr_t>(top) - reinterpret_cast<std::uintptr_t>(p);
}

[[nodiscard]] inline bool stack_overflowed() {
  return stack_used() >= stack_capacity();
}

// .data and .bss: the static RAM, besides the stack.
[[nodiscard]] inline std::size_t static_ram() {
  return reinterpret_cast<std::uintptr_t>(&birp_bss_end) -
         reinterpret_cast<std::uintptr_t>(&birp_data_start);
}

}  // namespace birp::mcu
