#include "bindings.hpp"

PYBIND11_MODULE(birp, m) {
  m.doc() =
      "birp: bimanual coordination by relative parameterization (python/README.md). The same C++\n"
      "as the `birp` tool and the robot's runtime: numpy in, numpy out, the same model blobs.";
  birp::python::bind_errors(m);
  birp::python::bind_demonstrations(m);
  birp::python::bind_model(m);
  birp::python::bind_generation(m);
  birp::python::bind_kinematics(m);
  birp::python::bind_controller(m);
}
