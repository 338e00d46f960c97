// The ArmMaster against birp-sim-arm over SocketCAN, with can-utils as independent witnesses.
#include <csignal>
#include <cstdio>
#include <cstdlib>
#include <drivers/bcm_sync_producer.hpp>
#include <drivers/emcy.hpp>
#include <fstream>

#include "arm_rig_vcan.hpp"
#include "candump_recording.hpp"

namespace birp::drivers {
namespace {

using testing::ArmOnVcan;
using testing::ChildProcess;
using testing::output_path;
using testing::start_recording;

TEST_F(ArmOnVcan, BringsUpStreamsAndShutsDownRecordedByCandump) {
  ChildProcess candump;
  // The recording goes to local storage (in the VM a tmpfs): a slow shared folder would make
  // candump drop frames.
  const std::string log = testing::local_path("arm_stream.candump.log");
  start_recording(candump, bus_, interface_, log);
  start_sim();
  bring_up_and_enable();
  constexpr int kCycles = 3000;
  std::vector<std::array<std::int32_t, 7>> sent(
      static_cast<std::size_t>(kCycles));  // for the check of the recording
  for (int k = 0; k < kCycles; ++k) {
    const std::array<double, 7> q = wave(k);
    ASSERT_EQ(master_.set_targets(q), Status::Ok);
    ASSERT_EQ(cycle(), Status::Ok) << "cycle " << k << ": " << describe();
    for (std::size_t j = 0; j < 7; ++j) {
      ASSERT_EQ(to_counts(config_.joints[j].scaling, q[j], sent[static_cast<std::size_t>(k)][j]),
                Status::Ok);
    }
  }
  const std::string targets_path = output_path("arm_stream.targets.csv");
  std::ofstream targets(targets_path);
  targets << "cycle,node,target_counts\n";
  for (std::size_t k = 0; k < sent.size(); ++k) {
    for (std::size_t j = 0; j < 7; ++j)
      targets << k << "," << j + 1 << "," << sent[k][j] << "\n";
  }
  targets.close();
  ASSERT_EQ(master_.shutdown(), Status::Ok);
  ASSERT_TRUE(run_until(ArmPhase::Off, 200));
  const std::uint64_t syncs = master_.counters().cycles;
  EXPECT_EQ(master_.counters().malformed, 0U);
  EXPECT_EQ(master_.counters().tx_failures, 0U);
  testing::stop_recording(candump, bus_, log);
  const std::string command = std::string("/usr/bin/python3 ") + BIRP_VCAN_SOURCE_DIR +
                              "/check_candump.py --log " + log + " --targets " + targets_path +
                              " --nodes 7 --syncs " + std::to_string(syncs);
  EXPECT_EQ(std::system(command.c_str()), 0) << command;
  EXPECT_EQ(std::system(("cp " + log + " " + output_path("")).c_str()), 0);  // for inspection
}

TEST_F(ArmOnVcan, HeartbeatLossFaultsTheDriveWithinThreePeriodsAndQuickStopsTheOthers) {
  start_sim({"--fault", "heartbeat-stop:3@300"});
  bring_up_and_enable();
  std::int64_t last_heartbeat = 0;
  for (int k = 0; k < 2000 && master_.phase() == ArmPhase::OperationEnabled; ++k) {
    last_heartbeat = master_.joint(2).last_heartbeat_ns;
    ASSERT_EQ(master_.set_targets(wave(k)), Status::Ok);
    (void)cycle();
  }
  ASSERT_EQ(master_.phase(), ArmPhase::Faulted) << describe();
  EXPECT_EQ(master_.fault().kind, FaultKind::HeartbeatLost) << describe();
  EXPECT_EQ(master_.fault().joint, 2);
  const std::int64_t period = std::int64_t{config_.heartbeat_period_ms} * 1'000'000;
  EXPECT_LE(master_.fault().time_ns - last_heartbeat, 3 * period);
  EXPECT_GT(master_.fault().time_ns - last_heartbeat, period);
  for (int k = 0; k < 25; ++k)
    (void)cycle();
  for (std::size_t j = 0; j < 7; ++j) {
    if (j != 2) {
      EXPECT_EQ(master_.joint(j).state, cia402::State::QuickStopActive) << j;
    }
  }
}

TEST_F(ArmOnVcan, EmergencyFaultsThatDriveAndQuickStopsTheOthers) {
  start_sim({"--fault", "emcy:4@300"});
  bring_up_and_enable();
  (void)stream(2000);
  ASSERT_EQ(master_.phase(), ArmPhase::Faulted) << describe();
  EXPECT_EQ(master_.fault().kind, FaultKind::Emergency) << describe();
  EXPECT_EQ(master_.fault().joint, 3);
  EXPECT_EQ(master_.joint(3).emcy_code, static_cast<std::uint16_t>(EmcyCode::Overcurrent));
  for (int k = 0; k < 25; ++k)
    (void)cycle();
  for (std::size_t j = 0; j < 7; ++j) {
    const cia402::State expected = j == 3 ? cia402::State::Fault : cia402::State::QuickStopActive;
    EXPECT_EQ(master_.joint(j).state, expected) << j;
  }
  ASSERT_EQ(master_.reset_faults(), Status::Ok);
  EXPECT_TRUE(run_until(ArmPhase::Ready, 200)) << to_string(master_.phase());
}

TEST_F(ArmOnVcan, AFloodOfForeignAndMalformedFramesIsCountedAndIgnored) {
  start_sim();
  bring_up_and_enable();
  // cangen floods: random extended identifiers, another node's TPDO (foreign); our drives'
  // TPDO, heartbeat and SDO answer identifiers with wrong lengths (malformed).
  struct Flood {
    std::vector<std::string> args;
    std::uint64_t foreign;
    std::uint64_t malformed;
  };
  const std::vector<Flood> floods{{{"-e", "-n", "400"}, 400, 0},
                                  {{"-I", "1D0", "-L", "6", "-n", "300"}, 300, 0},
                                  {{"-I", "183", "-L", "3", "-n", "300"}, 0, 300},
                                  {{"-I", "705", "-L", "2", "-n", "300"}, 0, 300},
                                  {{"-I", "582", "-L", "5", "-n", "300"}, 0, 300}};
  std::vector<ChildProcess> cangens(floods.size());
  std::uint64_t foreign = 0;
  std::uint64_t malformed = 0;
  for (std::size_t f = 0; f < floods.size(); ++f) {
    std::vector<std::string> argv{"cangen", interface_, "-g", "1", "-p", "10"};
    argv.insert(argv.end(), floods[f].args.begin(), floods[f].args.end());
    ASSERT_TRUE(cangens[f].start(argv));
    foreign += floods[f].foreign;
    malformed += floods[f].malformed;
  }
  int k = 0;
  for (bool busy = true; busy && k < 20000; ++k) {
    ASSERT_EQ(master_.set_targets(wave(k)), Status::Ok);
    ASSERT_EQ(cycle(), Status::Ok) << to_string(master_.phase());
    busy = false;
    for (ChildProcess& c : cangens)
      busy = busy || c.running();
  }
  for (ChildProcess& c : cangens)
    EXPECT_EQ(c.wait(), 0);
  for (int extra = 0; extra < 50; ++extra, ++k) {
    ASSERT_EQ(master_.set_targets(wave(k)), Status::Ok);
    ASSERT_EQ(cycle(), Status::Ok);
  }
  EXPECT_EQ(master_.phase(), ArmPhase::OperationEnabled);
  const BusCounters bus = bus_.counters();
  if (bus.rx_overflow == 0) {
    EXPECT_EQ(master_.counters().foreign, foreign);
    EXPECT_EQ(master_.counters().malformed, malformed);
  } else {  // the kernel dropped some: all that came were counted, none more
    EXPECT_LE(master_.counters().foreign + master_.counters().malformed, foreign + malformed);
  }
  EXPECT_TRUE(sim_.running()) << "birp-sim-arm died in the flood";
}

// Foreign frames at the full rate of a classic 1 Mbit/s bus (8000 frames/s, vcan itself has no
// rate) for a second: 32 sent in a burst before each 4 ms cycle, from a socket of their own. Every
// one is counted and ignored, every cycle of the arm's tracking is Ok.
TEST_F(ArmOnVcan, AFloodAtAClassicBusFullRateIsCountedWhileTheArmTracks) {
  start_sim();
  bring_up_and_enable();
  SocketCanBus flood = testing::open_vcan();
  constexpr int kCycles = 250;
  constexpr int kPerCycle = 32;
  CanFrame frame;
  frame.extended = true;
  frame.length = 8;
  int k = 0;
  for (; k < kCycles; ++k) {
    for (int i = 0; i < kPerCycle; ++i) {
      frame.id = static_cast<std::uint32_t>(0x1000000 + k * kPerCycle + i);
      frame.data[0] = static_cast<std::uint8_t>(i);
      ASSERT_EQ(flood.send(frame), Status::Ok) << "cycle " << k;
    }
    ASSERT_EQ(master_.set_targets(wave(k)), Status::Ok);
    ASSERT_EQ(cycle(), Status::Ok) << "cycle " << k << ": " << describe();
  }
  for (int extra = 0; extra < 50; ++extra, ++k) {
    ASSERT_EQ(master_.set_targets(wave(k)), Status::Ok);
    ASSERT_EQ(cycle(), Status::Ok) << describe();
  }
  EXPECT_EQ(master_.phase(), ArmPhase::OperationEnabled);
  constexpr std::uint64_t kSent = std::uint64_t{kCycles} * kPerCycle;
  if (bus_.counters().rx_overflow == 0) {
    EXPECT_EQ(master_.counters().foreign, kSent);
  } else {  // the kernel dropped some: all that came were counted, none more
    EXPECT_LE(master_.counters().foreign, kSent);
  }
  EXPECT_EQ(master_.counters().malformed, 0U);
  EXPECT_TRUE(sim_.running()) << "birp-sim-arm died in the flood";
}

// Bus-off faults the arm; once the controller reports its restart the fault can be reset, but the
// arm never resumes by itself.
TEST_F(ArmOnVcan, BusOffFromTheControllerIsReportedAndResetOnceTheBusIsBack) {
  start_sim();
  bring_up_and_enable();
  (void)stream(50);
  // A controller's bus-off report, as a CAN driver delivers it (CAN_ERR_FLAG | CAN_ERR_BUSOFF).
  ChildProcess cansend;
  ASSERT_TRUE(cansend.start({"cansend", interface_, "20000040#0000000000000000"}));
  EXPECT_EQ(cansend.wait(), 0);
  (void)stream(100);
  ASSERT_EQ(master_.phase(), ArmPhase::Faulted) << describe();
  EXPECT_EQ(master_.fault().kind, FaultKind::BusOff);
  EXPECT_EQ(master_.fault().joint, -1);
  EXPECT_EQ(bus_.state(), BusState::BusOff);
  // While the bus is off a reset cannot clear the fault: it is raised again at once.
  ASSERT_EQ(master_.reset_faults(), Status::Ok);
  for (int k = 0; k < 25; ++k)
    (void)cycle();
  ASSERT_EQ(master_.phase(), ArmPhase::Faulted) << describe();
  // The controller restarted (CAN_ERR_FLAG | CAN_ERR_RESTARTED): still faulted until reset.
  ChildProcess restarted;
  ASSERT_TRUE(restarted.start({"cansend", interface_, "20000100#0000000000000000"}));
  EXPECT_EQ(restarted.wait(), 0);
  for (int k = 0; k < 50; ++k)
    (void)cycle();
  EXPECT_EQ(bus_.state(), BusState::ErrorActive);
  ASSERT_EQ(master_.phase(), ArmPhase::Faulted) << describe();
  reset_enable_and_stream();
}

// The drives lose power (birp-sim-arm killed) and come back (started again): the arm faults
// within the feedback or heartbeat limit, stays faulted when they return (a reset cannot bring
// back drives that rebooted unconfigured: it faults again), and only a new bring-up resumes.
TEST_F(ArmOnVcan, DrivesThatDropOffAndReturnStayFaultedUntilBroughtUpAgain) {
  start_sim();
  bring_up_and_enable();
  ASSERT_EQ(stream(100), 100) << describe();
  EXPECT_EQ(sim_.wait(std::chrono::milliseconds(0)), 128 + SIGKILL);  // power gone, no goodbye
  (void)stream(1000);
  ASSERT_EQ(master_.phase(), ArmPhase::Faulted) << describe();
  EXPECT_TRUE(master_.fault().kind == FaultKind::FeedbackLost ||
              master_.fault().kind == FaultKind::HeartbeatLost)
      << describe();
  start_sim();  // the drives boot again, pre-operational, with their default configuration
  for (int k = 0; k < 100; ++k)
    (void)cycle();
  ASSERT_EQ(master_.phase(), ArmPhase::Faulted) << describe();
  ASSERT_EQ(master_.reset_faults(), Status::Ok);
  for (int k = 0; k < 300 && master_.phase() != ArmPhase::Faulted; ++k) {
    ASSERT_NE(master_.phase(), ArmPhase::OperationEnabled) << "moved unconfigured drives";
    (void)cycle();
  }
  ASSERT_EQ(master_.phase(), ArmPhase::Faulted) << describe();
  ASSERT_EQ(master_.shutdown(), Status::Ok);
  ASSERT_EQ(master_.phase(), ArmPhase::Off);
  bring_up_and_enable();
  EXPECT_EQ(stream(200), 200) << describe();
}

// An EMCY storm at the bus's full rate from every drive's identifier: the first EMCY with an
// error code faults its drive and quick-stops the others; the rest are counted, the arm stays
// faulted through the storm, and a reset afterwards brings it back.
TEST_F(ArmOnVcan, AnEmergencyStormFaultsOnceAndTheArmCanBeResetAfterIt) {
  start_sim();
  bring_up_and_enable();
  ASSERT_EQ(stream(50), 50) << describe();
  const std::uint64_t frames_before = master_.counters().frames;
  std::vector<ChildProcess> storms(7);
  for (std::size_t j = 0; j < storms.size(); ++j) {
    const std::string id = "08" + std::to_string(j + 1);
    // -g 0: no gap (as fast as the bus takes them); -D i: error codes counting up from 0.
    ASSERT_TRUE(storms[j].start(
        {"cangen", interface_, "-g", "0", "-I", id, "-L", "8", "-D", "i", "-n", "2000"}));
  }
  bool faulted = false;
  for (bool busy = true; busy;) {
    (void)cycle();
    faulted = faulted || master_.phase() == ArmPhase::Faulted;
    ASSERT_FALSE(faulted && master_.phase() == ArmPhase::OperationEnabled) << "resumed by itself";
    busy = false;
    for (ChildProcess& c : storms)
      busy = busy || c.running();
  }
  for (ChildProcess& c : storms)
    EXPECT_EQ(c.wait(), 0);
  for (int extra = 0; extra < 25; ++extra)
    (void)cycle();
  ASSERT_EQ(master_.phase(), ArmPhase::Faulted) << describe();
  EXPECT_EQ(master_.fault().kind, FaultKind::Emergency) << describe();
  EXPECT_GT(master_.counters().frames - frames_before, 1000U);
  EXPECT_TRUE(sim_.running()) << "birp-sim-arm died in the storm";
  reset_enable_and_stream();
}

// SYNC from the kernel (a BcmSyncProducer, as birp-runtime runs it): when it stops, the drives
// stop answering and the arm faults within the feedback limit.
TEST_F(ArmOnVcan, WhenTheSyncProducerStopsTheArmFaultsWithinTheFeedbackLimit) {
  config_.produce_sync = false;
  BcmSyncProducer sync;
  ASSERT_EQ(sync.start(interface_.c_str(), config_.cycle_period_ns), Status::Ok);
  start_sim();
  bring_up_and_enable();
  ASSERT_EQ(stream(200), 200) << describe();
  sync.stop();
  const std::uint64_t cycles_at_stop = master_.counters().cycles;
  (void)stream(1000);
  ASSERT_EQ(master_.phase(), ArmPhase::Faulted) << describe();
  EXPECT_EQ(master_.fault().kind, FaultKind::FeedbackLost) << describe();
  // feedback_miss_limit cycles without a TPDO, and a few for the last answers in flight.
  EXPECT_LE(master_.counters().cycles - cycles_at_stop, config_.feedback_miss_limit + 5U);
}

TEST_F(ArmOnVcan, ADriveThatRefusesTheModeFailsTheBringUp) {
  start_sim({"--fault", "refuse-mode:5"});
  next_ = monotonic_now_ns();
  ASSERT_EQ(master_.start(config_, next_), Status::Ok);
  ASSERT_TRUE(run_until(ArmPhase::BringUpFailed, 3000)) << to_string(master_.phase());
  EXPECT_EQ(master_.fault().kind, FaultKind::ModeNotConfirmed);
  EXPECT_EQ(master_.fault().joint, 4);
}

}  // namespace
}  // namespace birp::drivers
