#include <birp/status.hpp>

namespace birp {

const char* to_string(Status status) {
  switch (status) {
    case Status::Ok:
      return "ok";
    case Status::NonFinite:
      return "non-finite value";
    case Status::NotPositiveDefinite:
      return "matrix not positive definite";
    case Status::InvalidArgument:
      return "invalid argument";
    case Status::CapacityExceeded:
      return "fixed capacity exceeded";
    case Status::Unreachable:
      return "target unreachable";
  }
  return "unknown status";
}

}  // namespace birp
