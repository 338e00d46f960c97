#pragma once

#include <chrono>
#include <fcntl.h>
#include <sched.h>
#include <signal.h>
#include <spawn.h>
#include <string>
#include <sys/wait.h>
#include <thread>
#include <unistd.h>
#include <vector>

extern char** environ;

namespace birp::testing {

// How a child is scheduled. Device: the programs that stand in for separate hardware (the
// simulated arm, the leader's stream) and the witnesses (candump, canbusload) run SCHED_FIFO
// above the runtime's default priority (80), so that the program under test cannot starve them
// on a busy emulated CPU: a stall then shows as its own overrun, not as a drive's lost
// heartbeat (seen on CI). Needs root, as the VM is.
enum class Scheduling { Normal, Device };
inline constexpr int kDevicePriority = 90;

// A program the vcan tests run beside themselves (the simulated arm, candump, cangen, ...).
class ChildProcess {
 public:
  ChildProcess() = default;
  ChildProcess(const ChildProcess&) = delete;
  ChildProcess& operator=(const ChildProcess&) = delete;
  ~ChildProcess() { (void)stop(); }

  // Starts argv (argv[0] searched in PATH), stdout and stderr into output_path when given.
  bool start(const std::vector<std::string>& argv, const std::string& output_path = {},
             Scheduling scheduling = Scheduling::Normal) {
    std::vector<char*> args;
    for (const std::string& a : argv)
      args.push_back(const_cast<char*>(a.c_str()));
    args.push_back(nullptr);
    posix_spawn_file_actions_t actions;
    posix_spawn_file_actions_init(&actions);
    if (!output_path.empty()) {
      posix_spawn_file_actions_addopen(&actions, 1, output_path.c_str(),
                                       O_WRONLY | O_CREAT | O_TRUNC, 0644);
      posix_spawn_file_actions_adddup2(&actions, 1, 2);
    }
    posix_spawnattr_t attributes;
    posix_spawnattr_init(&attributes);
    if (scheduling == Scheduling::Device) {
      sched_param param{};
      param.sched_priority = kDevicePriority;
      posix_spawnattr_setflags(&attributes, POSIX_SPAWN_SETSCHEDULER);
      posix_spawnattr_setschedpolicy(&attributes, SCHED_FIFO);
      posix_spawnattr_setschedparam(&attributes, &param);
    }
    const int error = posix_spawnp(&pid_, args[0], &actions, &attributes, args.data(), environ);
    posix_spawnattr_destroy(&attributes);
    posix_spawn_file_actions_destroy(&actions);
    if (error != 0) pid_ = -1;
    return pid_ > 0;
  }

  [[nodiscard]] bool running() {
    if (pid_ <= 0) return false;
    int status = 0;
    const pid_t done = waitpid(pid_, &status, WNOHANG);
    if (done == 0) return true;
    pid_ = -1;
    status_ = decode(status);
    return false;
  }

  // Waits for the program to end by itself (SIGKILL after timeout); its exit status, or 128 +
  // the signal that ended it.
  int wait(std::chrono::milliseconds timeout = std::chrono::seconds(60)) {
    const auto deadline = std::chrono::steady_clock::now() + timeout;
    while (running()) {
      if (std::chrono::steady_clock::now() > deadline) kill(pid_, SIGKILL);
      std::this_thread::sleep_for(std::chrono::milliseconds(5));
    }
    return status_;
  }

  // SIGTERM, then wait.
  int stop() {
    if (running()) kill(pid_, SIGTERM);
    return wait(std::chrono::seconds(20));
  }

 private:
  static int decode(int status) {
    return WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
  }

  pid_t pid_ = -1;
  int status_ = -1;
};

}  // namespace birp::testing
