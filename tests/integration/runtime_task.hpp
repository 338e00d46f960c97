#pragma once

#include <offline/task.hpp>

#include <birp/task_parameters.hpp>

namespace birp::integration {

// The runtime's view of an offline task: the same fixed frames, in the robot's capacity.
[[nodiscard]] inline TaskParameters<double, 3> runtime_task(const offline::OfflineTask<3>& task) {
  TaskParameters<double, 3> out;
  out.start = task.start;
  out.end = task.end;
  out.object_count = task.object_count;
  for (std::size_t i = 0; i < task.object_count; ++i)
    out.objects[i] = task.objects[i];
  return out;
}

}  // namespace birp::integration
