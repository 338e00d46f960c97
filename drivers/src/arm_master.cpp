#include <cmath>
#include <drivers/arm_master.hpp>
#include <drivers/cob_id.hpp>
#include <drivers/nmt.hpp>

namespace birp::drivers {
namespace {

// Frames read per step: enough for a cycle's feedback plus a burst, bounded so that a flood
// cannot hold the cycle (what is left is read next cycle).
constexpr std::size_t kMaxFramesPerStep = 256;

}  // namespace

const char* to_string(ArmPhase phase) {
  switch (phase) {
    case ArmPhase::Idle:
      return "idle";
    case ArmPhase::BringingUp:
      return "bringing up";
    case ArmPhase::BringUpFailed:
      return "bring-up failed";
    case ArmPhase::Ready:
      return "ready";
    case ArmPhase::Enabling:
      return "enabling";
    case ArmPhase::OperationEnabled:
      return "operation enabled";
    case ArmPhase::Disabling:
      return "disabling";
    case ArmPhase::QuickStopping:
      return "quick stopping";
    case ArmPhase::QuickStopped:
      return "quick stopped";
    case ArmPhase::Faulted:
      return "faulted";
    case ArmPhase::Off:
      return "off";
  }
  return "unknown";
}

Status ArmMaster::check(const ArmConfig& config, BusLoad& load) {
  if (config.joint_count == 0 || config.joint_count > kMaxJoints || config.cycle_period_ns <= 0 ||
      config.heartbeat_period_ms == 0 ||
      config.heartbeat_timeout_ms <= config.heartbeat_period_ms || config.sdo_timeout_ns <= 0 ||
      config.boot_timeout_ns <= 0 || config.feedback_miss_limit == 0) {
    return Status::InvalidArgument;
  }
  std::array<bool, 128> used{};
  for (std::size_t i = 0; i < config.joint_count; ++i) {
    const JointConfig& joint = config.joints[i];
    if (!is_valid_node_id(joint.node_id) || used[joint.node_id] ||
        !is_ok(validate(joint.scaling))) {
      return Status::InvalidArgument;
    }
    used[joint.node_id] = true;
  }
  return compute_bus_load(bus_load_config(config), load);
}

Status ArmMaster::start(const ArmConfig& config, std::int64_t now_ns) {
  if (phase_ != ArmPhase::Idle && phase_ != ArmPhase::Off && phase_ != ArmPhase::BringUpFailed) {
    return Status::NotReady;
  }
  BusLoad load;
  if (const Status s = check(config, load); !is_ok(s)) {
    load_ = load;
    return s;
  }
  std::array<CiA402Drive, kMaxJoints> drives{};
  for (std::size_t i = 0; i < config.joint_count; ++i) {
    if (const Status s = drives[i].configure(config.joints[i], config); !is_ok(s)) return s;
  }
  config_ = config;
  load_ = load;
  drives_ = drives;
  joint_of_node_.fill(-1);
  for (std::size_t i = 0; i < config.joint_count; ++i) {
    joint_of_node_[config.joints[i].node_id] = static_cast<std::int8_t>(i);
    drives_[i].begin(now_ns, bus_);
  }
  phase_ = ArmPhase::BringingUp;
  goal_ = cia402::State::SwitchOnDisabled;
  shutting_down_ = false;
  sync_sent_ = false;
  fault_ = {};
  counters_ = {};
  return Status::Ok;
}

bool ArmMaster::send(const CanFrame& frame) {
  if (is_ok(bus_.send(frame))) return true;
  ++counters_.tx_failures;
  tx_failed_ = true;
  return false;
}

void ArmMaster::dispatch(const CanFrame& frame, std::int64_t now_ns) {
  ++counters_.frames;
  if (frame.error) {
    ++counters_.error_frames;
    return;
  }
  // Our drives' frames: EMCY, TPDO1, SDO response, heartbeat; the node ID is the low 7 bits.
  const std::uint32_t function = frame.id & 0x780U;
  const std::uint32_t node = frame.id & 0x7FU;
  const bool ours_by_function =
      function == 0x080U || function == 0x180U || function == 0x580U || function == 0x700U;
  const bool classic_ok = config_.format == FrameFormat::Fd || !frame.fd;
  if (frame.extended || !classic_ok || !ours_by_function || joint_of_node_[node] < 0) {
    ++counters_.foreign;
    return;
  }
  const auto joint = static_cast<std::size_t>(joint_of_node_[node]);
  const Status s = drives_[joint].on_frame(frame, now_ns);
  if (s == Status::Malformed) ++counters_.malformed;
  if (s == Status::Ignored) ++counters_.foreign;
}

void ArmMaster::drain(std::int64_t now_ns) {
  CanFrame frame;
  for (std::size_t n = 0; n < kMaxFramesPerStep && is_ok(bus_.receive(frame, 0)); ++n) {
    dispatch(frame, now_ns);
  }
}

void ArmMaster::collect_faults(std::int64_t now_ns) {
  if (fault_.kind != FaultKind::None) return;
  if (bus_.state() == BusState::BusOff) {
    fault_ = {FaultKind::BusOff, -1, now_ns};
    return;
  }
  for (std::size_t i = 0; i < config_.joint_count; ++i) {
    if (drives_[i].has_fault()) {
      fault_ = {drives_[i].status().fault, static_cast<int>(i), now_ns};
      return;
    }
  }
}

Status ArmMaster::step(std::int64_t now_ns) {
  if (phase_ == ArmPhase::Idle || phase_ == ArmPhase::Off || phase_ == ArmPhase::BringUpFailed) {
    return Status::NotReady;
  }
  tx_failed_ = false;
  drain(now_ns);
  for (std::size_t i = 0; i < config_.joint_count; ++i)
    drives_[i].poll(now_ns, bus_);
  collect_faults(now_ns);
  if (phase_ == ArmPhase::BringingUp) {
    if (fault_.kind != FaultKind::None) {
      phase_ = ArmPhase::BringUpFailed;
      return Status::DriveFault;
    }
    for (std::size_t i = 0; i < config_.joint_count; ++i) {
      if (drives_[i].status().phase != DrivePhase::Configured) return Status::Ok;
    }
    for (std::size_t i = 0; i < config_.joint_count; ++i) {
      if (!send(nmt_command_frame(NmtCommand::Start, drives_[i].status().node_id))) {
        return Status::TxBufferFull;  // the start is repeated next cycle
      }
    }
    for (std::size_t i = 0; i < config_.joint_count; ++i)
      drives_[i].mark_started();
    phase_ = ArmPhase::Ready;
  }
  return run_cycle(now_ns);
}

Status ArmMaster::run_cycle(std::int64_t now_ns) {
  ++counters_.cycles;
  if (sync_sent_) {
    for (std::size_t i = 0; i < config_.joint_count; ++i) {
      drives_[i].check_feedback(now_ns, config_.feedback_miss_limit);
    }
    collect_faults(now_ns);
  }
  const bool faulted = fault_.kind != FaultKind::None;
  for (std::size_t i = 0; i < config_.joint_count; ++i) {
    CiA402Drive& drive = drives_[i];
    // Fault reaction: the faulted drive is held, every other one quick-stopped.
    const cia402::State goal = !faulted            ? goal_
                               : drive.has_fault() ? cia402::State::SwitchOnDisabled
                                                   : cia402::State::QuickStopActive;
    if (!is_ok(drive.send_rpdo(bus_, goal))) {
      ++counters_.tx_failures;
      tx_failed_ = true;
    }
  }
  // A refused SYNC (counted by send) shows up as missing feedback next cycle.
  if (config_.produce_sync) (void)send(sync_frame());
  sync_sent_ = true;
  update_phase();
  if (phase_ == ArmPhase::Faulted) return Status::DriveFault;
  return tx_failed_ ? Status::TxBufferFull : Status::Ok;
}

bool ArmMaster::all_in(cia402::State a, cia402::State b) const {
  for (std::size_t i = 0; i < config_.joint_count; ++i) {
    const cia402::State state = drives_[i].status().state;
    if (state != a && state != b) return false;
  }
  return true;
}

void ArmMaster::update_phase() {
  using cia402::State;
  if (fault_.kind != FaultKind::None) {
    phase_ = ArmPhase::Faulted;
    return;
  }
  switch (goal_) {
    case State::OperationEnabled:
      phase_ = all_in(State::OperationEnabled, State::OperationEnabled) ? ArmPhase::OperationEnabled
                                                                        : ArmPhase::Enabling;
      return;
    case State::QuickStopActive:
      phase_ = all_in(State::QuickStopActive, State::SwitchOnDisabled) ? ArmPhase::QuickStopped
                                                                       : ArmPhase::QuickStopping;
      return;
    default:
      break;
  }
  if (!all_in(State::SwitchOnDisabled, State::SwitchOnDisabled)) {
    phase_ = ArmPhase::Disabling;
    return;
  }
  phase_ = ArmPhase::Ready;
  if (shutting_down_) {
    for (std::size_t i = 0; i < config_.joint_count; ++i) {
      (void)send(nmt_command_frame(NmtCommand::EnterPreOperational, drives_[i].status().node_id));
    }
    phase_ = ArmPhase::Off;
  }
}

bool ArmMaster::in_operation() const {
  switch (phase_) {
    case ArmPhase::Ready:
    case ArmPhase::Enabling:
    case ArmPhase::OperationEnabled:
    case ArmPhase::Disabling:
    case ArmPhase::QuickStopping:
    case ArmPhase::QuickStopped:
      return true;
    default:
      return false;
  }
}

Status ArmMaster::set_targets(std::span<const double> positions) {
  if (phase_ != ArmPhase::OperationEnabled) return Status::NotReady;
  if (positions.size() != config_.joint_count) return Status::InvalidArgument;
  std::array<std::int32_t, kMaxJoints> counts{};
  for (std::size_t i = 0; i < config_.joint_count; ++i) {
    if (!is_ok(to_counts(drives_[i].scaling(), positions[i], counts[i]))) {
      return Status::InvalidArgument;
    }
  }
  for (std::size_t i = 0; i < config_.joint_count; ++i)
    drives_[i].set_target_counts(counts[i]);
  return Status::Ok;
}

Status ArmMaster::enable() {
  if (phase_ != ArmPhase::Ready && phase_ != ArmPhase::QuickStopped) return Status::NotReady;
  goal_ = cia402::State::OperationEnabled;
  return Status::Ok;
}

Status ArmMaster::quick_stop() {
  if (!in_operation()) return Status::NotReady;
  goal_ = cia402::State::QuickStopActive;
  return Status::Ok;
}

Status ArmMaster::disable() {
  if (!in_operation()) return Status::NotReady;
  goal_ = cia402::State::SwitchOnDisabled;
  return Status::Ok;
}

Status ArmMaster::reset_faults() {
  if (phase_ != ArmPhase::Faulted) return Status::NotReady;
  for (std::size_t i = 0; i < config_.joint_count; ++i) {
    const cia402::State state = drives_[i].status().state;
    if (drives_[i].has_fault() || state == cia402::State::Fault) drives_[i].reset_fault();
  }
  fault_ = {};
  goal_ = cia402::State::SwitchOnDisabled;
  phase_ = ArmPhase::Disabling;
  return Status::Ok;
}

Status ArmMaster::shutdown() {
  if (phase_ == ArmPhase::Faulted) {
    // The drives are already held or quick-stopped: leave operational at once.
    for (std::size_t i = 0; i < config_.joint_count; ++i) {
      (void)send(nmt_command_frame(NmtCommand::EnterPreOperational, drives_[i].status().node_id));
    }
    phase_ = ArmPhase::Off;
    return Status::Ok;
  }
  if (!in_operation()) return Status::NotReady;
  goal_ = cia402::State::SwitchOnDisabled;
  shutting_down_ = true;
  return Status::Ok;
}

}  // namespace birp::drivers
