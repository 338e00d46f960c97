// The reset path of the test images: a minimal vector table, the C++ run-time set-up that the
// linker script (mps2.ld) prepares for (no newlib crt0: -nostartfiles), main, and main's status
// handed to the host. It lives in
// a static library, so the images link it with -Wl,--undefined=birp_vector_table (without a
// reference nothing pulls it out of the archive; KEEP in mps2.ld stops --gc-sections).

#include <array>
#include <cstdint>
#include <cstring>

#include "semihosting.hpp"

extern "C" {
extern std::uint32_t birp_stack_top;
extern std::uint32_t birp_data_start;
extern std::uint32_t birp_data_end;
extern const std::uint32_t birp_data_load;
extern std::uint32_t birp_bss_start;
extern std::uint32_t birp_bss_end;
extern void (*const birp_init_array_start[])();
extern void (*const birp_init_array_end[])();
[[noreturn]] void birp_reset();
[[noreturn]] void birp_unexpected_exception();
}

namespace {

using Handler = void (*)();

// Initial stack pointer, then the 15 system exceptions from Reset to SysTick.
struct VectorTable {
  const void* initial_stack;
  std::array<Handler, 15> handlers;
};

// Full access to coprocessors 10 and 11 (the FPU) in CPACR; until then every floating-point
// instruction traps. Done in assembly, before any compiled code may use an FPU register.
inline void enable_fpu() {
  asm volatile(
      "ldr r0, =0xE000ED88\n"
      "ldr r1, [r0]\n"
      "orr r1, r1, #(0xF << 20)\n"
      "str r1, [r0]\n"
      "dsb\n"
      "isb"
      :
      :
      : "r0", "r1", "memory");
}

}  // namespace

extern "C" __attribute__((section(".vectors"), used)) const VectorTable birp_vector_table{
    &birp_stack_top,
    {birp_reset, birp_unexpected_exception, birp_unexpected_exception, birp_unexpected_exception,
     birp_unexpected_exception, birp_unexpected_exception, nullptr, nullptr, nullptr, nullptr,
     birp_unexpected_exception, birp_unexpected_exception, nullptr, birp_unexpected_exception,
     birp_unexpected_exception}};

extern "C" void birp_reset() {
  enable_fpu();
  const auto data_bytes = static_cast<std::size_t>(&birp_data_end - &birp_data_start) * 4U;
  std::memcpy(&birp_data_start, &birp_data_load, data_bytes);
  const auto bss_bytes = static_cast<std::size_t>(&birp_bss_end - &birp_bss_start) * 4U;
  std::memset(&birp_bss_start, 0, bss_bytes);
  for (auto* init = birp_init_array_start; init != birp_init_array_end; ++init)
    (*init)();
  // C++ code may not call main; the C runtime does, and this is the C runtime.
  int status = 0;
  asm volatile(
      "bl main\n"
      "mov %0, r0"
      : "=r"(status)
      :
      : "r0", "r1", "r2", "r3", "r12", "lr", "cc", "memory");
  birp::mcu::exit(status);
}

// Static objects with destructors register them here (the compiler's call, normally answered by
// crtbegin.o and newlib). The images never return from main, so destructors never run.
extern "C" {
void* __dso_handle = nullptr;
int __cxa_atexit(void (*)(void*), void*, void*) {
  return 0;
}
}

// A fault or a stray interrupt ends the run loudly instead of hanging until the test's timeout.
extern "C" void birp_unexpected_exception() {
  birp::mcu::write("unexpected exception (fault): the image stopped\n");
  birp::mcu::exit(125);
}
