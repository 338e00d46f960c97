#pragma once

#include <cstdint>
#include <drivers/leader_pose.hpp>

namespace birp::drivers {

struct LeaderPoseReceiverConfig {
  std::uint32_t base_id = kLeaderPoseDefaultBaseId;
  std::int64_t stale_after_ns = 50'000'000;  // no complete pose for this long: Stale
};

enum class LeaderStreamState : std::uint8_t { NoData, Fresh, Stale };

struct LeaderPoseSample {
  LeaderPose pose;
  std::uint32_t sequence = 0;  // the low 8 bits only, for the classic format
  std::uint64_t timestamp_us = 0;
  std::int64_t arrival_ns = 0;  // receiver's clock, as given to accept()
};

// The names are docs/leader-pose-protocol.md's.
struct LeaderPoseCounters {
  std::uint64_t frames = 0;  // frames of the set, well-formed or not
  std::uint64_t poses = 0;   // complete poses taken
  std::uint64_t malformed = 0;
  std::uint64_t missed = 0;             // sequence numbers skipped (sum of gap sizes)
  std::uint64_t gaps = 0;               // gap events
  std::uint64_t late_or_duplicate = 0;  // poses not ahead of the latest: dropped
  std::uint64_t incomplete = 0;  // classic poses abandoned for another sequence before complete
  std::uint64_t resyncs = 0;     // poses taken whatever their sequence, after a stale silence
};

// Assembles leader poses from either format, keeps the latest two, and tells a gap in the
// sequence and a stream gone quiet. Fixed size, no allocation; fed from the bus, so every byte
// is checked.
class LeaderPoseReceiver {
 public:
  explicit LeaderPoseReceiver(const LeaderPoseReceiverConfig& config = {}) : config_(config) {}

  // Ok (consumed), Ignored (not the leader set) or Malformed (counted, nothing changed).
  [[nodiscard]] Status accept(const CanFrame& frame, std::int64_t now_ns);
  [[nodiscard]] LeaderStreamState state(std::int64_t now_ns) const;
  [[nodiscard]] const LeaderPoseSample& latest() const { return latest_; }
  // The sample before latest (for a velocity estimate); valid once poses >= 2.
  [[nodiscard]] const LeaderPoseSample& previous() const { return previous_; }
  [[nodiscard]] const LeaderPoseCounters& counters() const { return counters_; }

 private:
  void take(const LeaderPoseMessage& message, std::uint32_t sequence_bits, std::int64_t now_ns);

  LeaderPoseReceiverConfig config_;
  LeaderPoseSample latest_;
  LeaderPoseSample previous_;
  LeaderPoseCounters counters_;
  // The classic pose being assembled.
  LeaderPoseMessage partial_;
  std::uint8_t partial_sequence_ = 0;
  std::uint8_t partial_parts_ = 0;  // bit per LeaderPosePart
};

}  // namespace birp::drivers
