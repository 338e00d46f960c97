#pragma once

#include <array>
#include <cstdint>
#include <drivers/arm_master.hpp>
#include <drivers/can_bus.hpp>
#include <drivers/leader_pose.hpp>
#include <drivers/leader_pose_receiver.hpp>
#include <optional>
#include <runtime/curi_controller.hpp>
#include <runtime/cycle_record.hpp>
#include <runtime/loop_statistics.hpp>
#include <span>

namespace birp::runtime {

enum class LoopState : std::uint8_t {
  BringingUp,    // the arm masters bring the drives up and enable them
  Controlling,   // the controller commands the driven arms every cycle
  Stopping,      // a fault: the masters quick-stopped the drives; cycles go on briefly, then Off
  ShuttingDown,  // orderly: the drives are disabled, then NMT pre-operational
  Done,          // every driven arm is Off (or was never brought up)
};

// Why the loop ended abnormally (None: it did not).
enum class LoopFailure : std::uint8_t {
  None,
  BringUpFailed,          // a master could not configure a drive (arm(a).fault() says why)
  DriveFault,             // a drive or a bus faulted while running (arm(a).fault())
  ControllerStartFailed,  // the controller refused the measured joints (start_status())
  TargetsRefused,         // a master refused the controller's targets (non-finite, out of range)
};

[[nodiscard]] const char* to_string(LoopState state);
[[nodiscard]] const char* to_string(LoopFailure failure);

// The buses of a synergistic task: one per arm (docs/platform.md's bus budget: 14 drives at
// 250 Hz do not fit one 1 Mbit/s bus).
struct ArmBuses {
  drivers::CanBus& left;
  drivers::CanBus& right;
};

// What start() drives: the arms with a configuration (indexed by index(Arm)), which must be the
// arms the controller commands, and the leader's identifiers when the loop has a leader bus.
struct LoopSetup {
  std::array<std::optional<drivers::ArmConfig>, 2> arm{};
  std::uint32_t leader_base_id = drivers::kLeaderPoseDefaultBaseId;
  std::span<CycleRecord> log{};  // one record per cycle until full (then counted only)
};

// The robot's control cycle around a configured CuriController: leader frames from their bus
// (leader-follower) -> LeaderPoseReceiver -> Controller::cycle with the driven arms' measured
// joints -> each arm's ArmMaster targets and step (RPDOs, SYNC). Brings every driven arm up
// (Ready -> enable), starts the controller once all their drives are enabled, quick-stops them
// all when any faults, and shuts them down in order. cycle() never blocks or allocates: the
// caller paces it and owns the log buffer. A follower and its leader may share an interface,
// through two endpoints (the arm master reads every frame of its own).
class RobotLoop {
 public:
  using Clock = std::int64_t (*)();  // monotonic nanoseconds, for the cycle's own time

  // Leader-follower: the follower's drives on arm_bus, the leader's poses on leader_bus.
  RobotLoop(CuriController& controller, drivers::CanBus& arm_bus, drivers::CanBus& leader_bus,
            Clock clock)
      : controller_(controller),
        arms_{drivers::ArmMaster(arm_bus), drivers::ArmMaster(arm_bus)},
        leader_bus_(&leader_bus),
        clock_(clock) {}
  // Synergistic: each arm's drives on its own bus, no leader.
  RobotLoop(CuriController& controller, ArmBuses buses, Clock clock)
      : controller_(controller),
        arms_{drivers::ArmMaster(buses.left), drivers::ArmMaster(buses.right)},
        clock_(clock) {}

  // Leader filters on its bus, then the masters' start (DoesNotFit: ArmMaster::check has the
  // numbers); InvalidArgument when the arms are not the controller's.
  [[nodiscard]] drivers::Status start(const LoopSetup& setup, std::int64_t now_ns);
  void cycle(std::int64_t now_ns);
  // Orderly end from any state: disable the drives, leave operational, Off.
  void request_shutdown();

  [[nodiscard]] LoopState state() const { return state_; }
  [[nodiscard]] LoopFailure failure() const { return failure_; }
  [[nodiscard]] Status start_status() const { return start_status_; }
  [[nodiscard]] bool drives(Arm a) const { return driven_[index(a)]; }
  [[nodiscard]] const drivers::ArmMaster& arm(Arm a) const { return arms_[index(a)]; }
  [[nodiscard]] bool has_leader() const { return leader_bus_ != nullptr; }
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
  void bring_up();
  void control(std::int64_t now_ns, CycleRecord& record);
  void fail(LoopFailure failure);
  void shut_down_arms();
  void record_arms(CycleRecord& record) const;
  [[nodiscard]] bool any_driven(drivers::ArmPhase phase) const;
  [[nodiscard]] bool all_driven(drivers::ArmPhase phase) const;
  [[nodiscard]] bool all_off() const;
  [[nodiscard]] JointFeedback<double, curi::kArmJoints> feedback(Arm a) const;

  CuriController& controller_;
  std::array<drivers::ArmMaster, 2> arms_;
  drivers::CanBus* leader_bus_ = nullptr;
  drivers::LeaderPoseReceiver receiver_;
  Clock clock_;
  std::array<bool, 2> driven_{};
  std::array<bool, 2> enable_requested_{};
  std::array<bool, 2> shutting_down_{};  // the arms that accepted the shutdown
  bool shutdown_requested_ = false;      // from then on only those are stepped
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
  std::array<std::array<double, curi::kArmJoints>, 2> targets_{};
};

}  // namespace birp::runtime
