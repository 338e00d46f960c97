#pragma once

#include <cstdint>

namespace birp::mcu {

// Counts with SysTick from the processor clock. On hardware a tick is a core clock cycle. Under
// QEMU with -icount shift=0 (as the toolchain's emulator command runs) the virtual clock advances
// 1 ns per guest instruction and the MPS2 boards clock SysTick at 25 MHz, so a tick is exactly 40
// instructions: counts are deterministic, with a resolution of 40 instructions. The 24-bit
// counter wraps after 2^24 ticks (671 million instructions); the pieces measured are far shorter.
class InstructionCounter {
 public:
  static constexpr std::uint32_t kQemuInstructionsPerTick = 40;

  InstructionCounter() {
    registers()[1] = kMask;  // SYST_RVR: reload value
    registers()[2] = 0;      // SYST_CVR: any write clears
    registers()[0] = 0x5;    // SYST_CSR: enabled, processor clock, no interrupt
    start_ = now();
  }

  void restart() { start_ = now(); }
  // Ticks since construction or restart(); SysTick counts down.
  [[nodiscard]] std::uint32_t ticks() const { return (start_ - now()) & kMask; }
  [[nodiscard]] std::uint64_t qemu_instructions() const {
    return std::uint64_t{ticks()} * kQemuInstructionsPerTick;
  }

 private:
  static constexpr std::uint32_t kMask = 0x00FFFFFF;
  static volatile std::uint32_t* registers() {
    return reinterpret_cast<volatile std::uint32_t*>(0xE000E010);
  }
  static std::uint32_t now() { return registers()[2]; }

  std::uint32_t start_ = 0;
};

}  // namespace birp::mcu
