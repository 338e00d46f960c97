#pragma once

#include <array>
#include <cstdint>
#include <drivers/arm_config.hpp>
#include <drivers/bus_load.hpp>
#include <drivers/can_bus.hpp>
#include <drivers/cia402_drive.hpp>
#include <span>

namespace birp::drivers {

enum class ArmPhase : std::uint8_t {
  Idle,              // start() not called
  BringingUp,        // NMT reset, SDO configuration
  BringUpFailed,     // a drive could not be configured (fault() says which and why)
  Ready,             // NMT operational, PDOs on SYNC, drives switch-on disabled
  Enabling,          // enable(): Shutdown, Switch on, Enable operation
  OperationEnabled,  // every drive follows set_targets()
  Disabling,         // disable() or shutdown(): back to switch-on disabled
  QuickStopping,
  QuickStopped,
  Faulted,  // a drive or the bus faulted; the others were quick-stopped
  Off,      // shutdown() done: drives pre-operational, no more SYNC
};

[[nodiscard]] const char* to_string(ArmPhase phase);

// The first fault, kept until reset_faults(): which joint (-1: the bus) and why.
struct ArmFault {
  FaultKind kind = FaultKind::None;
  int joint = -1;
  std::int64_t time_ns = 0;
};

struct ArmCounters {
  std::uint64_t frames = 0;     // read from the bus
  std::uint64_t foreign = 0;    // not from any of our drives (other nodes, extended, FD on classic)
  std::uint64_t malformed = 0;  // from one of our drives' identifiers but wrong length or content
  std::uint64_t error_frames = 0;
  std::uint64_t cycles = 0;
  std::uint64_t tx_failures = 0;  // frames the bus refused after its bounded retry
};

// A CiA 402 master for the drives of one bus in cyclic synchronous position mode. The runtime
// calls step() once per control cycle; it never blocks (it reads only what has arrived) and
// never allocates. Per cycle: read TPDO feedback, heartbeats, EMCY; run the drives' state
// machines toward the goal; send RPDOs (controlword, target position) and SYNC.
class ArmMaster {
 public:
  explicit ArmMaster(CanBus& bus) : bus_(bus) {}

  // Validates a configuration and computes its bus load: InvalidArgument, DoesNotFit (load
  // filled in, so the refusal can show the numbers) or Ok.
  [[nodiscard]] static Status check(const ArmConfig& config, BusLoad& load);
  // check(), then NMT reset communication to every drive: the bring-up runs inside step().
  [[nodiscard]] Status start(const ArmConfig& config, std::int64_t now_ns);
  // One control cycle. Ok; DriveFault while a fault stands; TxBufferFull when the bus refused a
  // frame this cycle; NotReady before start() or after Off / BringUpFailed.
  [[nodiscard]] Status step(std::int64_t now_ns);

  // Joint targets (rad) for the next step, in joint order. InvalidArgument (and nothing kept)
  // for a wrong count, a non-finite value or one outside the drive's 32-bit range; NotReady
  // unless OperationEnabled (before that the targets follow the actual positions).
  [[nodiscard]] Status set_targets(std::span<const double> positions);

  // Requests; each returns NotReady when the current phase does not allow it.
  [[nodiscard]] Status enable();        // Ready or QuickStopped -> OperationEnabled
  [[nodiscard]] Status quick_stop();    // any operational phase -> QuickStopped
  [[nodiscard]] Status disable();       // -> Ready (switch-on disabled, orderly)
  [[nodiscard]] Status reset_faults();  // Faulted -> Disabling -> Ready once causes are gone
  [[nodiscard]] Status shutdown();      // -> disable, then NMT pre-operational -> Off

  [[nodiscard]] ArmPhase phase() const { return phase_; }
  [[nodiscard]] const ArmFault& fault() const { return fault_; }
  [[nodiscard]] std::size_t joint_count() const { return config_.joint_count; }
  [[nodiscard]] const JointStatus& joint(std::size_t index) const {
    return drives_[index].status();
  }
  [[nodiscard]] const ArmCounters& counters() const { return counters_; }
  [[nodiscard]] const BusLoad& bus_load() const { return load_; }

 private:
  void drain(std::int64_t now_ns);
  void dispatch(const CanFrame& frame, std::int64_t now_ns);
  void collect_faults(std::int64_t now_ns);
  [[nodiscard]] Status run_cycle(std::int64_t now_ns);
  void update_phase();
  [[nodiscard]] bool all_in(cia402::State a, cia402::State b) const;
  [[nodiscard]] bool in_operation() const;
  [[nodiscard]] bool send(const CanFrame& frame);

  CanBus& bus_;
  ArmConfig config_;
  BusLoad load_;
  std::array<CiA402Drive, kMaxJoints> drives_{};
  std::array<std::int8_t, 128> joint_of_node_{};  // -1: not ours
  ArmPhase phase_ = ArmPhase::Idle;
  cia402::State goal_ = cia402::State::SwitchOnDisabled;
  bool shutting_down_ = false;
  bool sync_sent_ = false;
  bool tx_failed_ = false;
  ArmFault fault_;
  ArmCounters counters_;
};

}  // namespace birp::drivers
