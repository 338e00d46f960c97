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

drivers::Status RobotLoop::start(const drivers::ArmConfig& arm_config, Arm follower,
                                 std::uint32_t leader_base_id, std::span<CycleRecord> log,
                                 std::int64_t now_ns) {
  // The classic set's three identifiers and the FD one: base .. base + 3.
  const drivers::CanFilter leader_set{leader_base_id, 0x7FC, false};
  if (leader_base_id % 4 != 0) return drivers::Status::InvalidArgument;
  if (const drivers::Status s = leader_bus_.set_filters({&leader_set, 1}); !is_ok(s)) return s;
  receiver_ = drivers::LeaderPoseReceiver({leader_base_id, 50'000'000});
  if (const drivers::Status s = arm_.start(arm_config, now_ns); !is_ok(s)) return s;
  follower_ = follower;
  log_ = log;
  logged_ = 0;
  unlogged_ = 0;
  cycles_ = 0;
  poses_seen_ = 0;
  statistics_ = {};
  failure_ = LoopFailure::None;
  enable_requested_ = false;
  state_ = LoopState::BringingUp;
  return drivers::Status::Ok;
}

void RobotLoop::request_shutdown() {
  if (state_ == LoopState::Done || state_ == LoopState::ShuttingDown) return;
  if (state_ == LoopState::Stopping) {
    stop_cycles_ = 0;  // leave operational at the next cycle
    return;
  }
  state_ = is_ok(arm_.shutdown()) ? LoopState::ShuttingDown : LoopState::Done;
}

void RobotLoop::fail(LoopFailure failure) {
  if (failure_ == LoopFailure::None) failure_ = failure;
  if (arm_.phase() == drivers::ArmPhase::Faulted || is_ok(arm_.quick_stop())) {
    state_ = LoopState::Stopping;
    stop_cycles_ = kStopCycles;
    return;
  }
  request_shutdown();
}

JointFeedback<double, curi::kArmJoints> RobotLoop::feedback() const {
  JointFeedback<double, curi::kArmJoints> measured;
  measured.valid = arm_.joint_count() == curi::kArmJoints;
  for (std::size_t j = 0; measured.valid && j < curi::kArmJoints; ++j)
    measured.position(static_cast<Eigen::Index>(j)) = arm_.joint(j).position;
  return measured;
}

void RobotLoop::read_leader(std::int64_t now_ns, CycleRecord& record) {
  drivers::CanFrame frame;
  for (int n = 0; n < kMaxLeaderFramesPerCycle && is_ok(leader_bus_.receive(frame, 0)); ++n)
    (void)receiver_.accept(frame, now_ns);  // Ignored and Malformed are counted by the receiver
  const std::uint64_t poses = receiver_.counters().poses;
  record.leader_fresh = poses != poses_seen_;
  poses_seen_ = poses;
  record.leader = receiver_.latest().pose.position;
}

void RobotLoop::control(std::int64_t now_ns, CycleRecord& record) {
  CycleInput<double, curi::kArmJoints> input;
  input.now = 1e-9 * static_cast<double>(now_ns);
  input.joints[index(follower_)] = feedback();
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
  const ArmCommand<double, 3, curi::kArmJoints>& command = out.arm[index(follower_)];
  record.phase = out.phase;
  record.status = out.status;
  record.compute_ns = static_cast<std::uint32_t>(out.compute_ns);
  for (std::size_t i = 0; i < 6; ++i)
    record.reference[i] = command.reference(static_cast<Eigen::Index>(i));
  for (std::size_t i = 0; i < 3; ++i)
    record.commanded[i] = command.commanded(static_cast<Eigen::Index>(i));
  for (std::size_t j = 0; j < curi::kArmJoints; ++j)
    targets_[j] = command.joint_targets(static_cast<Eigen::Index>(j));
  if (!is_ok(arm_.set_targets(targets_))) fail(LoopFailure::TargetsRefused);
}

void RobotLoop::cycle(std::int64_t now_ns) {
  if (state_ == LoopState::Done) return;
  const std::int64_t begin = clock_();
  CycleRecord record;
  record.time_ns = now_ns;
  read_leader(now_ns, record);
  const drivers::ArmPhase phase = arm_.phase();
  if (phase == drivers::ArmPhase::Faulted && state_ != LoopState::Stopping) {
    fail(LoopFailure::DriveFault);
  } else if (phase == drivers::ArmPhase::BringUpFailed) {
    if (failure_ == LoopFailure::None) failure_ = LoopFailure::BringUpFailed;
    state_ = LoopState::Done;
  }
  switch (state_) {
    case LoopState::BringingUp:
      if (phase == drivers::ArmPhase::Ready && !enable_requested_)
        enable_requested_ = is_ok(arm_.enable());
      if (phase == drivers::ArmPhase::OperationEnabled) state_ = LoopState::Controlling;
      break;
    case LoopState::Controlling:
      if (phase == drivers::ArmPhase::OperationEnabled) {
        control(now_ns, record);
      } else {
        fail(LoopFailure::DriveFault);  // left operation without being asked to
      }
      break;
    case LoopState::Stopping:
      if (stop_cycles_-- <= 0) {
        (void)arm_.shutdown();  // from Faulted straight to Off; otherwise in order
        state_ = arm_.phase() == drivers::ArmPhase::Off ? LoopState::Done : LoopState::ShuttingDown;
      }
      break;
    case LoopState::ShuttingDown:
    case LoopState::Done:
      break;
  }
  if (state_ != LoopState::Done) (void)arm_.step(now_ns);  // its status shows in phase()
  if (state_ == LoopState::ShuttingDown && arm_.phase() == drivers::ArmPhase::Off)
    state_ = LoopState::Done;
  ++cycles_;
  record.arm_phase = arm_.phase();
  for (std::size_t j = 0; j < arm_.joint_count() && j < curi::kArmJoints; ++j)
    record.measured[j] = arm_.joint(j).position;
  if (record.status == CycleStatus::NotStarted)
    record.targets = record.measured;
  else
    record.targets = targets_;
  record.loop_ns = static_cast<std::uint32_t>(clock_() - begin);
  statistics_.add_loop(record.loop_ns);
  if (logged_ < log_.size()) {
    log_[logged_++] = record;
  } else {
    ++unlogged_;
  }
}

}  // namespace birp::runtime
