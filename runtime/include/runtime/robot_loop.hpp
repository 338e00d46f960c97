#pragma once

#include <cstdint>
#include <drivers/arm_master.hpp>
#include <drivers/can_bus.hpp>
#include <drivers/leader_pose_receiver.hpp>
#include <runtime/curi_controller.hpp>
#include <runtime/cycle_record.hpp>
#include <runtime/loop_statistics.hpp>
#include <span>

namespace birp::runtime {

enum class LoopState : std::uint8_t {
  BringingUp,    // the arm master brings the drives up and enables them
  Controlling,   // the controller commands the follower every cycle
  Stopping,      // a fault: the master quick-stopped the drives; cycles go on briefly, then Off
  ShuttingDown,  // orderly: the drives are disabled, then NMT pre-operational
  Done,          // the arm is Off (or was never brought up)
};

// Why the loop ended abnormally (None: it did not).
enum class LoopFailure : std::uint8_t {
  None,
  BringUpFailed,          // the master could not configure a drive (arm().fault() says why)
  DriveFault,             // a drive or the bus faulted while running (arm().fault())
  ControllerStartFailed,  // the controller refused the measured joints (start_status())
  TargetsRefused,         // the master refused the controller's targets (non-finite, out of range)
};

[[nodiscard]] const char* to_string(LoopState state);
[[nodiscard]] const char* to_string(LoopFailure failure);

// The robot's control cycle around a configured CuriController: leader frames from their bus ->
// LeaderPoseReceiver -> Controller::cycle with the follower's measured joints -> ArmMaster
// targets and step (RPDOs, SYNC). Brings the arm up (Ready -> enable), starts the controller once
// every drive is enabled, and shuts down in order. cycle() never blocks or allocates: the caller
// paces it and owns the log buffer. The arm and the leader may share an interface, through two
// endpoints (the arm master reads every frame of its own).
class RobotLoop {
 public:
  using Clock = std::int64_t (*)();  // monotonic nanoseconds, for the cycle's own time

  RobotLoop(CuriController& controller, drivers::CanBus& arm_bus, drivers::CanBus& leader_bus,
            Clock clock)
      : controller_(controller),
        arm_bus_(arm_bus),
        leader_bus_(leader_bus),
        arm_(arm_bus),
        clock_(clock) {}

  // Leader filters on its bus, then the master's start (DoesNotFit: arm().bus_load() has the
  // numbers). `log` receives one record per cycle until full (then records are counted only).
  [[nodiscard]] drivers::Status start(const drivers::ArmConfig& arm_config, Arm follower,
                                      std::uint32_t leader_base_id, std::span<CycleRecord> log,
                                      std::int64_t now_ns);
  void cycle(std::int64_t now_ns);
  // Orderly end from any state: disable the drives, leave operational, Off.
  void request_shutdown();

  [[nodiscard]] LoopState state() const { return state_; }
  [[nodiscard]] LoopFailure failure() const { return failure_; }
  [[nodiscard]] Status start_status() const { return start_status_; }
  [[nodiscard]] const drivers::ArmMaster& arm() const { return arm_; }
  [[nodiscard]] const drivers::LeaderPoseReceiver& leader() const { return receiver_; }
  [[nodiscard]] const LoopStatistics& statistics() const { return statistics_; }
  // Records written into the log, and cycles that found it full.
  [[nodiscard]] std::size_t logged() const { return logged_; }
  [[nodiscard]] std::uint64_t unlogged() const { return unlogged_; }
  // Cycles the loop ran.
  [[nodiscard]] std::uint64_t cycles() const { return cycles_; }
  void add_overrun() { statistics_.add_overrun(); }

  // Leader frames read in one cycle at most: a flood cannot hold the cycle.
  static constexpr int kMaxLeaderFramesPerCycle = 64;
  // Cycles between a fault and leaving operational, so the quick stops reach every drive.
  static constexpr int kStopCycles = 25;

 private:
  void read_leader(std::int64_t now_ns, CycleRecord& record);
  void control(std::int64_t now_ns, CycleRecord& record);
  void fail(LoopFailure failure);
  [[nodiscard]] JointFeedback<double, curi::kArmJoints> feedback() const;

  CuriController& controller_;
  drivers::CanBus& arm_bus_;
  drivers::CanBus& leader_bus_;
  drivers::ArmMaster arm_;
  drivers::LeaderPoseReceiver receiver_;
  Clock clock_;
  Arm follower_ = Arm::Right;
  std::span<CycleRecord> log_;
  std::size_t logged_ = 0;
  std::uint64_t unlogged_ = 0;
  std::uint64_t cycles_ = 0;
  std::uint64_t poses_seen_ = 0;
  LoopStatistics statistics_;
  LoopState state_ = LoopState::Done;
  LoopFailure failure_ = LoopFailure::None;
  Status start_status_ = Status::Ok;
  int stop_cycles_ = 0;
  bool enable_requested_ = false;
  std::array<double, curi::kArmJoints> targets_{};
};

}  // namespace birp::runtime
