// Everything the footprint image holds except libbirp and the runtime (startup, semihosting,
// console, counter, the golden blob): the footprint's size minus this one's is theirs.

#include "console.hpp"
#include "golden_model_blob.hpp"
#include "instruction_counter.hpp"

int main() {
  const birp::mcu::InstructionCounter counter;
  // Through a volatile pointer, so that the blob is linked in whole as in the footprint image.
  const std::byte* volatile blob = birp::mcu::kGoldenModelBlob.data();
  birp::mcu::print("baseline image: ");
  birp::mcu::print_count(counter.qemu_instructions());
  birp::mcu::print(" instructions, a blob of ");
  birp::mcu::print_count(birp::mcu::kGoldenModelBlob.size() + (blob[0] == std::byte{0} ? 1 : 0));
  birp::mcu::print(" bytes\n");
  return 0;
}
