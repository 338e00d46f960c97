#include <drivers/leader_pose_receiver.hpp>

#include <gtest/gtest.h>

#include "../../support/allocation_counter.hpp"

namespace birp::drivers {
namespace {

constexpr std::int64_t kMs = 1'000'000;

LeaderPoseMessage pose(std::uint32_t sequence) {
  LeaderPoseMessage m;
  m.pose.position = {0.001 * sequence, 0.2, 0.3};
  m.sequence = sequence;
  m.timestamp_us = 10'000ULL * sequence;
  return m;
}

void send_classic(LeaderPoseReceiver& receiver, std::uint32_t sequence, std::int64_t now) {
  std::array<CanFrame, 3> frames{};
  ASSERT_EQ(encode_leader_pose(pose(sequence), kLeaderPoseDefaultBaseId, frames), Status::Ok);
  for (const CanFrame& f : frames)
    ASSERT_EQ(receiver.accept(f, now), Status::Ok);
}

void send_fd(LeaderPoseReceiver& receiver, std::uint32_t sequence, std::int64_t now) {
  CanFrame frame;
  ASSERT_EQ(encode_leader_pose(pose(sequence), kLeaderPoseDefaultBaseId, frame), Status::Ok);
  ASSERT_EQ(receiver.accept(frame, now), Status::Ok);
}

TEST(LeaderPoseReceiver, AssemblesClassicPosesAndKeepsTheLatestTwo) {
  LeaderPoseReceiver receiver;
  EXPECT_EQ(receiver.state(0), LeaderStreamState::NoData);
  send_classic(receiver, 1, 10 * kMs);
  send_classic(receiver, 2, 20 * kMs);
  EXPECT_EQ(receiver.counters().poses, 2U);
  EXPECT_EQ(receiver.latest().sequence, 2U);
  EXPECT_EQ(receiver.previous().sequence, 1U);
  EXPECT_NEAR(receiver.latest().pose.position[0], 0.002, 1e-4);
  EXPECT_EQ(receiver.latest().timestamp_us, 20'000U);
  EXPECT_EQ(receiver.latest().arrival_ns, 20 * kMs);
  EXPECT_EQ(receiver.counters().gaps, 0U);
}

TEST(LeaderPoseReceiver, CountsSequenceGapsAcrossTheEightBitWrap) {
  LeaderPoseReceiver receiver;
  for (std::uint32_t s = 250; s < 262; ++s) {
    if (s == 253 || s == 254 || s == 257) continue;  // lost on the way
    send_classic(receiver, s, s * kMs);
  }
  EXPECT_EQ(receiver.counters().gaps, 2U);
  EXPECT_EQ(receiver.counters().missed, 3U);
  EXPECT_EQ(receiver.latest().sequence, 261U & 0xFFU);
}

TEST(LeaderPoseReceiver, DropsDuplicatesAndOlderPoses) {
  LeaderPoseReceiver receiver;
  send_fd(receiver, 100, 1 * kMs);
  send_fd(receiver, 100, 2 * kMs);
  send_fd(receiver, 99, 3 * kMs);
  send_fd(receiver, 103, 4 * kMs);
  EXPECT_EQ(receiver.counters().poses, 2U);
  EXPECT_EQ(receiver.counters().late_or_duplicate, 2U);
  EXPECT_EQ(receiver.counters().missed, 2U);
  EXPECT_EQ(receiver.latest().sequence, 103U);
}

// docs/leader-pose-protocol.md: a step of 2 up to half the range is a gap of step - 1; a step
// of more than half the range is backwards (late). At the boundary on both counters.
TEST(LeaderPoseReceiver, AStepOfHalfTheRangeIsAGapOneMoreIsLate) {
  struct Case {
    void (*send)(LeaderPoseReceiver&, std::uint32_t, std::int64_t);
    std::uint32_t half_range;
  };
  for (const Case c : {Case{send_classic, 128U}, Case{send_fd, 0x8000'0000U}}) {
    LeaderPoseReceiver receiver;
    c.send(receiver, 10, 1 * kMs);
    c.send(receiver, 10 + c.half_range, 2 * kMs);
    EXPECT_EQ(receiver.counters().poses, 2U) << c.half_range;
    EXPECT_EQ(receiver.counters().gaps, 1U);
    EXPECT_EQ(receiver.counters().missed, c.half_range - 1U);
    // From the new latest, a step of half the range plus one lands ahead of it by more than
    // half: behind it, late.
    c.send(receiver, 10 + c.half_range + c.half_range + 1U, 3 * kMs);
    EXPECT_EQ(receiver.counters().poses, 2U);
    EXPECT_EQ(receiver.counters().late_or_duplicate, 1U);
    EXPECT_EQ(receiver.counters().gaps, 1U);
  }
}

// A leader restarted after a silence counts from 0 again: taken, not dropped as late until its
// counter passes the old one. Within the stale time the same step is a late pose.
TEST(LeaderPoseReceiver, AfterAStaleSilenceTheNextPoseIsTakenWhateverItsSequence) {
  LeaderPoseReceiver receiver({kLeaderPoseDefaultBaseId, 50 * kMs});
  send_fd(receiver, 5000, 100 * kMs);
  send_fd(receiver, 0, 140 * kMs);
  EXPECT_EQ(receiver.counters().late_or_duplicate, 1U);
  EXPECT_EQ(receiver.counters().poses, 1U);
  send_fd(receiver, 0, 151 * kMs);
  send_fd(receiver, 1, 161 * kMs);
  EXPECT_EQ(receiver.counters().resyncs, 1U);
  EXPECT_EQ(receiver.counters().poses, 3U);
  EXPECT_EQ(receiver.counters().gaps, 0U);
  EXPECT_EQ(receiver.latest().sequence, 1U);
}

// A frozen sender repeats its last pose, sequence and timestamp unchanged. Before, the first
// repeat after the stale timeout was taken as a restarted sender's (a resync): the stream
// flapped back to fresh on an old pose, every stale timeout, as long as the repeats went on.
TEST(LeaderPoseReceiver, AFrozenSenderRepeatingItsLastPoseStaysStale) {
  for (const bool fd : {false, true}) {
    LeaderPoseReceiver receiver({kLeaderPoseDefaultBaseId, 50 * kMs});
    const auto send = fd ? send_fd : send_classic;
    send(receiver, 7, 100 * kMs);
    for (std::int64_t t = 110; t <= 400; t += 10) {
      send(receiver, 7, t * kMs);
      EXPECT_EQ(receiver.state(t * kMs),
                t <= 150 ? LeaderStreamState::Fresh : LeaderStreamState::Stale)
          << "fd " << fd << " at " << t << " ms";
    }
    EXPECT_EQ(receiver.counters().poses, 1U) << fd;
    EXPECT_EQ(receiver.counters().resyncs, 0U) << fd;
    EXPECT_EQ(receiver.counters().late_or_duplicate, 30U) << fd;
    send(receiver, 8, 410 * kMs);  // it thaws: the next pose is taken
    EXPECT_EQ(receiver.state(410 * kMs), LeaderStreamState::Fresh) << fd;
  }
}

TEST(LeaderPoseReceiver, AStreamThatStopsGoesStale) {
  LeaderPoseReceiver receiver({kLeaderPoseDefaultBaseId, 50 * kMs});
  send_fd(receiver, 1, 100 * kMs);
  EXPECT_EQ(receiver.state(140 * kMs), LeaderStreamState::Fresh);
  EXPECT_EQ(receiver.state(150 * kMs), LeaderStreamState::Fresh);
  EXPECT_EQ(receiver.state(151 * kMs), LeaderStreamState::Stale);
  send_fd(receiver, 2, 160 * kMs);
  EXPECT_EQ(receiver.state(161 * kMs), LeaderStreamState::Fresh);
}

TEST(LeaderPoseReceiver, AnIncompleteClassicPoseIsAbandonedNotMixed) {
  LeaderPoseReceiver receiver;
  std::array<CanFrame, 3> first{};
  ASSERT_EQ(encode_leader_pose(pose(5), kLeaderPoseDefaultBaseId, first), Status::Ok);
  ASSERT_EQ(receiver.accept(first[0], 0), Status::Ok);
  ASSERT_EQ(receiver.accept(first[1], 0), Status::Ok);  // its timestamp frame is lost
  send_classic(receiver, 6, kMs);
  EXPECT_EQ(receiver.counters().incomplete, 1U);
  EXPECT_EQ(receiver.counters().poses, 1U);
  EXPECT_EQ(receiver.latest().sequence, 6U);
  EXPECT_NEAR(receiver.latest().pose.position[0], 0.006, 1e-4);
}

TEST(LeaderPoseReceiver, MalformedFramesAreCountedAndChangeNothing) {
  LeaderPoseReceiver receiver;
  send_fd(receiver, 1, 0);
  CanFrame bad;
  bad.id = kLeaderPoseDefaultBaseId;
  bad.length = 3;
  EXPECT_EQ(receiver.accept(bad, kMs), Status::Malformed);
  bad.id = kLeaderPoseDefaultBaseId + 3;
  bad.fd = true;
  bad.length = 48;  // all zero: version 0
  EXPECT_EQ(receiver.accept(bad, kMs), Status::Malformed);
  bad.id = 0x123;
  EXPECT_EQ(receiver.accept(bad, kMs), Status::Ignored);
  EXPECT_EQ(receiver.counters().malformed, 2U);
  EXPECT_EQ(receiver.counters().poses, 1U);
  EXPECT_EQ(receiver.latest().arrival_ns, 0);
}

TEST(LeaderPoseReceiver, AcceptsWithoutAllocating) {
  LeaderPoseReceiver receiver;
  std::array<CanFrame, 3> frames{};
  ASSERT_EQ(encode_leader_pose(pose(1), kLeaderPoseDefaultBaseId, frames), Status::Ok);
  const testing::AllocationScope scope;
  for (int k = 0; k < 100; ++k) {
    for (const CanFrame& f : frames)
      (void)receiver.accept(f, k);
  }
  EXPECT_EQ(scope.allocations(), 0U);
}

}  // namespace
}  // namespace birp::drivers
