#include <runtime/run_outcome.hpp>

namespace birp::runtime {

RunAssessment assess_run(const RobotLoop& loop, StopCause cause) {
  if (loop.failure() != LoopFailure::None) return {RunOutcome::Failed, to_string(loop.failure())};
  if (cause == StopCause::BringUpTimeout) {
    return {RunOutcome::Failed, "the drives did not come up in time"};
  }
  const LoopStatistics& statistics = loop.statistics();
  if (statistics.count(CycleStatus::Finished) > 0) return {RunOutcome::Finished, ""};
  if (statistics.samples() == 0 && cause == StopCause::Signal) {
    return {RunOutcome::NotFinished, "a signal stopped it before the arm was under control"};
  }
  if (loop.has_leader() && loop.leader().counters().poses == 0) {
    return {RunOutcome::NotFinished, "no pose ever arrived from the leader"};
  }
  switch (statistics.last_status()) {
    case CycleStatus::HoldingStaleLeader:
      return {RunOutcome::NotFinished, "it ended holding: the leader's stream had gone stale"};
    case CycleStatus::HoldingNonFinite:
      return {RunOutcome::NotFinished, "it ended holding after a non-finite value"};
    default:
      break;
  }
  switch (cause) {
    case StopCause::Signal:
      return {RunOutcome::NotFinished, "a signal stopped it before the motion was finished"};
    case StopCause::Duration:
      return {RunOutcome::NotFinished, "the duration ended before the motion was finished"};
    default:
      return {RunOutcome::NotFinished, "it ended before the motion was finished"};
  }
}

}  // namespace birp::runtime
