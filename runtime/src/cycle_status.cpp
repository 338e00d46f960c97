#include <runtime/cycle_io.hpp>

namespace birp::runtime {

const char* to_string(CycleStatus status) {
  switch (status) {
    case CycleStatus::Tracking:
      return "tracking";
    case CycleStatus::Finished:
      return "finished";
    case CycleStatus::WaitingForLeader:
      return "waiting for the leader";
    case CycleStatus::HoldingStaleLeader:
      return "holding: leader stale";
    case CycleStatus::HoldingNonFinite:
      return "holding: non-finite value";
    case CycleStatus::NotStarted:
      return "not started";
  }
  return "unknown";
}

}  // namespace birp::runtime
