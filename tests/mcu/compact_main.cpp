// The compact image: the runtime's CompactCuriController (float, K = 3 components, P = 3
// frames, N = 50 horizon steps of capacity, 7 joints), run as controller_run.hpp says, in an image
// linked for 64 kB of flash and 128 kB of RAM (CMakeLists.txt: the link fails if it does not
// fit). It reports the stack it needed and fails if the stack reached .bss.

#include "controller_run.hpp"
#include "stack_usage.hpp"

int main() {
  using namespace birp;
  mcu::paint_stack();
  const int status =
      mcu::run_all<float, runtime::kCompactComponents, runtime::kCompactFrames,
                   runtime::kCompactHorizon>("Compact configuration", mcu::kDefaultRuns);
  mcu::print("  RAM: ");
  mcu::print_count(mcu::static_ram());
  mcu::print(" bytes of data and bss, stack high-water mark ");
  mcu::print_count(mcu::stack_used());
  mcu::print(" bytes of the ");
  mcu::print_count(mcu::stack_capacity());
  mcu::print(" left\n");
  if (mcu::stack_overflowed()) {
    mcu::print("  the stack reached .bss  <-- FAILED\n");
    return 1;
  }
  return status;
}
