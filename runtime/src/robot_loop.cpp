#include <runtime/robot_loop.hpp>

namespace birp::runtime {

const char* to_string(LoopState state) {
  switch (state) {
    case LoopState::BringingUp:
      return "bringing up";
    case LoopState::Controlling:
      return "controlling";
    case LoopState::Stopping:
      return "stopping after a fault";
    case LoopState::ShuttingDown:
      return "shutting down";
    case LoopState::Done:
      return "done";
  }
  return "?";
}

const char* to_string(LoopFailure failure) {
  switch (failure) {
    case LoopFailure::None:
      return "none";
    case LoopFailure::BringUpFailed:
      return "bring-up failed";
    case LoopFailure::DriveFault:
      return "drive fault";
    case LoopFailure::ControllerStartFailed:
      return "the controller refused to start";
    case LoopFailure::TargetsRefused:
      return "the drive master refused the controller's targets";
  }
  return "?";
}

drivers::Status RobotLoop::start(const LoopSetup& setup, std::int64_t now_ns) {
  // A follower needs its leader's bus; two arms (synergistic, tracking) have none.
  const bool follows = controller_.commands(Arm::Left) != controller_.commands(Arm::Right);
  if (follows != (leader_bus_ != nullptr)) return drivers::Status::InvalidArgument;
  for (const Arm a : {Arm::Left, Arm::Right}) {
    if (setup.arm[index(a)].has_value() != controller_.commands(a))
      return drivers::Status::InvalidArgument;
    drivers::BusLoad load;
    if (setup.arm[index(a)].has_value()) {
      if (const drivers::Status s = drivers::ArmMaster::check(*setup.arm[index(a)], load);
          !is_ok(s)) {
        return s;
      }
    }
  }
  if (leader_bus_ != nullptr) {
    // The classic set's three identifiers and the FD one: base .. base + 3.
    const drivers::CanFilter leader_set{setup.leader_base_id, 0x7FC, false};
    if (setup.leader_base_id % 4 != 0) return drivers::Status::InvalidArgument;
    if (const drivers::Status s = leader_bus_->set_filters({&leader_set, 1}); !is_ok(s)) return s;
    receiver_ = drivers::LeaderPoseReceiver({setup.leader_base_id, 50'000'000});
  }
  for (const Arm a : {Arm::Left, Arm::Right}) {
    driven_[index(a)] = setup.arm[index(a)].has_value();
    enable_requested_[index(a)] = false;
    shutting_down_[index(a)] = false;
    if (!driven_[index(a)]) continue;
    if (const drivers::Status s = arms_[index(a)].start(*setup.arm[index(a)], now_ns); !is_ok(s)) {
      return s;
    }
  }
  log_ = setup.log;
  logged_ = 0;
  unlogged_ = 0;
  cycles_ = 0;
  poses_seen_ = 0;
  statistics_ = {};
  failure_ = LoopFailure::None;
  shutdown_requested_ = false;
  state_ = LoopState::BringingUp;
  return drivers::Status::Ok;
}

bool RobotLoop::any_driven(drivers::ArmPhase phase) const {
  for (const Arm a : {Arm::Left, Arm::Right}) {
    if (driven_[index(a)] && arms_[index(a)].phase() == phase) return true;
  }
  return false;
}

bool RobotLoop::all_driven(drivers::ArmPhase phase) const {
  for (const Arm a : {Arm::Left, Arm::Right}) {
    if (driven_[index(a)] && arms_[index(a)].phase() != phase) return false;
  }
  return true;
}

// Every arm that accepted the shutdown has reached Off.
bool RobotLoop::all_off() const {
  for (const Arm a : {Arm::Left, Arm::Right}) {
    if (shutting_down_[index(a)] && arms_[index(a)].phase() != drivers::ArmPhase::Off) return false;
  }
  return true;
}

// Every driven arm toward Off (from Faulted straight there; otherwise in order). An arm still
// bringing up refuses, as one that failed to: it is no longer stepped, so its drives stay
// pre-operational (its bring-up is abandoned, never finished into operational).
void RobotLoop::shut_down_arms() {
  shutdown_requested_ = true;
  bool any = false;
  for (const Arm a : {Arm::Left, Arm::Right}) {
    shutting_down_[index(a)] = driven_[index(a)] && is_ok(arms_[index(a)].shutdown());
    any = any || shutting_down_[index(a)];
  }
  state_ = any ? LoopState::ShuttingDown : LoopState::Done;
}

void RobotLoop::request_shutdown() {
  if (state_ == LoopState::Done || state_ == LoopState::ShuttingDown) return;
  if (state_ == LoopState::Stopping) {
    stop_cycles_ = 0;  // leave operational at the next cycle
    return;
  }
  shut_down_arms();
}

// A fault on one arm quick-stops both: a synergistic task's other hand must not carry on alone.
void RobotLoop::fail(LoopFailure failure) {
  if (failure_ == LoopFailure::None) failure_ = failure;
  bool stopping = false;
  for (const Arm a : {Arm::Left, Arm::Right}) {
    if (!driven_[index(a)]) continue;
    drivers::ArmMaster& arm = arms_[index(a)];
    const bool stops = arm.phase() == drivers::ArmPhase::Faulted || is_ok(arm.quick_stop());
    stopping = stopping || stops;
  }
  if (stopping) {
    state_ = LoopState::Stopping;
    stop_cycles_ = kStopCycles;
    return;
  }
  request_shutdown();
}

JointFeedback<double, curi::kArmJoints> RobotLoop::feedback(Arm a) const {
  const drivers::ArmMaster& arm = arms_[index(a)];
  JointFeedback<double, curi::kArmJoints> measured;
  measured.valid = arm.joint_count() == curi::kArmJoints;
  for (std::size_t j = 0; measured.valid && j < curi::kArmJoints; ++j)
    measured.position(static_cast<Eigen::Index>(j)) = arm.joint(j).position;
  return measured;
}

void RobotLoop::read_leader(std::int64_t now_ns, CycleRecord& record) {
  drivers::CanFrame frame;
  for (int n = 0; n < kMaxLeaderFramesPerCycle && is_ok(leader_bus_->receive(frame, 0)); ++n)
    (void)receiver_.accept(frame, now_ns);  // Ignored and Malformed are counted by the receiver
  const std::uint64_t poses = receiver_.counters().poses;
  record.leader_fresh = poses != poses_seen_;
  poses_seen_ = poses;
  record.leader = receiver_.latest().pose.position;
}

// Each arm is enabled once every driven arm is configured, so that none waits enabled for the
// other's bring-up; control starts when all of them follow targets.
void RobotLoop::bring_up() {
  for (const Arm a : {Arm::Left, Arm::Right}) {
    const drivers::ArmPhase phase = arms_[index(a)].phase();
    if (driven_[index(a)] && phase != drivers::ArmPhase::Ready &&
        phase != drivers::ArmPhase::Enabling && phase != drivers::ArmPhase::OperationEnabled) {
      return;
    }
  }
  for (const Arm a : {Arm::Left, Arm::Right}) {
    if (driven_[index(a)] && !enable_requested_[index(a)] &&
        arms_[index(a)].phase() == drivers::ArmPhase::Ready) {
      enable_requested_[index(a)] = is_ok(arms_[index(a)].enable());
    }
  }
  if (all_driven(drivers::ArmPhase::OperationEnabled)) state_ = LoopState::Controlling;
}

void RobotLoop::control(std::int64_t now_ns, CycleRecord& record) {
  CycleInput<double, curi::kArmJoints> input;
  input.now = 1e-9 * static_cast<double>(now_ns);
  for (const Arm a : {Arm::Left, Arm::Right}) {
    if (driven_[index(a)]) input.joints[index(a)] = feedback(a);
  }
  if (!controller_.started()) {
    start_status_ = controller_.start(input);
    if (!is_ok(start_status_)) {
      fail(LoopFailure::ControllerStartFailed);
      return;
    }
  }
  if (poses_seen_ > 0) {
    const drivers::LeaderPoseSample& sample = receiver_.latest();
    input.leader.valid = true;
    // The receiver's pose count tells new samples from repeats (the classic sequence wraps at
    // 256, which a long enough gap would alias).
    input.leader.sequence = static_cast<std::uint32_t>(poses_seen_);
    input.leader.stamp = 1e-6 * static_cast<double>(sample.timestamp_us);
    input.leader.received = 1e-9 * static_cast<double>(sample.arrival_ns);
    input.leader.position =
        Vec<double, 3>(sample.pose.position[0], sample.pose.position[1], sample.pose.position[2]);
  }
  const CycleOutput<double, 3, curi::kArmJoints> out = controller_.cycle(input);
  statistics_.add_status(out.status);
  statistics_.add_compute(out.compute_ns);
  record.phase = out.phase;
  record.status = out.status;
  record.compute_ns = static_cast<std::uint32_t>(out.compute_ns);
  bool refused = false;
  for (const Arm a : {Arm::Left, Arm::Right}) {
    if (!driven_[index(a)]) continue;
    const ArmCommand<double, 3, curi::kArmJoints>& command = out.arm[index(a)];
    ArmRecord& arm = record.arm[index(a)];
    for (std::size_t i = 0; i < 6; ++i)
      arm.reference[i] = command.reference(static_cast<Eigen::Index>(i));
    for (std::size_t i = 0; i < 3; ++i)
      arm.commanded[i] = command.commanded(static_cast<Eigen::Index>(i));
    for (std::size_t j = 0; j < curi::kArmJoints; ++j)
      targets_[index(a)][j] = command.joint_targets(static_cast<Eigen::Index>(j));
    refused = refused || !is_ok(arms_[index(a)].set_targets(targets_[index(a)]));
  }
  if (refused) fail(LoopFailure::TargetsRefused);
}

void RobotLoop::record_arms(CycleRecord& record) const {
  for (const Arm a : {Arm::Left, Arm::Right}) {
    if (!driven_[index(a)]) continue;
    const drivers::ArmMaster& master = arms_[index(a)];
    ArmRecord& arm = record.arm[index(a)];
    arm.phase = master.phase();
    for (std::size_t j = 0; j < master.joint_count() && j < curi::kArmJoints; ++j)
      arm.measured[j] = master.joint(j).position;
    arm.targets = record.status == CycleStatus::NotStarted ? arm.measured : targets_[index(a)];
  }
}

void RobotLoop::cycle(std::int64_t now_ns) {
  if (state_ == LoopState::Done) return;
  const std::int64_t begin = clock_();
  CycleRecord record;
  record.time_ns = now_ns;
  if (leader_bus_ != nullptr) read_leader(now_ns, record);
  if (any_driven(drivers::ArmPhase::Faulted) && state_ != LoopState::Stopping) {
    fail(LoopFailure::DriveFault);
  } else if (any_driven(drivers::ArmPhase::BringUpFailed)) {
    if (failure_ == LoopFailure::None) failure_ = LoopFailure::BringUpFailed;
    request_shutdown();  // the other arm, if it came up
  }
  switch (state_) {
    case LoopState::BringingUp:
      bring_up();
      break;
    case LoopState::Controlling:
      if (all_driven(drivers::ArmPhase::OperationEnabled)) {
        control(now_ns, record);
      } else {
        fail(LoopFailure::DriveFault);  // left operation without being asked to
      }
      break;
    case LoopState::Stopping:
      if (stop_cycles_-- <= 0) shut_down_arms();
      break;
    case LoopState::ShuttingDown:
    case LoopState::Done:
      break;
  }
  if (state_ != LoopState::Done) {
    for (const Arm a : {Arm::Left, Arm::Right}) {
      const bool steps = shutdown_requested_ ? shutting_down_[index(a)] : driven_[index(a)];
      if (steps) (void)arms_[index(a)].step(now_ns);  // its status shows in phase()
    }
  }
  if (state_ == LoopState::ShuttingDown && all_off()) state_ = LoopState::Done;
  ++cycles_;
  record_arms(record);
  record.loop_ns = static_cast<std::uint32_t>(clock_() - begin);
  statistics_.add_loop(record.loop_ns);
  if (logged_ < log_.size()) {
    log_[logged_++] = record;
  } else {
    ++unlogged_;
  }
}

}  // namespace birp::runtime
