// Fuzz target: the leader-pose decoders and receiver, fed any sequence of frames.
#include <drivers/leader_pose_receiver.hpp>

#include "frame_source.hpp"

namespace {
constexpr std::array<std::uint32_t, 5> kIds{0x680, 0x681, 0x682, 0x683, 0x67F};
constexpr std::array<std::uint8_t, 5> kHeaders{0x10, 0x11, 0x12, 0x1F, 0x20};
}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace birp::drivers;
  birp::testing::FrameSource source({data, size}, kIds, kHeaders);
  LeaderPoseReceiver receiver;
  CanFrame frame;
  std::int64_t now = 0;
  while (source.next(frame)) {
    now += source.take() * 1'000'000;
    const Status s = receiver.accept(frame, now);
    if (s != Status::Ok && s != Status::Malformed && s != Status::Ignored) __builtin_trap();
    LeaderPoseFragment fragment;
    LeaderPoseMessage message;
    (void)decode_leader_fragment(frame, kLeaderPoseDefaultBaseId, fragment);
    (void)decode_leader_pose_fd(frame, kLeaderPoseDefaultBaseId, message);
    (void)receiver.state(now);
    // Whatever came in, what the receiver holds is a pose: finite, unit quaternion.
    const LeaderPose& pose = receiver.latest().pose;
    double norm = 0.0;
    for (double q : pose.orientation)
      norm += q * q;
    if (receiver.counters().poses > 0 && !(norm > 0.99 && norm < 1.01)) __builtin_trap();
  }
  return 0;
}
