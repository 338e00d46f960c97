#pragma once

#include <pybind11/pybind11.h>
#include <stdexcept>
#include <string>

#include <birp/model_blob_reader.hpp>
#include <birp/status.hpp>

namespace birp::python {

// A library call that returned a failing status, raised in Python as birp.Error with the status's
// name in `.status` (and for a refused blob, `.field` and `.offset`).
struct StatusError : std::runtime_error {
  StatusError(Status failed, const std::string& message)
      : std::runtime_error(message), status(failed) {}
  StatusError(const BlobReport& report, const std::string& message)
      : std::runtime_error(message),
        status(report.status),
        field(report.field),
        offset(report.offset) {}
  Status status;
  std::string field;
  std::size_t offset = 0;
};

// Throws StatusError(s, what + ": " + to_string(s)) unless s is Ok.
void check(Status s, const std::string& what);

// birp.Error and its translation from StatusError.

}  // namespace birp::python
