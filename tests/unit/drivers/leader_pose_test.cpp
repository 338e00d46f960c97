#include <bit>
#include <cmath>
#include <drivers/leader_pose.hpp>
#include <limits>

#include <gtest/gtest.h>

namespace birp::drivers {
namespace {

LeaderPoseMessage sample_message() {
  LeaderPoseMessage m;
  m.pose.position = {0.4123, -1.25, 2.0001};
  const double s = std::sin(0.35);
  m.pose.orientation = {s * 0.6, s * 0.0, s * -0.8, std::cos(0.35)};
  m.sequence = 0x1234'5678;
  m.timestamp_us = 0x0001'2345'6789'ABCDULL;
  return m;
}

TEST(LeaderPose, ClassicFramesCarryTheDocumentedLayout) {
  std::array<CanFrame, 3> frames{};
  ASSERT_EQ(encode_leader_pose(sample_message(), 0x680, frames), Status::Ok);
  for (std::uint8_t part = 0; part < 3; ++part) {
    EXPECT_EQ(frames[part].id, 0x680U + part);
    EXPECT_EQ(frames[part].length, 8);
    EXPECT_FALSE(frames[part].fd);
    EXPECT_EQ(frames[part].data[0], 0x10 | part);  // version 1, part
    EXPECT_EQ(frames[part].data[1], 0x78);         // the sequence's low byte
  }
  // x = 0.4123 m = 4123 tenths of a millimetre, little-endian int16.
  EXPECT_EQ(frames[0].data[2], 4123 & 0xFF);
  EXPECT_EQ(frames[0].data[3], 4123 >> 8);
  // The timestamp's low 48 bits.
  EXPECT_EQ(frames[2].data[2], 0xCD);
  EXPECT_EQ(frames[2].data[7], 0x23);
}

TEST(LeaderPose, ClassicRoundTripWithinTheQuantisation) {
  const LeaderPoseMessage m = sample_message();
  std::array<CanFrame, 3> frames{};
  ASSERT_EQ(encode_leader_pose(m, 0x680, frames), Status::Ok);
  std::array<LeaderPoseFragment, 3> parts{};
  for (std::size_t i = 0; i < 3; ++i) {
    ASSERT_EQ(decode_leader_fragment(frames[i], 0x680, parts[i]), Status::Ok);
    EXPECT_EQ(parts[i].part, static_cast<LeaderPosePart>(i));
    EXPECT_EQ(parts[i].sequence, 0x78);
  }
  for (std::size_t i = 0; i < 3; ++i)
    EXPECT_NEAR(parts[0].position[i], m.pose.position[i], 0.5e-4);
  for (std::size_t i = 0; i < 4; ++i) {
    EXPECT_NEAR(parts[1].orientation[i], m.pose.orientation[i], 1e-4) << i;
  }
  EXPECT_EQ(parts[2].timestamp_us, m.timestamp_us & 0xFFFF'FFFF'FFFFULL);
}

TEST(LeaderPose, TheQuaternionIsSentWithANonNegativeW) {
  LeaderPoseMessage m = sample_message();
  for (double& q : m.pose.orientation)
    q = -q;  // the same rotation
  std::array<CanFrame, 3> frames{};
  ASSERT_EQ(encode_leader_pose(m, 0x680, frames), Status::Ok);
  LeaderPoseFragment part;
  ASSERT_EQ(decode_leader_fragment(frames[1], 0x680, part), Status::Ok);
  EXPECT_NEAR(part.orientation[3], std::cos(0.35), 1e-4);
  EXPECT_NEAR(part.orientation[0], std::sin(0.35) * 0.6, 1e-4);
}

TEST(LeaderPose, FdRoundTripKeepsFullSequenceAndSinglePrecision) {
  const LeaderPoseMessage m = sample_message();
  CanFrame frame;
  ASSERT_EQ(encode_leader_pose(m, 0x680, frame), Status::Ok);
  EXPECT_EQ(frame.id, 0x683U);
  EXPECT_TRUE(frame.fd);
  EXPECT_EQ(frame.length, 48);
  EXPECT_EQ(frame.data[0], 0x1F);
  LeaderPoseMessage decoded;
  ASSERT_EQ(decode_leader_pose_fd(frame, 0x680, decoded), Status::Ok);
  EXPECT_EQ(decoded.sequence, m.sequence);
  EXPECT_EQ(decoded.timestamp_us, m.timestamp_us);
  for (std::size_t i = 0; i < 3; ++i)
    EXPECT_NEAR(decoded.pose.position[i], m.pose.position[i], 1e-6);
  for (std::size_t i = 0; i < 4; ++i) {
    EXPECT_NEAR(decoded.pose.orientation[i], m.pose.orientation[i], 1e-6);
  }
}

TEST(LeaderPose, EncoderRefusesWhatItCannotSend) {
  std::array<CanFrame, 3> frames{};
  frames[0].id = 0x123;
  LeaderPoseMessage m = sample_message();
  m.pose.position[1] = 3.5;  // beyond the classic range
  EXPECT_EQ(encode_leader_pose(m, 0x680, frames), Status::InvalidArgument);
  EXPECT_EQ(frames[0].id, 0x123U);  // nothing written
  CanFrame fd;
  EXPECT_EQ(encode_leader_pose(m, 0x680, fd), Status::Ok);  // FD carries floats
  m = sample_message();
  m.pose.orientation = {0.0, 0.0, 0.0, 1.1};
  EXPECT_EQ(encode_leader_pose(m, 0x680, frames), Status::InvalidArgument);
  m = sample_message();
  m.pose.position[0] = std::numeric_limits<double>::infinity();
  EXPECT_EQ(encode_leader_pose(m, 0x680, fd), Status::InvalidArgument);
  EXPECT_EQ(encode_leader_pose(sample_message(), 0x7FE, frames), Status::InvalidArgument);
}

// The classic orientation part: |v|^2 up to 1 + 3/32767 is accepted (quantisation) and comes
// out a unit quaternion; the next representable vector beyond is refused. In counts of 1/32767:
// 32767^2 + 313^2 is 332 under 32767 * (32767 + 3), 32767^2 + 314^2 is 295 over it.
TEST(LeaderPose, TheClassicVectorPartMayExceedUnitLengthByTheQuantisationOnly) {
  std::array<CanFrame, 3> frames{};
  ASSERT_EQ(encode_leader_pose(sample_message(), 0x680, frames), Status::Ok);
  const auto orientation_frame = [&](std::int16_t qx, std::int16_t qy) {
    CanFrame frame = frames[1];
    const std::array<std::int16_t, 3> v{qx, qy, 0};
    for (std::size_t i = 0; i < 3; ++i) {
      frame.data[2 + 2 * i] = static_cast<std::uint8_t>(static_cast<std::uint16_t>(v[i]) & 0xFF);
      frame.data[3 + 2 * i] = static_cast<std::uint8_t>(static_cast<std::uint16_t>(v[i]) >> 8);
    }
    return frame;
  };
  LeaderPoseFragment part;
  ASSERT_EQ(decode_leader_fragment(orientation_frame(32767, 313), 0x680, part), Status::Ok);
  double norm = 0.0;
  for (double q : part.orientation)
    norm += q * q;
  EXPECT_NEAR(norm, 1.0, 1e-15);
  EXPECT_EQ(part.orientation[3], 0.0);
  EXPECT_EQ(decode_leader_fragment(orientation_frame(32767, 314), 0x680, part), Status::Malformed);
  EXPECT_EQ(decode_leader_fragment(orientation_frame(-32767, -313), 0x680, part), Status::Ok);
}

// The FD frame's quaternion: a norm within 1e-3 of 1 is accepted (and normalised), beyond is
// refused (docs/leader-pose-protocol.md). 1e-4 from the edge on each side, far above float
// rounding (6e-8).
TEST(LeaderPose, TheFdQuaternionNormToleranceIsOneThousandth) {
  CanFrame fd;
  ASSERT_EQ(encode_leader_pose(sample_message(), 0x680, fd), Status::Ok);
  const auto with_w = [&](float w) {
    CanFrame frame = fd;
    for (std::size_t i = 0; i < 4; ++i) {
      const std::uint32_t bits = std::bit_cast<std::uint32_t>(i == 3 ? w : 0.0F);
      for (std::size_t b = 0; b < 4; ++b)
        frame.data[28 + 4 * i + b] = static_cast<std::uint8_t>((bits >> (8 * b)) & 0xFF);
    }
    return frame;
  };
  LeaderPoseMessage message;
  ASSERT_EQ(decode_leader_pose_fd(with_w(1.0009F), 0x680, message), Status::Ok);
  EXPECT_NEAR(message.pose.orientation[3], 1.0, 1e-15);
  EXPECT_EQ(decode_leader_pose_fd(with_w(0.9991F), 0x680, message), Status::Ok);
  EXPECT_EQ(decode_leader_pose_fd(with_w(1.0011F), 0x680, message), Status::Malformed);
  EXPECT_EQ(decode_leader_pose_fd(with_w(0.9989F), 0x680, message), Status::Malformed);
}

TEST(LeaderPose, DecoderRejectsMalformedFrames) {
  std::array<CanFrame, 3> frames{};
  ASSERT_EQ(encode_leader_pose(sample_message(), 0x680, frames), Status::Ok);
  LeaderPoseFragment part;
  CanFrame bad = frames[0];
  bad.length = 7;
  EXPECT_EQ(decode_leader_fragment(bad, 0x680, part), Status::Malformed);
  bad = frames[0];
  bad.data[0] = 0x20;  // version 2
  EXPECT_EQ(decode_leader_fragment(bad, 0x680, part), Status::Malformed);
  bad = frames[0];
  bad.data[0] = 0x11;  // says orientation on the position identifier
  EXPECT_EQ(decode_leader_fragment(bad, 0x680, part), Status::Malformed);
  bad = frames[1];
  for (std::size_t i = 2; i < 8; ++i)
    bad.data[i] = 0x7F;  // |v| > 1: no rotation
  EXPECT_EQ(decode_leader_fragment(bad, 0x680, part), Status::Malformed);
  bad = frames[0];
  bad.id = 0x690;
  EXPECT_EQ(decode_leader_fragment(bad, 0x680, part), Status::Ignored);

  CanFrame fd;
  ASSERT_EQ(encode_leader_pose(sample_message(), 0x680, fd), Status::Ok);
  LeaderPoseMessage message;
  bad = fd;
  bad.length = 32;
  EXPECT_EQ(decode_leader_pose_fd(bad, 0x680, message), Status::Malformed);
  bad = fd;
  bad.fd = false;
  EXPECT_EQ(decode_leader_pose_fd(bad, 0x680, message), Status::Malformed);
  bad = fd;
  bad.data[45] = 1;  // reserved
  EXPECT_EQ(decode_leader_pose_fd(bad, 0x680, message), Status::Malformed);
  bad = fd;
  bad.data[19] = 0x7F;  // x becomes NaN
  bad.data[18] = 0xC0;
  EXPECT_EQ(decode_leader_pose_fd(bad, 0x680, message), Status::Malformed);
  bad = fd;
  bad.data[31] = 0x40;  // qx = 2-ish: not a unit quaternion
  EXPECT_EQ(decode_leader_pose_fd(bad, 0x680, message), Status::Malformed);
}

}  // namespace
}  // namespace birp::drivers
