#include <cmath>
#include <drivers/byte_order.hpp>
#include <drivers/cia402_drive.hpp>
#include <drivers/cob_id.hpp>
#include <drivers/emcy.hpp>

namespace birp::drivers {
namespace {

constexpr std::uint32_t kPdoDisabled = 0x8000'0000U;
constexpr std::uint8_t kSynchronousEverySync = 1;
constexpr std::uint32_t kModePolls = 20;  // the drive may take a few transfers to switch mode
constexpr std::uint8_t kResetGraceCycles = 4;

// A PDO mapping entry: index, subindex and length in bits.
constexpr std::uint32_t mapping(std::uint16_t index, std::uint8_t subindex, std::uint8_t bits) {
  return (static_cast<std::uint32_t>(index) << 16U) | (static_cast<std::uint32_t>(subindex) << 8U) |
         bits;
}

// 0x60C2: the period as value * 10^exponent s with an 8-bit value.
Status interpolation_period(std::int64_t period_ns, std::uint8_t& value, std::int8_t& exponent) {
  std::int64_t v = period_ns;
  int e = -9;
  while (v > 0 && v % 10 == 0) {
    v /= 10;
    ++e;
  }
  if (v <= 0 || v > 255) return Status::InvalidArgument;
  value = static_cast<std::uint8_t>(v);
  exponent = static_cast<std::int8_t>(e);
  return Status::Ok;
}

}  // namespace

const char* to_string(FaultKind kind) {
  switch (kind) {
    case FaultKind::None:
      return "none";
    case FaultKind::BootTimeout:
      return "no boot-up message";
    case FaultKind::SdoTimeout:
      return "SDO timeout";
    case FaultKind::SdoAborted:
      return "SDO aborted";
    case FaultKind::SdoProtocol:
      return "SDO protocol error";
    case FaultKind::WrongDeviceType:
      return "not a CiA 402 drive";
    case FaultKind::ModeNotConfirmed:
      return "cyclic synchronous position not confirmed";
    case FaultKind::HeartbeatLost:
      return "heartbeat lost";
    case FaultKind::LeftOperational:
      return "left NMT operational";
    case FaultKind::Emergency:
      return "emergency";
    case FaultKind::FaultState:
      return "fault state";
    case FaultKind::FeedbackLost:
      return "feedback lost";
    case FaultKind::BusOff:
      return "bus-off";
  }
  return "unknown";
}

void CiA402Drive::add_write(std::uint16_t index, std::uint8_t subindex, std::uint8_t size,
                            std::uint32_t value) {
  steps_[step_count_++] = {StepKind::Write, index, subindex, size, value};
}

// A PDO is disabled while its mapping changes (CiA 301), then enabled with its COB-ID;
// synchronous, on every SYNC.
void CiA402Drive::add_pdo(std::uint16_t communication, std::uint16_t map, std::uint32_t cob,
                          std::uint32_t first, std::uint32_t second) {
  add_write(communication, 1, 4, kPdoDisabled | cob);
  add_write(communication, 2, 1, kSynchronousEverySync);
  add_write(map, 0, 1, 0);
  add_write(map, 1, 4, first);
  add_write(map, 2, 4, second);
  add_write(map, 0, 1, 2);
  add_write(communication, 1, 4, cob);
}

void CiA402Drive::add_read(StepKind kind, std::uint16_t index) {
  steps_[step_count_++] = {kind, index, 0, 0, 0};
}

Status CiA402Drive::configure(const JointConfig& joint, const ArmConfig& arm) {
  if (!is_valid_node_id(joint.node_id) || !is_ok(validate(joint.scaling))) {
    return Status::InvalidArgument;
  }
  std::uint8_t period_value = 0;
  std::int8_t period_exponent = 0;
  if (!is_ok(interpolation_period(arm.cycle_period_ns, period_value, period_exponent))) {
    return Status::InvalidArgument;
  }
  const double window = arm.following_error_window * counts_per_joint_radian(joint.scaling);
  if (!(window >= 1.0) || window > 4.0e9) return Status::InvalidArgument;

  *this = CiA402Drive{};
  scaling_ = joint.scaling;
  fd_pdo_ = arm.format == FrameFormat::Fd;
  brs_pdo_ = fd_pdo_ && arm.data_bitrate != 0 && arm.data_bitrate != arm.nominal_bitrate;
  heartbeat_timeout_ms_ = arm.heartbeat_timeout_ms;
  sdo_timeout_ns_ = arm.sdo_timeout_ns;
  boot_timeout_ns_ = arm.boot_timeout_ns;
  status_.node_id = joint.node_id;
  sdo_.reset(joint.node_id);

  const std::uint8_t node = joint.node_id;
  const std::uint32_t rpdo = cob_id(FunctionCode::Rpdo1, node);
  const std::uint32_t tpdo = cob_id(FunctionCode::Tpdo1, node);
  add_read(StepKind::CheckDeviceType, 0x1000);
  add_write(0x1017, 0, 2, arm.heartbeat_period_ms);
  add_pdo(0x1400, 0x1600, rpdo, mapping(cia402::kControlword, 0, 16),
          mapping(cia402::kTargetPosition, 0, 32));
  add_pdo(0x1800, 0x1A00, tpdo, mapping(cia402::kStatusword, 0, 16),
          mapping(cia402::kPositionActual, 0, 32));
  add_write(cia402::kFollowingErrorWindow, 0, 4, static_cast<std::uint32_t>(std::lround(window)));
  add_write(cia402::kFollowingErrorTimeout, 0, 2, arm.following_error_timeout_ms);
  add_write(cia402::kInterpolationPeriod, 1, 1, period_value);
  add_write(cia402::kInterpolationPeriod, 2, 1, static_cast<std::uint8_t>(period_exponent));
  add_write(cia402::kModesOfOperation, 0, 1,
            static_cast<std::uint8_t>(cia402::kCyclicSynchronousPosition));
  add_read(StepKind::ConfirmMode, cia402::kModesOfOperationDisplay);
  add_read(StepKind::ReadPosition, cia402::kPositionActual);
  return Status::Ok;
}

void CiA402Drive::begin(std::int64_t now_ns, CanBus& bus) {
  status_.phase = DrivePhase::WaitingBoot;
  phase_deadline_ns_ = now_ns + boot_timeout_ns_;
  // A refused send shows up as a boot timeout; the reset is repeated until then.
  if (!is_ok(bus.send(nmt_command_frame(NmtCommand::ResetCommunication, status_.node_id)))) {
    phase_deadline_ns_ = now_ns;
  }
}

void CiA402Drive::raise(FaultKind kind, std::int64_t now_ns) {
  if (has_fault()) return;  // the first cause is the one worth reporting
  status_.fault = kind;
  status_.fault_time_ns = now_ns;
}

Status CiA402Drive::on_frame(const CanFrame& frame, std::int64_t now_ns) {
  const std::uint8_t node = status_.node_id;
  if (frame.extended || frame.error) return Status::Ignored;
  if (frame.id == cob_id(FunctionCode::Heartbeat, node)) {
    std::uint8_t from = 0;
    NmtState state = NmtState::BootUp;
    if (const Status s = decode_heartbeat(frame, from, state); !is_ok(s)) return s;
    on_heartbeat(state, now_ns);
    return Status::Ok;
  }
  if (frame.id == cob_id(FunctionCode::Emcy, node)) {
    std::uint8_t from = 0;
    Emcy emcy;
    if (const Status s = decode_emcy(frame, from, emcy); !is_ok(s)) return s;
    status_.emcy_error_register = emcy.error_register;
    if (emcy.code != static_cast<std::uint16_t>(EmcyCode::NoError)) {
      status_.emcy_code = emcy.code;
      raise(FaultKind::Emergency, now_ns);
    }
    return Status::Ok;
  }
  if (frame.id == cob_id(FunctionCode::Tpdo1, node)) {
    if (frame.length != 6 || frame.remote) return Status::Malformed;
    on_tpdo(frame, now_ns);
    return Status::Ok;
  }
  if (frame.id == cob_id(FunctionCode::SdoTx, node)) {
    const Status s = sdo_.on_response(frame);
    return s == Status::Malformed ? s : Status::Ok;
  }
  return Status::Ignored;
}

void CiA402Drive::on_heartbeat(NmtState state, std::int64_t now_ns) {
  status_.last_heartbeat_ns = now_ns;
  status_.nmt_state = state;
  if (status_.phase == DrivePhase::WaitingBoot && state == NmtState::BootUp) {
    status_.phase = DrivePhase::Configuring;
    step_ = 0;
    return;
  }
  if (state == NmtState::Operational) seen_operational_ = true;
  if (status_.phase == DrivePhase::Operational && seen_operational_ &&
      state != NmtState::Operational) {
    raise(FaultKind::LeftOperational, now_ns);
  }
}

void CiA402Drive::on_tpdo(const CanFrame& frame, std::int64_t now_ns) {
  status_.statusword = get_le<std::uint16_t>(frame.data, 0);
  status_.position_counts = get_le<std::int32_t>(frame.data, 2);
  status_.position = to_radians(scaling_, status_.position_counts);
  status_.state = cia402::decode_statusword(status_.statusword);
  status_.feedback_fresh = true;
  const bool faulted =
      status_.state == cia402::State::Fault || status_.state == cia402::State::FaultReactionActive;
  if (faulted && reset_grace_ == 0) raise(FaultKind::FaultState, now_ns);
}

void CiA402Drive::poll(std::int64_t now_ns, CanBus& bus) {
  switch (status_.phase) {
    case DrivePhase::WaitingBoot:
      if (now_ns >= phase_deadline_ns_) {
        raise(FaultKind::BootTimeout, now_ns);
        status_.phase = DrivePhase::Failed;
      }
      break;
    case DrivePhase::Configuring:
      run_script(now_ns, bus);
      break;
    default:
      break;
  }
  if (heartbeat_monitored_ &&
      now_ns - status_.last_heartbeat_ns > std::int64_t{heartbeat_timeout_ms_} * 1'000'000) {
    raise(FaultKind::HeartbeatLost, now_ns);
  }
}

void CiA402Drive::run_script(std::int64_t now_ns, CanBus& bus) {
  sdo_.poll(now_ns, bus);
  switch (sdo_.state()) {
    case SdoTransferState::Idle: {
      const Step& step = steps_[step_];
      SdoRequest request;
      request.kind = step.kind == StepKind::Write ? SdoKind::Download : SdoKind::Upload;
      request.index = step.index;
      request.subindex = step.subindex;
      request.size = step.size;
      request.value = step.value;
      // A refused send leaves the client Failed with TxBufferFull: retried on the next poll.
      if (!is_ok(sdo_.start(request, now_ns, sdo_timeout_ns_, bus))) sdo_.acknowledge();
      break;
    }
    case SdoTransferState::Pending:
      break;
    case SdoTransferState::Done:
      finish_step(now_ns);
      break;
    case SdoTransferState::Failed:
      status_.sdo_abort_code = sdo_.abort_code();
      status_.sdo_index = sdo_.request().index;
      status_.sdo_subindex = sdo_.request().subindex;
      raise(sdo_.result() == Status::Timeout      ? FaultKind::SdoTimeout
            : sdo_.result() == Status::SdoAborted ? FaultKind::SdoAborted
                                                  : FaultKind::SdoProtocol,
            now_ns);
      status_.phase = DrivePhase::Failed;
      break;
  }
}

void CiA402Drive::finish_step(std::int64_t now_ns) {
  const Step& step = steps_[step_];
  const std::uint32_t value = sdo_.value();
  sdo_.acknowledge();
  switch (step.kind) {
    case StepKind::Write:
      if (step.index == 0x1017) {
        heartbeat_monitored_ = step.value != 0;
        status_.last_heartbeat_ns = now_ns;
      }
      break;
    case StepKind::CheckDeviceType:
      if ((value & 0xFFFFU) != (cia402::kServoDeviceType & 0xFFFFU)) {
        raise(FaultKind::WrongDeviceType, now_ns);
        status_.phase = DrivePhase::Failed;
        return;
      }
      break;
    case StepKind::ConfirmMode:
      if (static_cast<std::int8_t>(value & 0xFFU) != cia402::kCyclicSynchronousPosition) {
        if (++mode_polls_ < kModePolls) return;  // ask again on the next poll
        raise(FaultKind::ModeNotConfirmed, now_ns);
        status_.phase = DrivePhase::Failed;
        return;
      }
      break;
    case StepKind::ReadPosition:
      status_.position_counts = static_cast<std::int32_t>(value);
      status_.position = to_radians(scaling_, status_.position_counts);
      target_counts_ = status_.position_counts;
      break;
  }
  if (++step_ == step_count_) status_.phase = DrivePhase::Configured;
}

void CiA402Drive::check_feedback(std::int64_t now_ns, std::uint32_t miss_limit) {
  if (status_.feedback_fresh) {
    status_.feedback_misses = 0;
  } else if (++status_.feedback_misses >= miss_limit) {
    raise(FaultKind::FeedbackLost, now_ns);
  }
  status_.feedback_fresh = false;
  if (reset_grace_ > 0) --reset_grace_;
}

void CiA402Drive::reset_fault() {
  status_.fault = FaultKind::None;
  status_.emcy_code = 0;
  status_.feedback_misses = 0;
  reset_pulse_ = 2;
  reset_grace_ = kResetGraceCycles;
}

Status CiA402Drive::send_rpdo(CanBus& bus, cia402::State goal) {
  std::uint16_t controlword = cia402::encode_command(cia402::command_toward(status_.state, goal));
  if (reset_pulse_ > 0) {
    controlword =
        reset_pulse_ == 2 ? std::uint16_t{0} : cia402::encode_command(cia402::Command::FaultReset);
    --reset_pulse_;
  }
  if (goal != cia402::State::OperationEnabled || status_.state != cia402::State::OperationEnabled) {
    target_counts_ = status_.position_counts;
  }
  CanFrame frame;
  frame.id = cob_id(FunctionCode::Rpdo1, status_.node_id);
  frame.length = 6;
  frame.fd = fd_pdo_;
  frame.bit_rate_switch = brs_pdo_;
  put_le<std::uint16_t>(frame.data, 0, controlword);
  put_le<std::int32_t>(frame.data, 2, target_counts_);
  return bus.send(frame);
}

}  // namespace birp::drivers
