#include "realtime_setup.hpp"

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <sched.h>
#include <sys/mman.h>

namespace birp::runtime::app {

RealtimeReport enter_realtime(int priority) {
  RealtimeReport report;
  if (mlockall(MCL_CURRENT | MCL_FUTURE) == 0) {
    report.memory_locked = true;
  } else {
    std::printf("realtime: mlockall refused (%s): continuing with pageable memory\n",
                std::strerror(errno));
  }
  sched_param param{};
  param.sched_priority = priority;
  if (sched_setscheduler(0, SCHED_FIFO, &param) == 0) {
    report.fifo = true;
  } else {
    std::printf("realtime: SCHED_FIFO %d refused (%s): continuing with the default scheduler\n",
                priority, std::strerror(errno));
  }
  std::printf("realtime: memory %s, scheduler %s\n", report.memory_locked ? "locked" : "pageable",
              report.fifo ? "SCHED_FIFO" : "default");
  return report;
}

}  // namespace birp::runtime::app
