#pragma once

#include <array>
#include <cstdint>
#include <drivers/arm_config.hpp>
#include <drivers/can_bus.hpp>
#include <drivers/cia402.hpp>
#include <drivers/nmt.hpp>
#include <drivers/sdo_client.hpp>

namespace birp::drivers {

// Why a drive (or the bus) stopped being usable. Reported, never thrown.
enum class FaultKind : std::uint8_t {
  None,
  BootTimeout,       // no boot-up message after NMT reset communication
  SdoTimeout,        // a configuration transfer got no answer
  SdoAborted,        // ... was refused (abort code and object in JointStatus)
  SdoProtocol,       // ... got an answer that does not fit
  WrongDeviceType,   // 0x1000 is not a CiA 402 device
  ModeNotConfirmed,  // 0x6061 did not come to 8 (cyclic synchronous position)
  HeartbeatLost,     // no heartbeat within the consumer time
  LeftOperational,   // the drive's heartbeat shows it left NMT operational (reset, stop)
  Emergency,         // an EMCY with a non-zero error code (code in JointStatus)
  FaultState,        // the statusword shows Fault without an EMCY
  FeedbackLost,      // no TPDO for feedback_miss_limit cycles
  BusOff,            // the controller went bus-off (no joint)
};

[[nodiscard]] const char* to_string(FaultKind kind);

enum class DrivePhase : std::uint8_t {
  Idle,
  WaitingBoot,
  Configuring,
  Configured,   // pre-operational, PDOs mapped, waiting for NMT start
  Operational,  // PDOs exchanged on SYNC
  Failed,       // bring-up failed (fault in JointStatus)
};

struct JointStatus {
  std::uint8_t node_id = 0;
  DrivePhase phase = DrivePhase::Idle;
  cia402::State state = cia402::State::NotReadyToSwitchOn;
  std::uint16_t statusword = 0;
  std::int32_t position_counts = 0;
  double position = 0.0;        // rad, through the joint's scaling
  bool feedback_fresh = false;  // a TPDO arrived since the last SYNC
  std::uint32_t feedback_misses = 0;
  NmtState nmt_state = NmtState::BootUp;
  std::int64_t last_heartbeat_ns = 0;
  FaultKind fault = FaultKind::None;
  std::int64_t fault_time_ns = 0;
  std::uint16_t emcy_code = 0;
  std::uint8_t emcy_error_register = 0;
  std::uint32_t sdo_abort_code = 0;
  std::uint16_t sdo_index = 0;
  std::uint8_t sdo_subindex = 0;
};

// The master's view of one CiA 402 drive: its bring-up script (NMT reset communication, SDO
// configuration of the PDO mapping, heartbeat, following error, 0x60C2, 0x6060 = 8 confirmed
// in 0x6061, the actual position read), its heartbeat consumer and EMCY decoding, and its
// per-cycle RPDO. ArmMaster drives several of these; nothing here blocks or allocates.
class CiA402Drive {
 public:
  [[nodiscard]] Status configure(const JointConfig& joint, const ArmConfig& arm);
  void begin(std::int64_t now_ns, CanBus& bus);
  // A frame from this drive (EMCY, TPDO1, SDO, heartbeat): Ok or Malformed; Ignored otherwise.
  [[nodiscard]] Status on_frame(const CanFrame& frame, std::int64_t now_ns);
  // Bring-up progress, SDO timeouts and the heartbeat consumer.
  void poll(std::int64_t now_ns, CanBus& bus);
  void mark_started() { status_.phase = DrivePhase::Operational; }

  // Called once per cycle after a SYNC went out the previous cycle.
  void check_feedback(std::int64_t now_ns, std::uint32_t miss_limit);
  // Sends controlword (toward goal, or a fault reset pulse) and target position; before the
  // drive is enabled (and whenever goal is not OperationEnabled) the target follows the actual
  // position, so enabling never jumps.
  [[nodiscard]] Status send_rpdo(CanBus& bus, cia402::State goal);
  void set_target_counts(std::int32_t counts) { target_counts_ = counts; }
  [[nodiscard]] std::int32_t target_counts() const { return target_counts_; }
  // Starts a fault reset pulse (bit 7 low, then high) and forgets the recorded fault; a cause
  // that persists (silence, a fault state after the pulse) is recorded again.
  void reset_fault();

  [[nodiscard]] const JointStatus& status() const { return status_; }
  [[nodiscard]] const JointScaling& scaling() const { return scaling_; }
  [[nodiscard]] bool has_fault() const { return status_.fault != FaultKind::None; }

 private:
  enum class StepKind : std::uint8_t { Write, CheckDeviceType, ConfirmMode, ReadPosition };
  struct Step {
    StepKind kind = StepKind::Write;
    std::uint16_t index = 0;
    std::uint8_t subindex = 0;
    std::uint8_t size = 0;
    std::uint32_t value = 0;
  };
  static constexpr std::size_t kMaxSteps = 24;

  void add_write(std::uint16_t index, std::uint8_t subindex, std::uint8_t size,
                 std::uint32_t value);
  void add_pdo(std::uint16_t communication, std::uint16_t map, std::uint32_t cob,
               std::uint32_t first, std::uint32_t second);
  void add_read(StepKind kind, std::uint16_t index);
  void run_script(std::int64_t now_ns, CanBus& bus);
  void finish_step(std::int64_t now_ns);
  void raise(FaultKind kind, std::int64_t now_ns);
  void on_heartbeat(NmtState state, std::int64_t now_ns);
  void on_tpdo(const CanFrame& frame, std::int64_t now_ns);

  JointScaling scaling_;
  bool fd_pdo_ = false;
  bool brs_pdo_ = false;
  std::uint16_t heartbeat_timeout_ms_ = 0;
  std::int64_t sdo_timeout_ns_ = 0;
  std::int64_t boot_timeout_ns_ = 0;
  std::array<Step, kMaxSteps> steps_{};
  std::size_t step_count_ = 0;
  std::size_t step_ = 0;
  std::uint32_t mode_polls_ = 0;
  std::int64_t phase_deadline_ns_ = 0;
  bool heartbeat_monitored_ = false;
  bool seen_operational_ = false;
  SdoClient sdo_;
  std::int32_t target_counts_ = 0;
  std::uint8_t reset_pulse_ = 0;  // cycles of the fault reset pulse still to send
  std::uint8_t reset_grace_ = 0;  // cycles in which a lingering Fault statusword is tolerated
  JointStatus status_;
};

}  // namespace birp::drivers
