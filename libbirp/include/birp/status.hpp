#pragma once

#include <cstdint>

namespace birp {

// Every fallible libbirp call returns one of these by value (no exceptions below the CLI).
enum class Status : std::uint8_t {
  Ok = 0,
  NonFinite,            // an input (or a result that would be returned) is NaN or infinite
  NotPositiveDefinite,  // a matrix that must be symmetric positive (semi)definite is not
  InvalidArgument,      // a size, time step, weight or index outside its documented range
  CapacityExceeded,     // more items than the fixed capacity of the instantiation
  Unreachable,          // inverse kinematics stopped short of the target (closest pose returned)
  // Model blob validation (docs/model-blob.md):
  BadMagic,            // not a birp model blob
  UnsupportedVersion,  // a format major version this reader does not know
  WrongByteOrder,      // written with another byte order
  SizeMismatch,        // truncated, padded, or sizes inconsistent with the declared counts
  BadChecksum,         // the CRC-32 does not match the content
  DimensionMismatch,   // a model for another position dimension than this build's
  NotConverged,        // an iteration on the manifold hit its bound before its tolerance
};

[[nodiscard]] constexpr bool is_ok(Status status) {
  return status == Status::Ok;
}

// A stable, human-readable name for logs and CLI messages.
[[nodiscard]] const char* to_string(Status status);

}  // namespace birp
