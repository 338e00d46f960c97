#pragma once

#include <offline/task.hpp>
#include <pybind11/pybind11.h>

namespace birp::python {

// A task given from Python: a task-file dict (what json.load gives for a .task.json) or a task
// file's path, read by the task-file reader either way (ValueError naming the field).
[[nodiscard]] offline::Task task_from(const pybind11::object& task);

}  // namespace birp::python
