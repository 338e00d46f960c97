#include "task_argument.hpp"

#include <pybind11/stl/filesystem.h>

namespace birp::python {

namespace py = pybind11;

offline::Task task_from(const py::object& task) {
  if (py::isinstance<py::dict>(task)) {
    // numpy arrays and scalars in the dict become lists and numbers (tolist()).
    const py::cpp_function to_list([](const py::object& value) { return value.attr("tolist")(); });
    const std::string text = py::module_::import("json")
                                 .attr("dumps")(task, py::arg("default") = to_list)
                                 .cast<std::string>();
    return offline::parse_task(text, "task");
  }
  return offline::read_task(task.cast<std::filesystem::path>());
}

}  // namespace birp::python
