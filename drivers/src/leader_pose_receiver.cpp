#include <drivers/leader_pose_receiver.hpp>

namespace birp::drivers {
namespace {

constexpr std::uint8_t kAllParts = 0x07;

}  // namespace

Status LeaderPoseReceiver::accept(const CanFrame& frame, std::int64_t now_ns) {
  const bool classic_id = frame.id >= config_.base_id && frame.id <= config_.base_id + 2;
  const bool fd_id = frame.id == config_.base_id + 3;
  if (frame.extended || frame.error || (!classic_id && !fd_id)) return Status::Ignored;
  ++counters_.frames;
  if (fd_id) {
    LeaderPoseMessage message;
    if (!is_ok(decode_leader_pose_fd(frame, config_.base_id, message))) {
      ++counters_.malformed;
      return Status::Malformed;
    }
    take(message, 32, now_ns);
    return Status::Ok;
  }
  LeaderPoseFragment fragment;
  if (!is_ok(decode_leader_fragment(frame, config_.base_id, fragment))) {
    ++counters_.malformed;
    return Status::Malformed;
  }
  if (partial_parts_ != 0 && fragment.sequence != partial_sequence_) {
    ++counters_.incomplete;
    partial_parts_ = 0;
  }
  partial_sequence_ = fragment.sequence;
  partial_.sequence = fragment.sequence;
  switch (fragment.part) {
    case LeaderPosePart::Position:
      partial_.pose.position = fragment.position;
      break;
    case LeaderPosePart::Orientation:
      partial_.pose.orientation = fragment.orientation;
      break;
    case LeaderPosePart::Timestamp:
      partial_.timestamp_us = fragment.timestamp_us;
      break;
  }
  partial_parts_ =
      static_cast<std::uint8_t>(partial_parts_ | (1U << static_cast<unsigned>(fragment.part)));
  if (partial_parts_ == kAllParts) {
    partial_parts_ = 0;
    take(partial_, 8, now_ns);
  }
  return Status::Ok;
}

void LeaderPoseReceiver::take(const LeaderPoseMessage& message, std::uint32_t sequence_bits,
                              std::int64_t now_ns) {
  const std::uint32_t mask = sequence_bits == 32 ? 0xFFFF'FFFFU : (1U << sequence_bits) - 1U;
  const std::uint32_t half_range = mask / 2 + 1;
  const bool repeat =
      message.sequence == latest_.sequence && message.timestamp_us == latest_.timestamp_us;
  if (counters_.poses > 0 && state(now_ns) == LeaderStreamState::Stale && !repeat) {
    // After a silence the sender may have restarted its counter: comparing with the old one
    // would drop every pose until the new counter passed it. A repeat of the latest pose
    // (sequence and timestamp) is no restart but a frozen sender: a duplicate, below.
    ++counters_.resyncs;
  } else if (counters_.poses > 0) {
    // Newer when ahead by 1 up to half the sequence range, both included (the protocol's rule).
    const std::uint32_t ahead = (message.sequence - latest_.sequence) & mask;
    if (ahead == 0 || ahead > half_range) {
      ++counters_.late_or_duplicate;
      return;
    }
    if (ahead > 1) {
      ++counters_.gaps;
      counters_.missed += ahead - 1;
    }
  }
  previous_ = latest_;
  latest_ = {message.pose, message.sequence, message.timestamp_us, now_ns};
  ++counters_.poses;
}

LeaderStreamState LeaderPoseReceiver::state(std::int64_t now_ns) const {
  if (counters_.poses == 0) return LeaderStreamState::NoData;
  return now_ns - latest_.arrival_ns > config_.stale_after_ns ? LeaderStreamState::Stale
                                                              : LeaderStreamState::Fresh;
}

}  // namespace birp::drivers
