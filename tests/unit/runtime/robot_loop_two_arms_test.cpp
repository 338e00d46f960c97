// The robot loop driving both arms (synergistic), each arm's simulated drives on a bus of its
// own, cycled in lock step with the controller on the golden model.
#include <array>
#include <drivers/simulated_arm.hpp>
#include <memory>
#include <runtime/robot_loop.hpp>
#include <runtime/run_outcome.hpp>
#include <utility>
#include <vector>

#include "../../support/allocation_counter.hpp"
#include "../../support/curi_simulated_arm.hpp"
#include "../../support/memory_can_bus.hpp"
#include "controller_fixture.hpp"
#include "robot_loop_rig.hpp"

namespace birp::runtime {
namespace {

using drivers::ArmPhase;
using testing::g_now;

// One arm's bus: the master's endpoint and the simulated drives'.
struct ArmBench {
  explicit ArmBench(Arm a, drivers::InjectedFault fault = drivers::InjectedFault::None,
                    std::size_t fault_joint = 0, std::uint32_t after_syncs = 0) {
    config = birp::testing::curi_simulated_arm();
    const Vec<double, 7> ready = curi_ready_posture(a);
    for (std::size_t j = 0; j < 7; ++j)
      config.joints[j].initial_position = ready(static_cast<Eigen::Index>(j));
    config.faults[fault_joint] = {fault, after_syncs};
    power_on();
  }
  void power_on() { EXPECT_EQ(sim.power_on(config, g_now), drivers::Status::Ok); }
  // The drives take the master's frames and answer, unless switched off (frames lost).
  void answer() {
    drivers::CanFrame frame;
    while (is_ok(sim_bus.receive(frame, 0))) {
      if (powered) sim.on_frame(frame, g_now);
    }
    if (powered) sim.poll(g_now);
  }

  drivers::SimulatedArmConfig config;
  bool powered = true;
  birp::testing::MemoryCanBus::Network network;
  birp::testing::MemoryCanBus master_bus{network};
  birp::testing::MemoryCanBus sim_bus{network};
  drivers::SimulatedArm sim{sim_bus};
};

struct TwoArmRig {
  explicit TwoArmRig(std::unique_ptr<ArmBench> right_bench = std::make_unique<ArmBench>(Arm::Right))
      : right(std::move(right_bench)) {
    fixture.config.mode = ControlMode::Synergistic;
    fixture.config.coordination = OnlineCoordination::RelativeFrames;
    fixture.config.control_period = 0.004;
    EXPECT_EQ(fixture.configure(testing::golden_blob()).status, Status::Ok);
    config.cycle_period_ns = 4'000'000;
    loop = std::make_unique<RobotLoop>(
        *fixture.controller, ArmBuses{left->master_bus, right->master_bus}, testing::test_clock);
  }

  [[nodiscard]] LoopSetup setup() {
    LoopSetup s;
    s.arm = {config, config};
    s.log = log;
    return s;
  }
  void cycle() {
    g_now += config.cycle_period_ns;
    loop->cycle(g_now);
    left->answer();
    right->answer();
  }
  bool run_until(LoopState state, int max_cycles) {
    for (int i = 0; i < max_cycles && loop->state() != state; ++i)
      cycle();
    return loop->state() == state;
  }

  testing::CuriControllerFixture fixture;
  std::unique_ptr<ArmBench> left = std::make_unique<ArmBench>(Arm::Left);
  std::unique_ptr<ArmBench> right;
  drivers::ArmConfig config = drivers::curi_arm_config();
  std::unique_ptr<RobotLoop> loop;
  std::vector<CycleRecord> log = std::vector<CycleRecord>(5'000);
};

TEST(RobotLoopTwoArms, BringsBothUpControlsBothAndShutsBothDownWithoutAllocatingInTheCycle) {
  auto rig = std::make_unique<TwoArmRig>();
  ASSERT_EQ(rig->loop->start(rig->setup(), g_now), drivers::Status::Ok);
  EXPECT_FALSE(rig->loop->has_leader());
  ASSERT_TRUE(rig->run_until(LoopState::Controlling, 2000)) << to_string(rig->loop->state());
  for (const Arm a : {Arm::Left, Arm::Right})
    EXPECT_EQ(rig->loop->arm(a).phase(), ArmPhase::OperationEnabled);
  constexpr int kCycles = 2000;
  {
    const birp::testing::AllocationScope scope;
    for (int k = 0; k < kCycles; ++k)
      rig->cycle();
    EXPECT_EQ(scope.allocations(), 0U);
  }
  ASSERT_EQ(rig->loop->state(), LoopState::Controlling) << to_string(rig->loop->failure());
  EXPECT_EQ(rig->loop->statistics().samples(), static_cast<std::uint64_t>(kCycles));
  // Synergistic needs no leader: every cycle tracked (or finished), none waited.
  EXPECT_EQ(rig->loop->statistics().count(CycleStatus::WaitingForLeader), 0U);
  // Each arm's drives followed their own targets, and the two arms' targets differ.
  const CycleRecord& last = rig->log[rig->loop->logged() - 1];
  for (const Arm a : {Arm::Left, Arm::Right}) {
    const ArmRecord& arm = last.arm[index(a)];
    EXPECT_EQ(arm.phase, ArmPhase::OperationEnabled);
    for (std::size_t j = 0; j < 7; ++j)
      EXPECT_NEAR(arm.measured[j], arm.targets[j], 0.01)
          << (a == Arm::Left ? "left" : "right") << " joint " << j + 1;
  }
  EXPECT_NE(last.arm[0].targets, last.arm[1].targets);
  rig->loop->request_shutdown();
  ASSERT_TRUE(rig->run_until(LoopState::Done, 500));
  EXPECT_EQ(rig->loop->failure(), LoopFailure::None);
  for (const Arm a : {Arm::Left, Arm::Right})
    EXPECT_EQ(rig->loop->arm(a).phase(), ArmPhase::Off);
}

// An arm that comes up later (its drives boot once the other arm is configured): neither arm is
// enabled before both are configured, and then both are.
TEST(RobotLoopTwoArms, NeitherArmIsEnabledBeforeBothAreConfigured) {
  auto rig = std::make_unique<TwoArmRig>();
  rig->right->powered = false;  // its boot-ups gone, the master's reset lost on its drives
  drivers::CanFrame frame;
  while (is_ok(rig->right->master_bus.receive(frame, 0))) {
  }
  ASSERT_EQ(rig->loop->start(rig->setup(), g_now), drivers::Status::Ok);
  for (int k = 0; k < 2000 && rig->loop->arm(Arm::Left).phase() != ArmPhase::Ready; ++k)
    rig->cycle();
  ASSERT_EQ(rig->loop->arm(Arm::Left).phase(), ArmPhase::Ready);
  for (int k = 0; k < 50; ++k) {  // the left arm configured, the right one silent: it waits
    rig->cycle();
    ASSERT_EQ(rig->loop->arm(Arm::Left).phase(), ArmPhase::Ready) << k;
  }
  rig->right->powered = true;  // the right arm's drives boot
  rig->right->power_on();
  bool left_enabled_alone = false;
  for (int k = 0; k < 2000 && rig->loop->state() != LoopState::Controlling; ++k) {
    rig->cycle();
    const ArmPhase left = rig->loop->arm(Arm::Left).phase();
    const ArmPhase right = rig->loop->arm(Arm::Right).phase();
    left_enabled_alone =
        left_enabled_alone || ((left == ArmPhase::Enabling || left == ArmPhase::OperationEnabled) &&
                               right == ArmPhase::BringingUp);
  }
  EXPECT_FALSE(left_enabled_alone);
  ASSERT_EQ(rig->loop->state(), LoopState::Controlling) << to_string(rig->loop->failure());
  for (const Arm a : {Arm::Left, Arm::Right})
    EXPECT_EQ(rig->loop->arm(a).phase(), ArmPhase::OperationEnabled);
}

// Stopped while both arms still come up: both are left alone, not stepped into operation.
TEST(RobotLoopTwoArms, AShutdownDuringTheBringUpLeavesBothArmsOutOfOperation) {
  auto rig = std::make_unique<TwoArmRig>();
  ASSERT_EQ(rig->loop->start(rig->setup(), g_now), drivers::Status::Ok);
  rig->cycle();
  ASSERT_EQ(rig->loop->arm(Arm::Left).phase(), ArmPhase::BringingUp);
  rig->loop->request_shutdown();
  EXPECT_EQ(rig->loop->state(), LoopState::Done);
  for (int k = 0; k < 500; ++k)
    rig->cycle();
  for (const Arm a : {Arm::Left, Arm::Right})
    EXPECT_EQ(rig->loop->arm(a).phase(), ArmPhase::BringingUp) << "stepped after the shutdown";
}

// The box is held by both hands: one arm's fault must stop the other too.
TEST(RobotLoopTwoArms, AFaultOnOneArmQuickStopsTheOther) {
  auto rig = std::make_unique<TwoArmRig>(
      std::make_unique<ArmBench>(Arm::Right, drivers::InjectedFault::Emergency, 3, 300));
  ASSERT_EQ(rig->loop->start(rig->setup(), g_now), drivers::Status::Ok);
  ASSERT_TRUE(rig->run_until(LoopState::Done, 5000)) << to_string(rig->loop->state());
  EXPECT_EQ(rig->loop->failure(), LoopFailure::DriveFault);
  EXPECT_EQ(rig->loop->arm(Arm::Right).fault().joint, 3);
  EXPECT_EQ(rig->loop->arm(Arm::Left).fault().kind, drivers::FaultKind::None);
  bool left_quick_stopped = false;
  for (std::size_t k = 0; k < rig->loop->logged(); ++k) {
    const ArmPhase left = rig->log[k].arm[index(Arm::Left)].phase;
    left_quick_stopped =
        left_quick_stopped || left == ArmPhase::QuickStopping || left == ArmPhase::QuickStopped;
  }
  EXPECT_TRUE(left_quick_stopped) << "the left arm went on while the right one faulted";
  for (const Arm a : {Arm::Left, Arm::Right})
    EXPECT_EQ(rig->loop->arm(a).phase(), ArmPhase::Off);
  EXPECT_EQ(assess_run(*rig->loop, StopCause::None).outcome, RunOutcome::Failed);
}

// One arm that cannot come up: the other one is not left configured and operational.
TEST(RobotLoopTwoArms, AnArmThatFailsToComeUpTakesTheOtherDownToo) {
  auto rig = std::make_unique<TwoArmRig>(
      std::make_unique<ArmBench>(Arm::Right, drivers::InjectedFault::RefuseMode, 1));
  ASSERT_EQ(rig->loop->start(rig->setup(), g_now), drivers::Status::Ok);
  ASSERT_TRUE(rig->run_until(LoopState::Done, 20'000)) << to_string(rig->loop->state());
  EXPECT_EQ(rig->loop->failure(), LoopFailure::BringUpFailed);
  EXPECT_EQ(rig->loop->arm(Arm::Right).phase(), ArmPhase::BringUpFailed);
  // The left arm had come up (Ready) before the right one's drive refused the mode: it was
  // shut down in order.
  bool left_came_up = false;
  for (std::size_t k = 0; k < rig->loop->logged(); ++k)
    left_came_up = left_came_up || rig->log[k].arm[index(Arm::Left)].phase == ArmPhase::Ready;
  EXPECT_TRUE(left_came_up);
  EXPECT_EQ(rig->loop->arm(Arm::Left).phase(), ArmPhase::Off);
  EXPECT_EQ(rig->loop->statistics().samples(), 0U);  // the controller never ran
}

// The loop drives exactly the arms the controller commands, with a leader bus exactly when one
// arm follows.
TEST(RobotLoopTwoArms, RefusesArmsOrABusThatAreNotTheControllers) {
  auto rig = std::make_unique<TwoArmRig>();
  LoopSetup left_only = rig->setup();
  left_only.arm[index(Arm::Right)].reset();
  EXPECT_EQ(rig->loop->start(left_only, g_now), drivers::Status::InvalidArgument);
  rig->loop->cycle(g_now + 4'000'000);  // nothing was started: no frame goes to either arm
  drivers::CanFrame frame;
  EXPECT_NE(rig->left->sim_bus.receive(frame, 0), drivers::Status::Ok);
  EXPECT_NE(rig->right->sim_bus.receive(frame, 0), drivers::Status::Ok);
  // A leader-follower controller on a loop without a leader bus.
  testing::CuriControllerFixture follower;
  ASSERT_EQ(follower.configure(testing::golden_blob()).status, Status::Ok);
  RobotLoop no_leader(*follower.controller, ArmBuses{rig->left->master_bus, rig->right->master_bus},
                      testing::test_clock);
  LoopSetup one_arm;
  one_arm.arm[index(Arm::Left)] = rig->config;
  EXPECT_EQ(no_leader.start(one_arm, g_now), drivers::Status::InvalidArgument);
  // The synergistic controller on a loop with one.
  RobotLoop with_leader(*rig->fixture.controller, rig->left->master_bus, rig->right->master_bus,
                        testing::test_clock);
  EXPECT_EQ(with_leader.start(rig->setup(), g_now), drivers::Status::InvalidArgument);
}

}  // namespace
}  // namespace birp::runtime
