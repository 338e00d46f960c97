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
    case Status::BadMagic:
      return "not a birp model blob (bad magic)";
    case Status::UnsupportedVersion:
      return "unsupported model format version";
    case Status::WrongByteOrder:
      return "model written with another byte order";
    case Status::SizeMismatch:
      return "model size does not match its contents (truncated?)";
    case Status::BadChecksum:
      return "model checksum mismatch (corrupt)";
    case Status::DimensionMismatch:
      return "model dimension does not match this build";
    case Status::NotConverged:
      return "iteration did not converge";
  }
  return "unknown status";
}

}  // namespace birp
