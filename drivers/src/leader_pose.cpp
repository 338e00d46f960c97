#include <bit>
#include <cmath>
#include <drivers/byte_order.hpp>
#include <drivers/leader_pose.hpp>

namespace birp::drivers {
namespace {

constexpr double kPositionUnit = 1e-4;  // m per count: 0.1 mm
constexpr double kQuaternionUnit = 1.0 / 32767.0;
constexpr double kNormTolerance = 1e-3;
constexpr std::uint64_t kTimestampMask48 = (std::uint64_t{1} << 48U) - 1U;
constexpr std::uint8_t kFdKind = 0x0F;

std::uint8_t header(std::uint8_t kind) {
  return static_cast<std::uint8_t>((kLeaderPoseVersion << 4U) | kind);
}

bool finite(const LeaderPose& pose) {
  for (double v : pose.position) {
    if (!std::isfinite(v)) return false;
  }
  for (double v : pose.orientation) {
    if (!std::isfinite(v)) return false;
  }
  return true;
}

// Normalised, w >= 0; false when the norm is off by more than the tolerance.
bool canonical_quaternion(const std::array<double, 4>& q, std::array<double, 4>& out) {
  const double norm = std::sqrt(q[0] * q[0] + q[1] * q[1] + q[2] * q[2] + q[3] * q[3]);
  if (!(std::abs(norm - 1.0) <= kNormTolerance)) return false;
  const double sign = q[3] < 0.0 ? -1.0 : 1.0;
  for (std::size_t i = 0; i < 4; ++i)
    out[i] = sign * q[i] / norm;
  return true;
}

std::int16_t quantize(double value, double unit) {
  return static_cast<std::int16_t>(std::lround(value / unit));
}

}  // namespace

Status encode_leader_pose(const LeaderPoseMessage& message, std::uint32_t base_id,
                          std::array<CanFrame, 3>& classic) {
  std::array<double, 4> q{};
  if (base_id + 2 > kStandardIdMask || !finite(message.pose) ||
      !canonical_quaternion(message.pose.orientation, q)) {
    return Status::InvalidArgument;
  }
  for (double v : message.pose.position) {
    if (std::abs(v) > kLeaderPositionRange) return Status::InvalidArgument;
  }
  std::array<CanFrame, 3> frames{};
  for (std::uint8_t part = 0; part < 3; ++part) {
    CanFrame& frame = frames[part];
    frame.id = base_id + part;
    frame.length = 8;
    frame.data[0] = header(part);
    frame.data[1] = static_cast<std::uint8_t>(message.sequence & 0xFFU);
  }
  for (std::size_t i = 0; i < 3; ++i) {
    put_le<std::int16_t>(frames[0].data, 2 + 2 * i,
                         quantize(message.pose.position[i], kPositionUnit));
    put_le<std::int16_t>(frames[1].data, 2 + 2 * i, quantize(q[i], kQuaternionUnit));
  }
  const std::uint64_t stamp = message.timestamp_us & kTimestampMask48;
  put_le<std::uint32_t>(frames[2].data, 2, static_cast<std::uint32_t>(stamp));
  put_le<std::uint16_t>(frames[2].data, 6, static_cast<std::uint16_t>(stamp >> 32U));
  classic = frames;
  return Status::Ok;
}

Status encode_leader_pose(const LeaderPoseMessage& message, std::uint32_t base_id, CanFrame& fd) {
  std::array<double, 4> q{};
  if (base_id + 3 > kStandardIdMask || !finite(message.pose) ||
      !canonical_quaternion(message.pose.orientation, q)) {
    return Status::InvalidArgument;
  }
  CanFrame frame;
  frame.id = base_id + 3;
  frame.fd = true;
  frame.length = kLeaderPoseFdLength;
  frame.data[0] = header(kFdKind);
  put_le<std::uint32_t>(frame.data, 4, message.sequence);
  put_le<std::uint64_t>(frame.data, 8, message.timestamp_us);
  for (std::size_t i = 0; i < 3; ++i) {
    const auto v = static_cast<float>(message.pose.position[i]);
    put_le<std::uint32_t>(frame.data, 16 + 4 * i, std::bit_cast<std::uint32_t>(v));
  }
  for (std::size_t i = 0; i < 4; ++i) {
    const auto v = static_cast<float>(q[i]);
    put_le<std::uint32_t>(frame.data, 28 + 4 * i, std::bit_cast<std::uint32_t>(v));
  }
  fd = frame;
  return Status::Ok;
}

Status decode_leader_fragment(const CanFrame& frame, std::uint32_t base_id,
                              LeaderPoseFragment& fragment) {
  if (frame.extended || frame.id < base_id || frame.id > base_id + 2) return Status::Ignored;
  const auto part = static_cast<std::uint8_t>(frame.id - base_id);
  if (frame.length != 8 || frame.fd || frame.remote || frame.data[0] != header(part)) {
    return Status::Malformed;
  }
  LeaderPoseFragment decoded;
  decoded.part = static_cast<LeaderPosePart>(part);
  decoded.sequence = frame.data[1];
  switch (decoded.part) {
    case LeaderPosePart::Position:
      for (std::size_t i = 0; i < 3; ++i) {
        decoded.position[i] = get_le<std::int16_t>(frame.data, 2 + 2 * i) * kPositionUnit;
      }
      break;
    case LeaderPosePart::Orientation: {
      double squares = 0.0;
      for (std::size_t i = 0; i < 3; ++i) {
        const std::int16_t raw = get_le<std::int16_t>(frame.data, 2 + 2 * i);
        if (raw == -32768) return Status::Malformed;  // never produced by the encoder
        decoded.orientation[i] = raw * kQuaternionUnit;
        squares += decoded.orientation[i] * decoded.orientation[i];
      }
      // Rounding each component by half a unit pushes |v|^2 over 1 by at most about
      // sum |v_i| / 32767 <= sqrt(3) / 32767; the protocol accepts up to 3 / 32767, refuses more
      // (not a rotation). Within it, w = 0 and the vector is scaled back to unit length.
      if (squares > 1.0 + kLeaderClassicVectorSlack) return Status::Malformed;
      if (squares > 1.0) {
        const double scale = 1.0 / std::sqrt(squares);
        for (std::size_t i = 0; i < 3; ++i)
          decoded.orientation[i] *= scale;
      }
      decoded.orientation[3] = squares < 1.0 ? std::sqrt(1.0 - squares) : 0.0;
      break;
    }
    case LeaderPosePart::Timestamp:
      decoded.timestamp_us =
          get_le<std::uint32_t>(frame.data, 2) |
          (static_cast<std::uint64_t>(get_le<std::uint16_t>(frame.data, 6)) << 32U);
      break;
  }
  fragment = decoded;
  return Status::Ok;
}

Status decode_leader_pose_fd(const CanFrame& frame, std::uint32_t base_id,
                             LeaderPoseMessage& message) {
  if (frame.extended || frame.id != base_id + 3) return Status::Ignored;
  if (!frame.fd || frame.length != kLeaderPoseFdLength || frame.data[0] != header(kFdKind) ||
      frame.data[1] != 0 || frame.data[2] != 0 || frame.data[3] != 0 ||
      get_le<std::uint32_t>(frame.data, 44) != 0) {
    return Status::Malformed;
  }
  LeaderPoseMessage decoded;
  decoded.sequence = get_le<std::uint32_t>(frame.data, 4);
  decoded.timestamp_us = get_le<std::uint64_t>(frame.data, 8);
  for (std::size_t i = 0; i < 3; ++i) {
    decoded.pose.position[i] =
        static_cast<double>(std::bit_cast<float>(get_le<std::uint32_t>(frame.data, 16 + 4 * i)));
  }
  std::array<double, 4> q{};
  for (std::size_t i = 0; i < 4; ++i) {
    q[i] = static_cast<double>(std::bit_cast<float>(get_le<std::uint32_t>(frame.data, 28 + 4 * i)));
  }
  decoded.pose.orientation = q;
  if (!finite(decoded.pose) || !canonical_quaternion(q, decoded.pose.orientation)) {
    return Status::Malformed;
  }
  message = decoded;
  return Status::Ok;
}

}  // namespace birp::drivers
