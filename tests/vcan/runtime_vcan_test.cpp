// birp-runtime end to end on vcan: birp-sim-arm as the follower arm, birp-leader streaming the
// leader's motion that `birp generate` made for the model `birp fit` learnt from `birp synth`
// demonstrations, candump -L as the independent witness of what went over the bus; and both
// arms carrying a box, each on a bus of its own.
#include <algorithm>
#include <array>
#include <cstdio>
#include <cstdlib>
#include <drivers/leader_pose.hpp>
#include <drivers/monotonic_clock.hpp>
#include <fstream>
#include <map>
#include <runtime/curi_controller.hpp>
#include <sstream>
#include <string>
#include <unistd.h>
#include <vector>

#include <birp/inverse_kinematics.hpp>

#include "../support/box_carrying.hpp"
#include "candump_recording.hpp"
#include "child_process.hpp"
#include "runtime_bus_check.hpp"
#include "simulated_arm_process.hpp"
#include "vcan_environment.hpp"

namespace birp::runtime {
namespace {

using testing::ChildProcess;
using testing::output_path;
using testing::program;

enum class LeaderFormat { Classic, Fd };

// The longest the end-to-end run may control before it counts as not finished, s.
constexpr int kControlCapS = 60;

std::string vector_text(const Vec<double, 3>& v) {
  std::ostringstream text;
  text.precision(17);
  text << v.x() << "," << v.y() << "," << v.z();
  return text.str();
}

int run(const std::string& command) {
  const int status = std::system(command.c_str());
  return WIFEXITED(status) ? WEXITSTATUS(status) : 128;
}

// A vcan interface of this test's own (named after the process: two runs at once in host mode
// must not share it), removed when the test ends.
class ExtraVcan {
 public:
  ExtraVcan(const std::string& prefix, int mtu) : name_(prefix + std::to_string(getpid())) {
    const std::string link = "ip link set dev " + name_;
    made_ = run("ip link add dev " + name_ + " type vcan && " + link + " mtu " +
                std::to_string(mtu) + " && " + link + " up") == 0;
  }
  ExtraVcan(const ExtraVcan&) = delete;
  ExtraVcan& operator=(const ExtraVcan&) = delete;
  ~ExtraVcan() {
    if (made_) {
      EXPECT_EQ(run("ip link delete dev " + name_), 0);
    }
  }
  [[nodiscard]] bool made() const { return made_; }
  [[nodiscard]] const std::string& name() const { return name_; }

 private:
  std::string name_;
  bool made_ = false;
};

std::vector<double> numbers(const std::string& line) {
  std::vector<double> values;
  std::stringstream fields(line);
  for (std::string field; std::getline(fields, field, ',');)
    values.push_back(std::strtod(field.c_str(), nullptr));
  return values;
}

std::string last_line(const std::string& path) {
  std::ifstream file(path);
  std::string line;
  std::string last;
  while (std::getline(file, line)) {
    if (!line.empty()) last = line;
  }
  return last;
}

std::string whole_file(const std::string& path) {
  std::ifstream file(path, std::ios::binary);
  std::ostringstream text;
  text << file.rdbuf();
  return text.str();
}

// A CSV file (the runtime's log, demonstrations) as rows of columns by name, kept as text.
struct CsvByName {
  std::vector<std::map<std::string, std::string>> rows;

  explicit CsvByName(const std::string& path) {
    std::ifstream file(path);
    std::string line;
    std::getline(file, line);
    std::vector<std::string> names;
    std::stringstream header(line);
    for (std::string name; std::getline(header, name, ',');)
      names.push_back(name);
    while (std::getline(file, line)) {
      std::stringstream fields(line);
      std::map<std::string, std::string> row;
      for (std::size_t i = 0; i < names.size() && std::getline(fields, row[names[i]], ','); ++i) {
      }
      rows.push_back(std::move(row));
    }
  }
  [[nodiscard]] std::size_t count(const std::string& column, const std::string& value) const {
    std::size_t n = 0;
    for (const auto& row : rows)
      n += row.at(column) == value ? 1U : 0U;
    return n;
  }
  [[nodiscard]] Vec<double, 3> position(std::size_t row, const std::string& prefix) const {
    return {std::stod(rows[row].at(prefix + "_x")), std::stod(rows[row].at(prefix + "_y")),
            std::stod(rows[row].at(prefix + "_z"))};
  }
};

class RuntimeOnVcan : public ::testing::Test {
 protected:
  void SetUp() override {
    interface_ = testing::vcan_interface();
    bus_ = testing::open_vcan(true);  // the leader's FD frames too
    ASSERT_EQ(make_curi_chains({}, chains_), Status::Ok);
  }

  // birp-sim-arm's --limits file: CURI's limits of arm a, the joints starting at q0.
  static bool write_arm_limits(const std::string& path, Arm a, const Vec<double, 7>& q0) {
    std::ofstream file(path);
    file.precision(17);
    file << "min,max,max_velocity,initial\n";
    for (std::size_t j = 0; j < 7; ++j) {
      const JointDescription& joint =
          curi::arm_joints(a == Arm::Left ? curi::Side::Left : curi::Side::Right)[j];
      file << joint.lower << "," << joint.upper << "," << joint.velocity << ","
           << q0(static_cast<Eigen::Index>(j)) << "\n";
    }
    return static_cast<bool>(file);
  }

  // Each test's files apart, kept for inspection (a parameterised test's "Name/Value" too).
  static std::string path(const std::string& name) {
    std::string test = ::testing::UnitTest::GetInstance()->current_test_info()->name();
    std::replace(test.begin(), test.end(), '/', '_');
    return output_path(test + "_" + name);
  }

  std::string runtime_command(const std::string& model, const std::vector<std::string>& extra) {
    std::string command = program(BIRP_RUNTIME_PATH, "birp-runtime") + " " + model +
                          " --follower-bus " + interface_ + " --leader-bus " + interface_ +
                          " --arm right";
    for (const std::string& e : extra)
      command += " " + e;
    return command;
  }

  // The pouring task, learnt at test time: `birp synth pouring` -> `birp fit` (the right arm
  // follows the left one through the relative frame) -> `birp generate` with the leader's end
  // moved from the demonstrations' mean. The follower (right) arm starts at the demonstrations'
  // nominal right-hand start (offline/src/synthetic_demonstrations.cpp), reached by IK from
  // the ready posture; the simulated arm starts there.
  void prepare_pouring() {
    const std::string birp = program(BIRP_CLI_PATH, "birp");
    const std::string demos = path("demos.csv");
    model_ = path("model.birp");
    ASSERT_EQ(run(birp + " synth pouring -o " + demos + " > /dev/null"), 0);
    ASSERT_EQ(run(birp + " fit " + demos + " -o " + model_ +
                  " --coordination repr --left-frames start,end --right-frames start,relative" +
                  " > /dev/null"),
              0);
    IkResult<double, 7> ik;
    ASSERT_EQ(solve_ik(chains_[index(Arm::Right)], IkTarget<double>::at({0.65, -0.25, 1.00}),
                       curi_ready_posture(Arm::Right), IkOptions<double, 7>{}, ik),
              Status::Ok);
    RigidTransform<double> start_pose;
    ASSERT_EQ(forward_kinematics(chains_[index(Arm::Right)], ik.q, start_pose), Status::Ok);
    start_right_ = vector_text(start_pose.translation);
    ASSERT_TRUE(write_arm_limits(path("limits.csv"), Arm::Right, ik.q));
    ASSERT_EQ(run(birp + " generate " + model_ + " --task " + path("model.task.json") +
                  " --start-right " + start_right_ + " --end-left 0.80,0.02,1.06" +
                  " --mode leader-follower --leader left -o " + motion_ + " --leader-csv " +
                  leader_ + " > /dev/null"),
              0);
    // The leader then stays where it ended (birp-leader stops at the file's end): the follower
    // gets time to finish whatever stalls the emulated machine caused.
    const std::vector<double> end = numbers(last_line(leader_));
    ASSERT_EQ(end.size(), 8U);
    std::ofstream padded(leader_, std::ios::app);
    padded.precision(17);
    const int padding = 10 * kControlCapS;
    for (int k = 1; k <= padding; ++k) {  // as long as the runtime's control
      padded << end[0] + 0.1 * k;
      for (std::size_t i = 1; i < end.size(); ++i)
        padded << "," << end[i];
      padded << "\n";
    }
  }

  // candump recording, then the simulated arm (extra options such as --fault) booted.
  void start_bus(const std::vector<std::string>& sim_options = {}) {
    testing::start_recording(candump_, bus_, interface_, recording_);
    ASSERT_TRUE(testing::start_simulated_arm(sim_, bus_, interface_, path("limits.csv"),
                                             sim_options, path("sim.log")));
  }

  // birp-runtime until it says it controls. The watchdogs leave room for an emulated machine's
  // stalls (the sanitizer build in the amd64 VM, emulated without KVM, stalls whole cycles for up
  // to 1.07 s, which tripped a 1000 ms heartbeat timeout): their reactions are the drivers'
  // tests' subject; here a fault is an EMCY.
  void start_runtime(const std::vector<std::string>& extra) {
    std::vector<std::string> argv{"--follower-bus", interface_, "--leader-bus",  interface_,
                                  "--arm",          "right",    "--start-right", start_right_};
    argv.insert(argv.end(), extra.begin(), extra.end());
    launch_runtime(argv);
  }

  // birp-runtime on model_ with `options` and the runs' common settings, until it controls.
  void launch_runtime(const std::vector<std::string>& options) {
    std::vector<std::string> argv{program(BIRP_RUNTIME_PATH, "birp-runtime"),
                                  model_,
                                  "--log",
                                  log_,
                                  "--cycle-us",
                                  BIRP_VCAN_RUNTIME_CYCLE_US,
                                  "--stale-ms",
                                  "200",
                                  "--heartbeat-ms",
                                  "400",
                                  "--heartbeat-timeout-ms",
                                  "3000",
                                  "--feedback-miss-limit",
                                  "250"};
    if (!BIRP_VCAN_RUNTIME_REALTIME) argv.emplace_back("--no-realtime");
    argv.insert(argv.end(), options.begin(), options.end());
    ASSERT_TRUE(runtime_.start(argv, out_));
    bool controlling = false;
    for (int i = 0; i < 3000 && !controlling && runtime_.running(); ++i) {
      controlling = whole_file(out_).find("state: controlling") != std::string::npos;
      drivers::sleep_until_ns(drivers::monotonic_now_ns() + 10'000'000);
    }
    ASSERT_TRUE(controlling) << whole_file(out_);
  }

  // birp-leader streaming `file` in the given format (the runtime takes both).
  void start_leader(LeaderFormat format, const std::string& file) {
    std::vector<std::string> argv{program(BIRP_LEADER_PATH, "birp-leader"),
                                  "--interface",
                                  interface_,
                                  "--file",
                                  file,
                                  "--rate",
                                  "100"};
    if (format == LeaderFormat::Fd) argv.emplace_back("--fd");
    leader_started_ = streamer_.start(argv, path("leader.log"), testing::Scheduling::Device);
    ASSERT_TRUE(leader_started_) << "cannot start birp-leader";
    // Its first pose on the bus: it streams, and its signal handlers are in place (a SIGTERM
    // during a slow start would kill it instead of ending it).
    const std::uint32_t first_id =
        drivers::kLeaderPoseDefaultBaseId + (format == LeaderFormat::Fd ? 3U : 0U);
    drivers::CanFrame frame;
    const std::int64_t deadline = drivers::monotonic_now_ns() + 30'000'000'000;
    bool streaming = false;
    while (!streaming && drivers::monotonic_now_ns() < deadline) {
      streaming = is_ok(bus_.receive(frame, 10'000)) && !frame.extended && frame.id == first_id;
    }
    ASSERT_TRUE(streaming) << "no leader pose on the bus";
  }

  void start_runtime_and_leader(const std::vector<std::string>& extra,
                                LeaderFormat format = LeaderFormat::Classic) {
    start_runtime(extra);
    if (::testing::Test::HasFatalFailure()) return;
    start_leader(format, leader_);
  }

  // After the runtime ended: the peers stopped, the recording complete and checked against
  // the runtime's log (fault_node: the drive expected to raise EMCY).
  testing::RuntimeBusCheck stop_and_check_bus(int fault_node = 0) {
    if (leader_started_) {
      EXPECT_EQ(streamer_.stop(), 0);
    }
    EXPECT_EQ(sim_.stop(), 0);
    testing::stop_recording(candump_, bus_, recording_);
    std::printf("%s", whole_file(out_).c_str());
    return check_recording(recording_, "", "candump.log", fault_node);
  }

  // A recording against the targets the log has for the arm whose columns start with `prefix`
  // (copied to the test's files as `kept` for inspection).
  testing::RuntimeBusCheck check_recording(const std::string& recording, const std::string& prefix,
                                           const std::string& kept, int fault_node = 0) {
    EXPECT_EQ(run("cp " + recording + " " + path(kept)), 0);
    const CsvByName entries(log_);
    std::vector<std::array<double, 7>> controlled;
    for (const auto& row : entries.rows) {
      const std::string& status = row.at("status");
      if (row.at(prefix + "arm_phase") != "operation enabled" || status == "not started") continue;
      std::array<double, 7>& q = controlled.emplace_back();
      for (std::size_t j = 0; j < 7; ++j)
        q[j] = std::stod(row.at(prefix + "target_q" + std::to_string(j + 1)));
    }
    testing::RuntimeBusCheck check =
        testing::check_runtime_recording(recording, controlled, fault_node);
    std::printf(
        "bus check%s%s: %zu SYNCs, %zu with every drive enabled, %zu/%zu logged cycles "
        "matched, %zu problems\n",
        prefix.empty() ? "" : " of ", prefix.c_str(), check.syncs, check.enabled_syncs,
        check.matched, check.logged, check.problems.size());
    for (std::size_t i = 0; i < check.problems.size() && i < 20; ++i)
      ADD_FAILURE() << check.problems[i];
    return check;
  }

  std::string interface_;
  drivers::SocketCanBus bus_;
  CuriChains chains_{};
  std::string model_;
  std::string start_right_;
  const std::string motion_ = path("motion.csv");
  const std::string leader_ = path("leader.csv");
  const std::string log_ = path("log.csv");
  const std::string out_ = path("out.txt");
  const std::string recording_ = testing::local_path("runtime.candump.log");
  ChildProcess candump_;
  ChildProcess sim_;
  ChildProcess runtime_;
  ChildProcess streamer_;
  bool leader_started_ = false;
};

// The whole loop once per leader format of docs/leader-pose-protocol.md.
class RuntimeFollowsOnVcan : public RuntimeOnVcan,
                             public ::testing::WithParamInterface<LeaderFormat> {};

TEST_P(RuntimeFollowsOnVcan, FromBringUpToShutdownWitnessedByCandump) {
  const bool fd = GetParam() == LeaderFormat::Fd;
  ASSERT_NO_FATAL_FAILURE(prepare_pouring());
  ASSERT_NO_FATAL_FAILURE(start_bus());
  // Until the motion is finished: the phase advances one period per cycle (a late SYNC delays
  // the drives' targets, it does not make them jump), so an emulated machine's overruns stretch
  // the motion in wall-clock time (its 5.5 s of cycles, settling included, took 10 s sanitized
  // and 19 s in the arm64 VM on CI).
  std::vector<std::string> options{"--until-finished", "--duration", std::to_string(kControlCapS)};
  if (fd) options.insert(options.end(), {"--leader-format", "fd"});
  start_runtime_and_leader(options, GetParam());
  EXPECT_EQ(runtime_.wait(std::chrono::seconds(kControlCapS + 60)), 0) << whole_file(out_);
  const std::string said = whole_file(out_);
  EXPECT_NE(said.find("the motion is finished: shutting down"), std::string::npos);
  EXPECT_NE(said.find("summary: finished"), std::string::npos) << said;
  EXPECT_NE(said.find("drives: 7 in operation enabled, cyclic synchronous position, nodes 1, 2, 3, "
                      "4, 5, 6, 7"),
            std::string::npos)
      << said;
  EXPECT_NE(said.find(fd ? "at 100 Hz (FD)" : "at 100 Hz (classic)"), std::string::npos) << said;
  EXPECT_NE(said.find(" 0 malformed, 0 missed in 0 gaps, 0 late or duplicate, 0 incomplete"),
            std::string::npos)
      << said;
  // The bus, independently: bring-up, every controlled cycle's targets, orderly shutdown.
  const testing::RuntimeBusCheck bus = stop_and_check_bus();

  // As root in the VM, the real-time settings must have been granted.
  if (BIRP_VCAN_RUNTIME_REALTIME) {
    EXPECT_NE(whole_file(out_).find("realtime: memory locked, scheduler SCHED_FIFO"),
              std::string::npos);
  }

  // The runtime's log: brought up, tracked to the end of the phase, shut down.
  const CsvByName entries(log_);
  ASSERT_GT(entries.rows.size(), 100U);
  EXPECT_GT(entries.count("arm_phase", "ready"), 0U);
  EXPECT_GT(entries.count("status", "tracking"), 100U);
  EXPECT_GT(entries.count("status", "finished"), 0U) << "the phase never completed";
  ASSERT_FALSE(entries.rows.empty());
  EXPECT_EQ(entries.rows.back().at("arm_phase"), "off");
  EXPECT_EQ(entries.count("status", "holding: non-finite value"), 0U);

  // Where it ended: the last enabled targets on the bus, through CURI's right-arm kinematics,
  // against the runtime's last commanded hand position and the offline motion's end.
  const std::vector<double>& q = bus.final_targets;
  ASSERT_EQ(q.size(), 7U);
  RigidTransform<double> hand;
  ASSERT_EQ(forward_kinematics(chains_[index(Arm::Right)],
                               Vec<double, 7>(q[0], q[1], q[2], q[3], q[4], q[5], q[6]), hand),
            Status::Ok);
  std::size_t last_controlled = entries.rows.size() - 1;
  while (last_controlled > 0 && entries.rows[last_controlled].at("status") != "finished")
    --last_controlled;
  const Vec<double, 3> commanded = entries.position(last_controlled, "cmd");
  const Vec<double, 3> reference = entries.position(last_controlled, "ref");
  const std::vector<double> offline = numbers(last_line(motion_));
  ASSERT_EQ(offline.size(), 8U);
  const Vec<double, 3> offline_end(offline[5], offline[6], offline[7]);
  // The targets are the IK of the commanded position (to 1e-5 m, 8 iterations per cycle):
  // the bus carries it to the encoder resolution (1.2e-7 rad, ~1e-7 m at the hand).
  EXPECT_LT((hand.translation - commanded).norm(), 1e-4);
  // Finished means settled on the phase-1 reference; the offline motion ends near the same
  // reference: both are Riccati trackers of it with the same costs, the runtime's over a
  // receding 50-step (1.5 s) horizon with the leader as it arrived (classic frames quantise it
  // to 0.1 mm), the offline one over the whole motion with the exact leader. Measured: 2-3 mm
  // (hand to offline end); 1 cm is a few times that and far below the 32 cm the hand travels and
  // the 5.6 cm the leader's end moved. The FD frame carries the leader in single precision.
  EXPECT_LT((commanded - reference).norm(), 0.01);
  EXPECT_LT((hand.translation - offline_end).norm(), 0.01)
      << "arm " << hand.translation.transpose() << ", offline " << offline_end.transpose()
      << ", reference " << reference.transpose();
  std::printf("final hand %s, commanded %s, reference %s, offline end %s\n",
              vector_text(hand.translation).c_str(), vector_text(commanded).c_str(),
              vector_text(reference).c_str(), vector_text(offline_end).c_str());
}

INSTANTIATE_TEST_SUITE_P(LeaderFormats, RuntimeFollowsOnVcan,
                         ::testing::Values(LeaderFormat::Classic, LeaderFormat::Fd),
                         [](const ::testing::TestParamInfo<LeaderFormat>& format) {
                           return std::string(format.param == LeaderFormat::Fd ? "Fd" : "Classic");
                         });

// Ended in order but the task not done: a distinct status (3) and the reason.
TEST_F(RuntimeOnVcan, ARunThatNeverHearsItsLeaderIsNotFinished) {
  ASSERT_NO_FATAL_FAILURE(prepare_pouring());
  ASSERT_NO_FATAL_FAILURE(start_bus());
  start_runtime({"--duration", "3"});
  EXPECT_EQ(runtime_.wait(std::chrono::seconds(90)), 3) << whole_file(out_);
  (void)stop_and_check_bus();
  const std::string said = whole_file(out_);
  EXPECT_NE(said.find("summary: not finished: no pose ever arrived from the leader"),
            std::string::npos)
      << said;
  EXPECT_EQ(CsvByName(log_).count("status", "tracking"), 0U);
}

TEST_F(RuntimeOnVcan, ARunEndingOnAStaleLeaderIsNotFinished) {
  ASSERT_NO_FATAL_FAILURE(prepare_pouring());
  // The leader's first second only: then it falls silent, mid-motion.
  const std::string short_leader = path("leader-short.csv");
  {
    std::ifstream full(leader_);
    std::ofstream cut(short_leader);
    std::string line;
    for (int n = 0; n <= 100 && std::getline(full, line); ++n)
      cut << line << "\n";
  }
  ASSERT_NO_FATAL_FAILURE(start_bus());
  // Long enough that a slow start of birp-leader under emulation still leaves it 1 s of poses
  // and the runtime a stale stretch after them.
  start_runtime({"--duration", "15"});
  start_leader(LeaderFormat::Classic, short_leader);
  EXPECT_EQ(runtime_.wait(std::chrono::seconds(90)), 3) << whole_file(out_);
  (void)stop_and_check_bus();
  const std::string said = whole_file(out_);
  EXPECT_NE(
      said.find("summary: not finished: it ended holding: the leader's stream had gone stale"),
      std::string::npos)
      << said;
  const CsvByName entries(log_);
  EXPECT_GT(entries.count("status", "tracking"), 0U);
  EXPECT_GT(entries.count("status", "holding: leader stale"), 0U);
  EXPECT_EQ(entries.count("status", "finished"), 0U);
}

TEST_F(RuntimeOnVcan, SigtermShutsTheArmDownInOrder) {
  ASSERT_NO_FATAL_FAILURE(prepare_pouring());
  ASSERT_NO_FATAL_FAILURE(start_bus());
  start_runtime_and_leader({});  // no --duration: until a signal
  drivers::sleep_until_ns(drivers::monotonic_now_ns() + 1'500'000'000);
  ASSERT_TRUE(runtime_.running()) << whole_file(out_);
  // SIGTERM, then its exit status: shut down in order, the motion not finished.
  EXPECT_EQ(runtime_.stop(), 3) << whole_file(out_);
  (void)stop_and_check_bus();  // includes the disable and NMT pre-operational sequence
  EXPECT_NE(
      whole_file(out_).find("summary: not finished: a signal stopped it before the motion was"),
      std::string::npos);
  const CsvByName entries(log_);
  EXPECT_GT(entries.count("status", "tracking"), 0U);
  ASSERT_FALSE(entries.rows.empty());
  EXPECT_EQ(entries.rows.back().at("arm_phase"), "off");
}

TEST_F(RuntimeOnVcan, ADriveFaultIsReportedTheOthersQuickStoppedAndTheExitNonZero) {
  ASSERT_NO_FATAL_FAILURE(prepare_pouring());
  start_bus({"--fault", "emcy:4@300"});  // joint 4 raises EMCY 300 SYNCs into operation
  start_runtime_and_leader({"--duration", "30"});
  EXPECT_EQ(runtime_.wait(std::chrono::seconds(90)), 1) << whole_file(out_);
  (void)stop_and_check_bus(4);
  const std::string said = whole_file(out_);
  EXPECT_NE(said.find("FAILED: drive fault (emergency at joint 4)"), std::string::npos) << said;
  const CsvByName entries(log_);
  EXPECT_GT(entries.count("arm_phase", "faulted"), 0U);
  ASSERT_FALSE(entries.rows.empty());
  EXPECT_EQ(entries.rows.back().at("arm_phase"), "off");
}

// Refused before any frame: a corrupt blob, a pose model, a model whose coordination the follower
// cannot run (the golden model's right arm has no relative frame, and its relative-motion cost is
// left out by relative-frames), a cycle the bus cannot carry, an FD leader on an interface that
// cannot carry FD frames (a second vcan with the classic MTU), a directory or a never-ending device
// as the model.
TEST_F(RuntimeOnVcan, RefusesBadInputWithoutSendingAFrame) {
  const ExtraVcan classic("birpc", 16);
  ASSERT_TRUE(classic.made()) << "cannot make the classic vcan interface " << classic.name()
                              << " (needs root: in the VM, or on a host with vcan)";
  const std::string& classic_interface = classic.name();
  std::string blob = whole_file(std::string(BIRP_VCAN_SOURCE_DIR) + "/../golden/model_v1_d3.birp");
  ASSERT_GT(blob.size(), 100U);
  const std::string good = path("golden.birp");
  const std::string corrupt = path("corrupt.birp");
  std::ofstream(good, std::ios::binary)
      .write(blob.data(), static_cast<std::streamsize>(blob.size()));
  blob[blob.size() / 2] = static_cast<char>(blob[blob.size() / 2] ^ 0x5A);
  std::ofstream(corrupt, std::ios::binary)
      .write(blob.data(), static_cast<std::streamsize>(blob.size()));
  struct Case {
    std::string command;
    std::string message;
  };
  const std::string pose = std::string(BIRP_VCAN_SOURCE_DIR) + "/../golden/model_v2_pose.birp";
  const std::vector<Case> cases{
      {runtime_command(corrupt, {"--start-left 0.6,0.2,1.0"}), "is not a valid model blob"},
      // A pose model (format 2.0): not yet run here, and the message says what to do.
      {runtime_command(pose, {"--start-left 0.6,0.2,1.0"}),
       "this runtime runs position models: fit with birp fit --orientation off"},
      // As fitted the right follower runs the relative-motion cost, whose frames need both
      // arms' starts and ends.
      {runtime_command(good,
                       {"--start-right 0.6,-0.2,1.0", "--object 0.7,0,1", "--object 0.7,0,1"}),
       "error: the model uses this frame: give --start-left"},
      {runtime_command(good, {"--start-right 0.6,-0.2,1.0", "--object 0.7,0,1", "--object 0.7,0,1",
                              "--coordination relative-frames"}),
       "the model (coordination all) does not fit this task or configuration (leader-follower, "
       "--coordination relative-frames): invalid argument (coordination: the follower's model "
       "has neither a relative frame nor"},
      {runtime_command(good, {"--start-right 0.6,-0.2,1.0", "--object 0.7,0,1", "--object 0.7,0,1",
                              "--coordination independent", "--cycle-us 1000"}),
       "does not fit the bus"},
      {runtime_command(good, {"--start-right 0.6,-0.2,1.0", "--object 0.7,0,1", "--object 0.7,0,1",
                              "--coordination independent", "--leader-bus", classic_interface,
                              "--leader-format fd"}),
       "is not a CAN FD interface (MTU 16, not 72)"},
      {runtime_command(testing::output_path(""), {"--start-left 0.6,0.2,1.0"}),
       "is a directory, not a file"},
      {runtime_command("/dev/zero", {"--start-left 0.6,0.2,1.0"}), "is a device, not a file"}};
  for (const Case& c : cases) {
    ChildProcess candump;
    const std::string recording = testing::local_path("runtime_refused.candump.log");
    testing::start_recording(candump, bus_, interface_, recording);
    const std::string out = path("refused.txt");
    EXPECT_EQ(run(c.command + " > " + out + " 2>&1"), 2) << c.command;
    testing::stop_recording(candump, bus_, recording);
    const std::string said = whole_file(out);
    EXPECT_NE(said.find(c.message), std::string::npos) << said;
    std::ifstream frames(recording);
    std::size_t lines = 0;
    for (std::string line; std::getline(frames, line); ++lines)
      EXPECT_TRUE(testing::is_marker_line(line)) << "a frame was sent: " << line;
    EXPECT_GT(lines, 0U);
  }
}

// The demonstrations `birp synth box` wrote, one per demo id, and the mean of what each shows at
// its first and last sample: the box's poses there and the hands' starts.
struct BoxDemonstrations {
  std::vector<testing::CarryDemonstration> demos;
  // (Eigen's fixed-size values are not zeroed by {}.)
  std::array<Vec<double, 3>, 2> box_position{Vec<double, 3>::Zero(), Vec<double, 3>::Zero()};
  std::array<Eigen::Quaterniond, 2> box_orientation{};  // picked up, placed
  std::array<Vec<double, 3>, 2> hand_start{Vec<double, 3>::Zero(), Vec<double, 3>::Zero()};

  explicit BoxDemonstrations(const std::string& path) {
    const CsvByName table(path);
    std::string id;
    for (const auto& row : table.rows) {
      if (row.at("demo") != id) demos.emplace_back();
      id = row.at("demo");
      testing::CarryDemonstration& d = demos.back();
      const auto vec = [&](const std::string& name) {
        return Eigen::Vector3d(std::stod(row.at(name + "_x")), std::stod(row.at(name + "_y")),
                               std::stod(row.at(name + "_z")));
      };
      d.box.push_back(vec("box"));
      d.box_orientation.emplace_back(std::stod(row.at("box_qw")), std::stod(row.at("box_qx")),
                                     std::stod(row.at("box_qy")), std::stod(row.at("box_qz")));
      d.hand[0].push_back(vec("left"));
      d.hand[1].push_back(vec("right"));
    }
    std::array<Eigen::Vector4d, 2> q_sum{Eigen::Vector4d::Zero(), Eigen::Vector4d::Zero()};
    for (const testing::CarryDemonstration& d : demos) {
      const std::array<std::size_t, 2> at{0, d.box.size() - 1};
      for (std::size_t e = 0; e < 2; ++e) {
        box_position[e] += d.box[at[e]] / static_cast<double>(demos.size());
        const Eigen::Vector4d q = d.box_orientation[at[e]].coeffs();
        q_sum[e] += q.dot(q_sum[e]) < 0.0 ? Eigen::Vector4d(-q) : q;  // q and -q: one turn
      }
      for (std::size_t h = 0; h < 2; ++h)
        hand_start[h] += d.hand[h].front() / static_cast<double>(demos.size());
    }
    for (std::size_t e = 0; e < 2; ++e)
      box_orientation[e].coeffs() = q_sum[e].normalized();
  }
};

std::string object_text(const Vec<double, 3>& p, const Eigen::Quaterniond& q) {
  std::ostringstream text;
  text.precision(17);
  text << vector_text(p) << "," << q.x() << "," << q.y() << "," << q.z() << "," << q.w();
  return text.str();
}

// The paper's box carrying on the robot: `birp synth box` -> `birp fit` (synergistic, the
// relative frames) with the box picked up and placed 7 cm from where the demonstrations had it;
// birp-runtime commanding both arms, each on its own vcan with its own simulated CURI arm and
// candump. The hands' positions are the drives' reported joints through CURI's kinematics.
TEST_F(RuntimeOnVcan, BothArmsCarryAMovedBoxEachOnItsOwnBus) {
  const ExtraVcan right_interface("birpr", 16);
  ASSERT_TRUE(right_interface.made()) << "cannot make a second vcan interface (needs root)";
  drivers::SocketCanBus right_bus;
  ASSERT_EQ(right_bus.open(right_interface.name().c_str(), {}), drivers::Status::Ok);
  const std::string birp = program(BIRP_CLI_PATH, "birp");
  const std::string demos_path = path("box.csv");
  model_ = path("box.birp");
  ASSERT_EQ(run(birp + " synth box --demos 6 -o " + demos_path + " > /dev/null"), 0);
  ASSERT_EQ(run(birp + " fit " + demos_path + " -o " + model_ +
                " --coordination repr --frames start,box,box@end > /dev/null"),
            0);
  const BoxDemonstrations demos(demos_path);
  const testing::DemonstratedCarry demonstrated = testing::demonstrated_carry(demos.demos);
  const Vec<double, 3> moved(0.03, 0.06, 0.02);
  std::vector<std::string> options{"--mode",   "synergistic", "--left-bus",
                                   interface_, "--right-bus", right_interface.name()};
  for (std::size_t e = 0; e < 2; ++e) {
    options.emplace_back("--object");
    options.push_back(object_text(demos.box_position[e] + moved, demos.box_orientation[e]));
  }
  // Each arm starts where IK from the ready posture puts the demonstrations' mean start.
  std::array<drivers::SocketCanBus*, 2> buses{&bus_, &right_bus};
  std::array<std::string, 2> interfaces{interface_, right_interface.name()};
  std::array<ChildProcess, 2> candumps;
  std::array<ChildProcess, 2> sims;
  std::array<std::string, 2> recordings;
  for (const Arm a : {Arm::Left, Arm::Right}) {
    const std::size_t i = index(a);
    const std::string side = a == Arm::Left ? "left" : "right";
    IkResult<double, 7> ik;
    ASSERT_EQ(solve_ik(chains_[i], IkTarget<double>::at(demos.hand_start[i]), curi_ready_posture(a),
                       IkOptions<double, 7>{}, ik),
              Status::Ok);
    RigidTransform<double> start;
    ASSERT_EQ(forward_kinematics(chains_[i], ik.q, start), Status::Ok);
    options.insert(options.end(), {"--start-" + side, vector_text(start.translation)});
    ASSERT_TRUE(write_arm_limits(path(side + "-limits.csv"), a, ik.q));
    recordings[i] = testing::local_path("runtime-" + side + ".candump.log");
    testing::start_recording(candumps[i], *buses[i], interfaces[i], recordings[i]);
    ASSERT_TRUE(testing::start_simulated_arm(sims[i], *buses[i], interfaces[i],
                                             path(side + "-limits.csv"), {},
                                             path(side + "-sim.log")));
  }
  options.insert(options.end(), {"--until-finished", "--duration", std::to_string(kControlCapS)});
  launch_runtime(options);
  EXPECT_EQ(runtime_.wait(std::chrono::seconds(kControlCapS + 60)), 0) << whole_file(out_);
  for (const Arm a : {Arm::Left, Arm::Right}) {
    EXPECT_EQ(sims[index(a)].stop(), 0);
    testing::stop_recording(candumps[index(a)], *buses[index(a)], recordings[index(a)]);
  }
  const std::string said = whole_file(out_);
  std::printf("%s", said.c_str());
  EXPECT_NE(said.find("summary: finished"), std::string::npos) << said;
  for (const Arm a : {Arm::Left, Arm::Right}) {
    const std::string side = a == Arm::Left ? "left" : "right";
    EXPECT_NE(said.find("drives of the " + side + " arm on " + interfaces[index(a)] +
                        ": 7 in operation enabled, cyclic synchronous position, nodes 1, 2, 3, "
                        "4, 5, 6, 7"),
              std::string::npos)
        << said;
    // Each bus, independently: bring-up, every controlled cycle's targets, orderly shutdown.
    (void)check_recording(recordings[index(a)], side + "_", side + ".candump.log");
  }

  // Where the hands were: the drives' reported joints, cycle by cycle.
  const CsvByName entries(log_);
  ASSERT_GT(entries.rows.size(), 100U);
  EXPECT_EQ(entries.count("status", "holding: non-finite value"), 0U);
  testing::WidthDeviation carried;
  std::array<double, 2> pick_error{-1.0, -1.0};
  std::array<double, 2> place_error{-1.0, -1.0};
  for (const auto& row : entries.rows) {
    if (row.at("status") != "tracking" && row.at("status") != "finished") continue;
    const double phase = std::stod(row.at("phase"));
    std::array<Vec<double, 3>, 2> hand;
    for (const Arm a : {Arm::Left, Arm::Right}) {
      const std::string prefix = a == Arm::Left ? "left_" : "right_";
      Vec<double, 7> q;
      for (int j = 0; j < 7; ++j)
        q[j] = std::stod(row.at(prefix + "measured_q" + std::to_string(j + 1)));
      RigidTransform<double> pose;
      ASSERT_EQ(forward_kinematics(chains_[index(a)], q, pose), Status::Ok);
      hand[index(a)] = pose.translation;
    }
    for (std::size_t h = 0; h < 2; ++h) {
      if (pick_error[h] < 0.0 && phase >= demonstrated.lifted) {
        pick_error[h] = (hand[h] - demonstrated.hold(h, demos.box_position[0] + moved,
                                                     demos.box_orientation[0]))
                            .norm();
      }
      if (place_error[h] < 0.0 && phase >= demonstrated.placed) {
        place_error[h] = (hand[h] - demonstrated.hold(h, demos.box_position[1] + moved,
                                                      demos.box_orientation[1]))
                             .norm();
      }
    }
    if (phase >= demonstrated.lifted && phase <= demonstrated.placed)
      carried.add((hand[0] - hand[1]).norm() - demonstrated.width);
  }
  std::printf(
      "box carried (phases %.3f-%.3f, %zu cycles): the hands' distance - the demonstrated %.4f "
      "m: rms %.4f m, max %.4f m; the hands from their holds on the moved box: lifted %.4f, "
      "%.4f m, placed %.4f, %.4f m\n",
      demonstrated.lifted, demonstrated.placed, carried.samples, demonstrated.width, carried.rms(),
      carried.max, pick_error[0], pick_error[1], place_error[0], place_error[1]);
  EXPECT_GT(carried.samples, 50U);
  EXPECT_LT(carried.max, 0.01);
  // 2 cm to the holds on a box moved 7 cm: measured 1.6 cm at 4 ms (2.2 cm at 20 ms, a period
  // this test is not run at: CMakeLists.txt).
  for (std::size_t h = 0; h < 2; ++h) {
    EXPECT_GE(pick_error[h], 0.0) << "the box was never lifted";
    EXPECT_LT(pick_error[h], 0.02) << h;
    EXPECT_GE(place_error[h], 0.0) << "the box was never placed";
    EXPECT_LT(place_error[h], 0.02) << h;
  }
}

}  // namespace
}  // namespace birp::runtime
