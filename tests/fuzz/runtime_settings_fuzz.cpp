// Fuzz target: birp-runtime's settings from the files users write for it: the TOML configuration
// (first byte even) and the task file (odd). What either accepts is within the documented
// ranges; what it refuses comes with a message. The configuration's relative paths resolve under
// a folder that does not exist, so a [task] file key reads nothing.
#include <cmath>
#include <runtime_config.hpp>
#include <task_file.hpp>

#include "fuzz_input.hpp"

namespace {

using namespace birp::runtime::app;

bool within(double value, Range range) {
  return value >= range.min && value <= range.max;
}

bool finite_frames(const RuntimeOptions& o) {
  for (const auto& frames : {o.start, o.end}) {
    for (const auto& frame : frames) {
      if (frame && !frame->allFinite()) return false;
    }
  }
  for (const ObjectFrame& object : o.objects) {
    if (!object.position.allFinite() || std::abs(object.orientation.norm() - 1.0) > 1e-12) {
      return false;
    }
  }
  return true;
}

bool valid_joints(const RuntimeOptions& o) {
  if (!o.joints) return true;
  for (const JointSettings& joint : *o.joints) {
    if (!within(joint.node_id, kNodeId) || !(joint.lower < joint.upper) ||
        std::abs(joint.scaling.direction) != 1 || !(joint.scaling.counts_per_radian > 0.0) ||
        !(joint.scaling.gear_ratio > 0.0)) {
      return false;
    }
  }
  return true;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size == 0) return 0;
  const std::string_view text = birp::testing::as_text(data + 1, size - 1);
  RuntimeOptions o;
  std::string error;
  const bool accepted = data[0] % 2 == 0
                            ? parse_runtime_config(text, "/nonexistent/robot.toml", o, error)
                            : parse_task_file(text, "fuzz.task.json", o, error);
  if (!accepted) {
    if (error.empty()) birp::testing::violated();
    return 0;
  }
  if (!within(static_cast<double>(o.cycle_ns) / 1000.0, kCycleUs) ||
      !within(static_cast<double>(o.horizon), kHorizon) || !within(o.priority, kPriority) ||
      !within(o.bitrate, kBitrate) || !within(o.leader_base_id, kLeaderBaseId) ||
      !within(o.heartbeat_ms, kHeartbeatMs) || !within(o.heartbeat_timeout_ms, kHeartbeatMs) ||
      !finite_frames(o) || !valid_joints(o)) {
    birp::testing::violated();
  }
  return 0;
}
