#include "semihosting.hpp"

#include <cstdint>

namespace birp::mcu {
namespace {

enum class Operation : std::uint32_t { Write0 = 0x04, ExitExtended = 0x20 };
constexpr std::uint32_t kApplicationExit = 0x20026;

void call(Operation operation, const void* argument) {
  asm volatile(
      "mov r0, %0\n"
      "mov r1, %1\n"
      "bkpt 0xAB"
      :
      : "r"(static_cast<std::uint32_t>(operation)), "r"(argument)
      : "r0", "r1", "memory");
}

}  // namespace

void write(const char* text) {
  call(Operation::Write0, text);
}

void exit(int code) {
  const std::uint32_t block[2] = {kApplicationExit, static_cast<std::uint32_t>(code)};
  call(Operation::ExitExtended, block);
  for (;;) {
  }
}

}  // namespace birp::mcu
