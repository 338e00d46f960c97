// Everything the footprint image holds except libbirp (startup, semihosting, console, counter):
// the footprint's size minus this one's is libbirp's.

#include "console.hpp"
#include "instruction_counter.hpp"

int main() {
  const birp::mcu::InstructionCounter counter;
  birp::mcu::print("baseline image: ");
  birp::mcu::print_count(counter.qemu_instructions());
  birp::mcu::print(" instructions\n");
  return 0;
}
