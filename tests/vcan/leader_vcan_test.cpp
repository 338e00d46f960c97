// birp-leader streaming onto vcan, LeaderPoseReceiver listening: gaps, staleness, bad frames.
#include <cmath>
#include <drivers/leader_pose_receiver.hpp>
#include <drivers/monotonic_clock.hpp>
#include <fstream>

#include <gtest/gtest.h>

#include "child_process.hpp"
#include "trajectory_csv.hpp"
#include "vcan_environment.hpp"

namespace birp::drivers {
namespace {

using testing::ChildProcess;

// A hand moving on a circle and turning about z, 4 s.
std::string write_trajectory() {
  const std::string path = testing::output_path("leader_circle.csv");
  std::ofstream file(path);
  file << "time,x,y,z,qx,qy,qz,qw\n";
  for (int i = 0; i <= 40; ++i) {
    const double t = 0.1 * i;
    file << t << "," << 0.5 + 0.1 * std::cos(t) << "," << 0.1 * std::sin(t) << ",0.3,0,0,"
         << std::sin(0.1 * t) << "," << std::cos(0.1 * t) << "\n";
  }
  return path;
}

struct Received {
  LeaderPoseReceiver receiver;
  std::int64_t last_arrival = 0;
  double worst_position_error = 0.0;
};

// Listens until birp-leader has exited and the bus has been quiet for 300 ms.
void listen(SocketCanBus& bus, ChildProcess& leader, Received& out,
            const std::vector<tools::TrajectorySample>& samples, double rate) {
  CanFrame frame;
  std::int64_t quiet_since = monotonic_now_ns();
  while (leader.running() || monotonic_now_ns() - quiet_since < 300'000'000) {
    if (!is_ok(bus.receive(frame, 10'000))) continue;
    const std::int64_t now = monotonic_now_ns();
    quiet_since = now;
    const std::uint64_t before = out.receiver.counters().poses;
    if (is_ok(out.receiver.accept(frame, now)) && out.receiver.counters().poses > before) {
      const LeaderPoseSample& s = out.receiver.latest();
      const LeaderPose expected = tools::sample_trajectory(samples, s.sequence / rate);
      for (std::size_t i = 0; i < 3; ++i) {
        out.worst_position_error =
            std::max(out.worst_position_error, std::abs(s.pose.position[i] - expected.position[i]));
      }
      out.last_arrival = now;
    }
  }
}

void stream_and_check(bool fd) {
  const std::string csv = write_trajectory();
  std::vector<tools::TrajectorySample> samples;
  std::string error;
  ASSERT_TRUE(tools::read_trajectory_csv(csv.c_str(), samples, error)) << error;
  SocketCanBus bus = testing::open_vcan(true);
  ChildProcess leader;
  std::vector<std::string> argv{BIRP_LEADER_PATH,
                                "--interface",
                                testing::vcan_interface(),
                                "--file",
                                csv,
                                "--rate",
                                "100",
                                "--count",
                                "200",
                                "--skip-every",
                                "10"};
  if (fd) argv.push_back("--fd");
  ASSERT_TRUE(leader.start(argv));
  Received got;
  listen(bus, leader, got, samples, 100.0);
  EXPECT_EQ(leader.wait(), 0);
  const LeaderPoseCounters& c = got.receiver.counters();
  // Every 10th of 200 poses left out: 180 arrive, the 19 holes between them are gaps (the
  // 20th hole is at the very end, after the last pose).
  EXPECT_EQ(c.poses, 180U);
  EXPECT_EQ(c.gaps, 19U);
  EXPECT_EQ(c.missed, 19U);
  EXPECT_EQ(c.malformed, 0U);
  EXPECT_EQ(c.incomplete, 0U);
  EXPECT_LT(got.worst_position_error, fd ? 1e-6 : 0.6e-4);
  EXPECT_EQ(got.receiver.state(got.last_arrival + 10'000'000), LeaderStreamState::Fresh);
  EXPECT_EQ(got.receiver.state(monotonic_now_ns()), LeaderStreamState::Stale);
}

TEST(LeaderStream, ClassicFramesWithGapsThenStale) {
  stream_and_check(false);
}

TEST(LeaderStream, FdFramesWithGapsThenStale) {
  stream_and_check(true);
}

TEST(LeaderStream, TheDecoderRejectsMalformedFramesFromTheBus) {
  SocketCanBus bus = testing::open_vcan(true);
  const std::string zeros(96, '0');
  const std::vector<std::string> bad{
      "680#2000000000000000",           // version 2
      "681#1101",                       // too short
      "682#1002000000000000",           // says part 0 on the timestamp identifier
      "683##0" + zeros,                 // FD pose with version 0
      "680##0" + std::string(16, '0'),  // FD frame on a classic identifier
  };
  for (const std::string& frame : bad) {
    ChildProcess cansend;
    ASSERT_TRUE(cansend.start({"cansend", testing::vcan_interface(), frame}));
    EXPECT_EQ(cansend.wait(), 0) << frame;
  }
  LeaderPoseReceiver receiver;
  CanFrame frame;
  while (is_ok(bus.receive(frame, 300'000)))
    (void)receiver.accept(frame, monotonic_now_ns());
  EXPECT_EQ(receiver.counters().frames, bad.size());
  EXPECT_EQ(receiver.counters().malformed, bad.size());
  EXPECT_EQ(receiver.counters().poses, 0U);
  EXPECT_EQ(receiver.state(monotonic_now_ns()), LeaderStreamState::NoData);
}

// Poses over the bus duplicated, out of order, then a frozen sender repeating its last pose
// every 10 ms: the duplicates and the late pose are dropped, and the frozen stream goes stale
// and stays stale until a new pose comes.
TEST(LeaderStream, DuplicatedLateAndFrozenPosesFromTheBus) {
  for (const bool fd : {false, true}) {
    SocketCanBus rx = testing::open_vcan(true);
    SocketCanBus tx = testing::open_vcan(true);
    LeaderPoseReceiver receiver;
    const auto send_pose = [&](std::uint32_t sequence, std::uint64_t timestamp_us) {
      LeaderPoseMessage message;
      message.pose.position = {0.5, 0.001 * sequence, 0.3};
      message.sequence = sequence;
      message.timestamp_us = timestamp_us;
      if (fd) {
        CanFrame frame;
        ASSERT_EQ(encode_leader_pose(message, kLeaderPoseDefaultBaseId, frame), Status::Ok);
        ASSERT_EQ(tx.send(frame), Status::Ok);
      } else {
        std::array<CanFrame, 3> frames{};
        ASSERT_EQ(encode_leader_pose(message, kLeaderPoseDefaultBaseId, frames), Status::Ok);
        for (const CanFrame& f : frames)
          ASSERT_EQ(tx.send(f), Status::Ok);
      }
    };
    const auto take_all = [&] {
      CanFrame frame;
      while (is_ok(rx.receive(frame, 5'000)))
        (void)receiver.accept(frame, monotonic_now_ns());
    };
    for (const std::uint32_t sequence : {10U, 11U, 11U, 9U, 12U}) {
      send_pose(sequence, 1000ULL * sequence);
      take_all();
    }
    EXPECT_EQ(receiver.counters().poses, 3U) << fd;
    EXPECT_EQ(receiver.counters().late_or_duplicate, 2U) << fd;
    EXPECT_EQ(receiver.latest().sequence, 12U) << fd;
    const std::int64_t frozen_at = monotonic_now_ns();
    while (monotonic_now_ns() - frozen_at < 300'000'000) {
      send_pose(12, 12'000);
      take_all();
      sleep_until_ns(monotonic_now_ns() + 10'000'000);
    }
    EXPECT_EQ(receiver.state(monotonic_now_ns()), LeaderStreamState::Stale) << fd;
    EXPECT_EQ(receiver.counters().poses, 3U) << fd;
    EXPECT_EQ(receiver.counters().resyncs, 0U) << fd;
    EXPECT_GE(receiver.counters().late_or_duplicate, 2U + 10U) << fd;
    send_pose(13, 13'000);
    take_all();
    EXPECT_EQ(receiver.state(monotonic_now_ns()), LeaderStreamState::Fresh) << fd;
    EXPECT_EQ(receiver.counters().malformed, 0U) << fd;
  }
}

}  // namespace
}  // namespace birp::drivers
