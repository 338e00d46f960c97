#pragma once

namespace birp::runtime::app {

// What the process got of what a real-time loop wants.
struct RealtimeReport {
  bool memory_locked = false;  // mlockall(MCL_CURRENT | MCL_FUTURE)
  bool fifo = false;           // SCHED_FIFO at the requested priority
};

// Tries both, prints what was refused and why (the loop runs on without), returns what held.
[[nodiscard]] RealtimeReport enter_realtime(int priority);

}  // namespace birp::runtime::app
