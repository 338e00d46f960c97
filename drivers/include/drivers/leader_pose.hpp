#pragma once

#include <array>
#include <cstdint>
#include <drivers/can_frame.hpp>
#include <drivers/status.hpp>

namespace birp::drivers {

// The leader-pose CAN message set, version 1 (docs/leader-pose-protocol.md): one pose of the
// leading hand per sample, as three classic frames (identifiers base + 0, 1, 2) or one 48-byte
// CAN FD frame (base + 3).
inline constexpr std::uint8_t kLeaderPoseVersion = 1;
inline constexpr std::uint32_t kLeaderPoseDefaultBaseId = 0x680;
inline constexpr std::uint8_t kLeaderPoseFdLength = 48;
inline constexpr double kLeaderPositionRange = 3.2767;  // m, the classic encoding's reach
// How far over 1 a classic frame's |(qx, qy, qz)|^2 may be (quantisation), in the protocol.
inline constexpr double kLeaderClassicVectorSlack = 3.0 / 32767.0;

enum class LeaderPoseFormat : std::uint8_t { Classic, Fd };

struct LeaderPose {
  std::array<double, 3> position{};                       // m
  std::array<double, 4> orientation{0.0, 0.0, 0.0, 1.0};  // unit quaternion x, y, z, w
};

struct LeaderPoseMessage {
  LeaderPose pose;
  std::uint32_t sequence = 0;      // +1 per sample; classic frames carry its low 8 bits
  std::uint64_t timestamp_us = 0;  // sender's clock; classic frames carry the low 48 bits
};

// Which part of a classic pose a frame is.
enum class LeaderPosePart : std::uint8_t { Position = 0, Orientation = 1, Timestamp = 2 };

// InvalidArgument (nothing written) for non-finite values, a quaternion whose norm is off by
// more than 1e-3, a position out of the classic range, or a base identifier whose frames would
// leave the 11-bit range. The quaternion is normalised and sent with w >= 0 (q and -q are the
// same rotation).
[[nodiscard]] Status encode_leader_pose(const LeaderPoseMessage& message, std::uint32_t base_id,
                                        std::array<CanFrame, 3>& classic);
[[nodiscard]] Status encode_leader_pose(const LeaderPoseMessage& message, std::uint32_t base_id,
                                        CanFrame& fd);

// One decoded classic frame: which part, the 8-bit sequence, and what it carried.
struct LeaderPoseFragment {
  LeaderPosePart part = LeaderPosePart::Position;
  std::uint8_t sequence = 0;
  std::array<double, 3> position{};
  std::array<double, 4> orientation{};
  std::uint64_t timestamp_us = 0;
};

// Ignored when the identifier is not one of the set's; Malformed for wrong length, frame kind,
// version, part, reserved bits, non-finite or non-unit values.
[[nodiscard]] Status decode_leader_fragment(const CanFrame& frame, std::uint32_t base_id,
                                            LeaderPoseFragment& fragment);
[[nodiscard]] Status decode_leader_pose_fd(const CanFrame& frame, std::uint32_t base_id,
                                           LeaderPoseMessage& message);

}  // namespace birp::drivers
