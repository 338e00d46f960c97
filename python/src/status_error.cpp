#include "status_error.hpp"

#include <offline/model_file.hpp>

#include "bindings.hpp"

namespace birp::python {

namespace py = pybind11;

void check(Status s, const std::string& what) {
  if (!is_ok(s)) throw StatusError(s, what + ": " + to_string(s));
}

namespace {

py::exception<StatusError>* error_type = nullptr;

void raise(const StatusError& e) {
  py::object instance = py::handle(error_type->ptr())(e.what());
  instance.attr("status") = py::cast(e.status);
  instance.attr("field") = e.field;
  instance.attr("offset") = e.offset;
  PyErr_SetObject(error_type->ptr(), instance.ptr());
}

}  // namespace

void bind_errors(py::module_& m) {
  py::enum_<Status>(m, "Status", "The library's status codes (libbirp status.hpp).")
      .value("Ok", Status::Ok)
      .value("NonFinite", Status::NonFinite)
      .value("NotPositiveDefinite", Status::NotPositiveDefinite)
      .value("InvalidArgument", Status::InvalidArgument)
      .value("CapacityExceeded", Status::CapacityExceeded)
      .value("Unreachable", Status::Unreachable)
      .value("BadMagic", Status::BadMagic)
      .value("UnsupportedVersion", Status::UnsupportedVersion)
      .value("WrongByteOrder", Status::WrongByteOrder)
      .value("SizeMismatch", Status::SizeMismatch)
      .value("BadChecksum", Status::BadChecksum)
      .value("DimensionMismatch", Status::DimensionMismatch);
  static py::exception<StatusError> error(m, "Error", PyExc_RuntimeError);
  error_type = &error;
  error.doc() =
      "A birp library call failed: .status is the library's birp.Status (e.g. BadChecksum,\n"
      "NotPositiveDefinite); for a refused model blob .field and .offset say where.";
  py::register_exception_translator([](std::exception_ptr p) {
    try {
      if (p) std::rethrow_exception(p);
    } catch (const StatusError& e) {
      raise(e);
    } catch (const offline::InvalidBlob& e) {
      raise(StatusError(e.report, e.what()));
    }
  });
}

}  // namespace birp::python
