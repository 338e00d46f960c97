// Fuzz target: a task file (JSON), read and turned into libbirp's task parameters as
// `birp generate` does for a 2-D and a 3-D model.
#include <offline/task.hpp>
#include <stdexcept>

#include "fuzz_input.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace birp::offline;
  try {
    const Task task = parse_task(birp::testing::as_text(data, size), "fuzz.task.json");
    if (task.dimension == 2) (void)to_task_parameters<2>(task);
    if (task.dimension == 3) (void)to_task_parameters<3>(task);
  } catch (const std::invalid_argument&) {
  }
  return 0;
}
