#pragma once

#include <cstdint>
#include <runtime/robot_loop.hpp>

namespace birp::runtime {

// What ended a robot loop's run from the outside.
enum class StopCause : std::uint8_t {
  None,           // nothing asked: the loop ended by itself (a fault)
  Signal,         // SIGINT / SIGTERM
  Duration,       // the requested duration of control elapsed
  Finished,       // asked to stop once the motion was finished
  BringUpTimeout  // the drives did not come up in time
};

enum class RunOutcome : std::uint8_t {
  Finished,     // the motion was finished: the follower settled on its end
  NotFinished,  // shut down in order, but the task was not done (reason says why)
  Failed,       // a fault, a failed bring-up or a refused target
};

struct RunAssessment {
  RunOutcome outcome = RunOutcome::Failed;
  const char* reason = "";  // a sentence for the operator; empty when finished
};

// A robot program must say whether it did its task: success is a finished motion, not the
// absence of faults. A run that never saw its leader, ended holding on a stale one, or was
// stopped before the end did not do it.
[[nodiscard]] RunAssessment assess_run(const RobotLoop& loop, StopCause cause);

}  // namespace birp::runtime
