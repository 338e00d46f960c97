#pragma once

#include <pybind11/pybind11.h>

// The parts of the module `birp`, one per source file (python/README.md lists what each holds).
namespace birp::python {

void bind_errors(pybind11::module_& m);
void bind_demonstrations(pybind11::module_& m);
void bind_model(pybind11::module_& m);
void bind_generation(pybind11::module_& m);
void bind_kinematics(pybind11::module_& m);
void bind_controller(pybind11::module_& m);

}  // namespace birp::python
