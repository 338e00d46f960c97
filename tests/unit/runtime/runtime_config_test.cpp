// birp-runtime's settings: the configuration file (TOML) and the command line over it.
#include <cmath>
#include <cstdlib>
#include <drivers/arm_config.hpp>
#include <fstream>
#include <runtime_config.hpp>
#include <runtime_options.hpp>
#include <sstream>
#include <sys/wait.h>
#include <task_file.hpp>
#include <temp_dir.hpp>

#include <gtest/gtest.h>

#include <birp/curi_arms.hpp>

namespace birp::runtime::app {
namespace {

using birp::testing::TempDir;

std::string write(const TempDir& dir, const std::string& name, const std::string& text) {
  const std::string path = (dir / name).string();
  std::ofstream(path) << text;
  return path;
}

std::string read(const std::string& path) {
  std::ifstream in(path);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

ParseResult parse(std::vector<std::string> args, RuntimeOptions& o) {
  args.insert(args.begin(), "birp-runtime");
  std::vector<const char*> argv;
  for (const std::string& a : args)
    argv.push_back(a.c_str());
  return parse_runtime_options(static_cast<int>(argv.size()), argv.data(), o);
}

// The shipped configuration says what the built-in defaults are: CURI's drive map, the robot
// description's limits, the loop's settings.
TEST(RuntimeConfig, TheShippedFileHoldsTheBuiltInDefaults) {
  RuntimeOptions o;
  std::string error;
  ASSERT_TRUE(read_runtime_config(BIRP_DEFAULT_RUNTIME_CONFIG, o, error)) << error;
  const RuntimeOptions defaults;
  EXPECT_EQ(o.model, "/etc/birp/model.birp");
  EXPECT_EQ(o.mode, defaults.mode);
  EXPECT_EQ(o.follower, Arm::Right);
  EXPECT_EQ(o.follower_bus, "can0");
  EXPECT_EQ(o.leader_bus, "can1");
  EXPECT_EQ(o.cycle_ns, defaults.cycle_ns);
  EXPECT_EQ(o.horizon, defaults.horizon);
  EXPECT_EQ(o.duration_s, defaults.duration_s);
  EXPECT_EQ(o.until_finished, defaults.until_finished);
  EXPECT_EQ(o.log, defaults.log);
  EXPECT_EQ(o.bitrate, defaults.bitrate);
  EXPECT_EQ(o.leader_base_id, defaults.leader_base_id);
  EXPECT_EQ(o.leader_format, defaults.leader_format);
  EXPECT_EQ(o.leader_rate_hz, defaults.leader_rate_hz);
  EXPECT_EQ(o.stale_ms, defaults.stale_ms);
  EXPECT_EQ(o.heartbeat_ms, defaults.heartbeat_ms);
  EXPECT_EQ(o.heartbeat_timeout_ms, defaults.heartbeat_timeout_ms);
  EXPECT_EQ(o.feedback_miss_limit, defaults.feedback_miss_limit);
  EXPECT_EQ(o.realtime, defaults.realtime);
  EXPECT_EQ(o.priority, defaults.priority);
  ASSERT_TRUE(o.joints.has_value());
  const drivers::ArmConfig curi = drivers::curi_arm_config();
  const auto& description = curi::arm_joints(curi::Side::Right);
  for (std::size_t j = 0; j < o.joints->size(); ++j) {
    const JointSettings& s = (*o.joints)[j];
    EXPECT_EQ(s.node_id, curi.joints[j].node_id) << j;
    EXPECT_NEAR(s.scaling.counts_per_radian, curi.joints[j].scaling.counts_per_radian, 1e-9) << j;
    EXPECT_EQ(s.scaling.gear_ratio, curi.joints[j].scaling.gear_ratio) << j;
    EXPECT_EQ(s.scaling.offset, curi.joints[j].scaling.offset) << j;
    EXPECT_EQ(s.scaling.direction, curi.joints[j].scaling.direction) << j;
    EXPECT_EQ(s.lower, description[j].lower) << j;
    EXPECT_EQ(s.upper, description[j].upper) << j;
  }
}

TEST(RuntimeConfig, TheCommandLineOverridesTheFileAndPathsAreRelativeToIt) {
  const TempDir dir;
  const std::string config = write(dir, "robot.toml", R"(model = "pour.birp"
arm = "left"
coordination = "independent"
follower_bus = "can0"
leader_bus = "can1"
horizon = 30
[task]
start_left = [0.5, 0.3, 1.0]
objects = [[0.7, 0.0, 0.9], [0.6, 0.1, 0.9, 0.0, 0.0, 0.6, 0.8]]
)");
  RuntimeOptions o;
  ASSERT_EQ(
      parse({"--horizon", "40", "--config", config, "--object", "1,2,3", "--leader-bus", "vcan1"},
            o),
      ParseResult::Run);
  EXPECT_EQ(o.model, (dir / "pour.birp").string());
  EXPECT_EQ(o.follower, Arm::Left);
  EXPECT_EQ(o.coordination, OnlineCoordination::Independent);
  EXPECT_EQ(o.follower_bus, "can0");
  EXPECT_EQ(o.leader_bus, "vcan1");  // the command line's
  EXPECT_EQ(o.horizon, 40U);         // also when given before --config
  ASSERT_TRUE(o.start[index(Arm::Left)].has_value());
  EXPECT_EQ(*o.start[index(Arm::Left)], (Vec<double, 3>(0.5, 0.3, 1.0)));
  ASSERT_EQ(o.objects.size(), 1U);  // the command line's list replaces the file's
  EXPECT_EQ(o.objects[0].position, (Vec<double, 3>(1, 2, 3)));
  EXPECT_TRUE(o.objects[0].orientation.isApprox(Eigen::Quaterniond::Identity()));
  EXPECT_FALSE(o.joints.has_value());
  EXPECT_EQ(o.config, config);

  RuntimeOptions twice;
  EXPECT_EQ(parse({"--config", config, "--config", config}, twice), ParseResult::BadInput);
  const std::string quiet = write(dir, "quiet.toml", "realtime = false\nuntil_finished = true\n");
  const std::vector<std::string> required{"m.birp", "--follower-bus", "a",   "--leader-bus",
                                          "b",      "--arm",          "left"};
  std::vector<std::string> args{"--config", quiet};
  args.insert(args.end(), required.begin(), required.end());
  RuntimeOptions as_filed;
  ASSERT_EQ(parse(args, as_filed), ParseResult::Run);
  EXPECT_FALSE(as_filed.realtime);
  EXPECT_TRUE(as_filed.until_finished);
  EXPECT_EQ(as_filed.coordination, OnlineCoordination::AsFitted);  // the default
  args.insert(args.end(),
              {"--realtime", "--no-until-finished", "--coordination", "relative-frames"});
  RuntimeOptions undone;
  ASSERT_EQ(parse(args, undone), ParseResult::Run);
  EXPECT_TRUE(undone.realtime);
  EXPECT_FALSE(undone.until_finished);
  EXPECT_EQ(undone.coordination, OnlineCoordination::RelativeFrames);
  args.insert(args.end(), {"--coordination", "telepathy"});
  RuntimeOptions unknown;
  EXPECT_EQ(parse(args, unknown), ParseResult::BadInput);

  RuntimeOptions without;
  ASSERT_EQ(parse({"--config", config}, without), ParseResult::Run);
  EXPECT_EQ(without.horizon, 30U);
  ASSERT_EQ(without.objects.size(), 2U);
  EXPECT_EQ(without.objects[1].position, (Vec<double, 3>(0.6, 0.1, 0.9)));
  EXPECT_TRUE(without.objects[1].orientation.isApprox(Eigen::Quaterniond(0.8, 0, 0, 0.6)));
}

// A task file as birp fit writes it, from the configuration's [task] or from --task; the frames
// given beside it replace its own.
TEST(RuntimeConfig, ATaskFileGivesTheFramesAndTheOthersReplaceThem) {
  const TempDir dir;
  constexpr const char* kRequired =
      "model = \"m.birp\"\narm = \"left\"\nfollower_bus = \"a\"\nleader_bus = \"b\"\n";
  const std::string required = write(dir, "required.toml", kRequired);
  write(dir, "pour.task.json", R"({"dimension": 3,
 "start": {"left": [0.62, 0.25, 1.05], "right": [0.62, -0.25, 1.05]},
 "end": {"left": [0.8, 0.15, 1.15], "right": [0.8, -0.15, 1.15]},
 "objects": [{"name": "cup", "position": [0.75, 0.0, 0.95], "orientation": [0, 0, 0.6, 0.8]},
             {"name": "cup@end", "position": [0.7, 0.1, 0.9]}]})");
  const std::string config = write(
      dir, "robot.toml",
      std::string(kRequired) + "[task]\nfile = \"pour.task.json\"\nend_right = [0.9, 0.0, 1.0]\n");
  RuntimeOptions o;
  ASSERT_EQ(parse({"--config", config, "--start-left", "0.5,0.2,1.0"}, o), ParseResult::Run);
  EXPECT_EQ(*o.start[index(Arm::Left)], (Vec<double, 3>(0.5, 0.2, 1.0)));  // the command line's
  EXPECT_EQ(*o.start[index(Arm::Right)], (Vec<double, 3>(0.62, -0.25, 1.05)));
  EXPECT_EQ(*o.end[index(Arm::Left)], (Vec<double, 3>(0.8, 0.15, 1.15)));
  EXPECT_EQ(*o.end[index(Arm::Right)], (Vec<double, 3>(0.9, 0.0, 1.0)));  // the file's [task]
  ASSERT_EQ(o.objects.size(), 2U);
  EXPECT_EQ(o.objects[0].position, (Vec<double, 3>(0.75, 0.0, 0.95)));
  EXPECT_TRUE(o.objects[0].orientation.isApprox(Eigen::Quaterniond(0.8, 0, 0, 0.6)));
  EXPECT_TRUE(o.objects[1].orientation.isApprox(Eigen::Quaterniond::Identity()));

  RuntimeOptions from_option;
  ASSERT_EQ(parse({"--config", required, "--task", (dir / "pour.task.json").string(), "--object",
                   "1,2,3"},
                  from_option),
            ParseResult::Run);
  EXPECT_EQ(*from_option.end[index(Arm::Right)], (Vec<double, 3>(0.8, -0.15, 1.15)));
  ASSERT_EQ(from_option.objects.size(), 1U);  // --object replaces the file's list
  EXPECT_EQ(from_option.objects[0].position, (Vec<double, 3>(1, 2, 3)));

  const std::string hands = R"("start": {"left": [0, 0, 1], "right": [0, 0, 1]},
 "end": {"left": [0, 0, 1], "right": [0, 0, 1]})";
  const std::vector<std::pair<std::string, std::string>> bad{
      {"{\"dimension\": 3,", "not JSON"},
      {"{\"dimension\": 2, " + hands + "}",
       "dimension: the runtime runs 3-D models, this task is 2-D"},
      {"{\"dimension\": 3}", "start: is missing"},
      {R"({"dimension": 3, "start": {"left": [0, 0, 1]}, "end": {}})", "start.right: is missing"},
      {R"({"dimension": 3, "start": {"left": [0, 0], "right": [0, 0, 1]}})",
       "start.left: must be an array of 3 numbers"},
      {"{\"dimension\": 3, " + hands + R"(, "objects": [{"position": [1, 2, 1e999]}]})",
       "not JSON: [json.exception.out_of_range.406] number overflow"},
      {"{\"dimension\": 3, " + hands + R"(, "objects": [{"position": [1, 2, "3"]}]})",
       "objects[0].position: must be an array of 3 finite numbers"},
      {"{\"dimension\": 3, " + hands + R"(, "objects": [{"name": "cup"}]})",
       "objects[0].position: is missing"},
      {"{\"dimension\": 3, " + hands +
           R"(, "objects": [{"position": [1, 2, 3], "orientation": [0, 0, 0, 2]}]})",
       "objects[0].orientation: is not a unit quaternion"},
      {"{\"dimension\": 3, " + hands + R"(, "objects": {"cup": 1}})", "objects: must be an array"}};
  for (const auto& [text, message] : bad) {
    const std::string path = write(dir, "bad.task.json", text);
    RuntimeOptions r;
    EXPECT_EQ(parse({"--config", required, "--task", path}, r), ParseResult::BadInput) << text;
    std::string error;
    EXPECT_FALSE(read_task_file(path, r, error));
    EXPECT_NE(error.find(path + ": " + message), std::string::npos) << text << "\n-> " << error;
  }
  const std::string missing = write(dir, "missing.toml", "[task]\nfile = \"nowhere.json\"\n");
  std::string error;
  RuntimeOptions r;
  EXPECT_FALSE(read_runtime_config(missing, r, error));
  EXPECT_NE(error.find(missing + ":2:8: task.file: cannot read the task: cannot open"),
            std::string::npos)
      << error;
}

// Every refusal names the file, the line and the key.
TEST(RuntimeConfig, BadFilesAreRefusedNamingFileLineAndKey) {
  const TempDir dir;
  const std::vector<std::pair<std::string, std::string>> keys{
      {"node_id", "1"},      {"counts_per_radian", "1000.0"},
      {"gear_ratio", "1.0"}, {"offset", "0.0"},
      {"direction", "1"},    {"lower", "-1.0"},
      {"upper", "1.0"}};
  // Seven [[joints]], the first one's `key` at `value` (left out when empty), then `extra`.
  const auto joints = [&](const std::string& key, const std::string& value,
                          const std::string& extra = "") {
    std::string text;
    for (std::size_t j = 0; j < 7; ++j) {
      text += "[[joints]]\n";
      // The other joints within their own limits (joint 4's and joint 6's exclude -1 and 1).
      const JointDescription& limits = curi::arm_joints(curi::Side::Left)[j];
      for (const auto& [k, v] : keys) {
        std::string used = j == 0 && k == key ? value : v;
        if (j > 0 && k == "lower") used = std::to_string(limits.lower);
        if (j > 0 && k == "upper") used = std::to_string(limits.upper);
        if (!used.empty()) text += k + " = " + used + "\n";
      }
      if (j == 0) text += extra;
    }
    return text;
  };
  const std::vector<std::pair<std::string, std::string>> bad{
      {"model = \"m.birp\"\nhorizn = 30\n", ":2:1: horizn: unknown key"},
      {"horizon = \"thirty\"\n", ":1:11: horizon: must be an integer"},
      {"horizon = 30.5\n", ":1:11: horizon: must be an integer"},
      {"horizon = 500\n", ":1:11: horizon: 500 is outside [1, 100]"},
      {"bitrate = 5\n", ":1:11: bitrate: 5 is outside [10000, 8000000]"},
      {"arm = \"middle\"\n", ":1:7: arm: must be \"left\" or \"right\""},
      {"coordination = 1\n",
       ":1:16: coordination: must be \"as-fitted\", \"relative-frames\" or \"independent\""},
      {"realtime = 1\n", ":1:12: realtime: must be true or false"},
      {"horizon = \n", ":1:"},  // a syntax error, with toml++'s description
      {"[[[1]]]\n",
       ":1:3: Error while parsing key: expected bare key starting character"},  // toml++ 3.3
                                                                                // asserted here
      {"horizon = 30\n:\xd0\x84[\n", ":2:2: non-ASCII text"},                   // UB in toml++ 3.3
      {"[task]\nstart_left = [1, 2]\n", ":2:14: task.start_left: must be an array of 3 numbers"},
      {"[task]\nstart_lefft = [1, 2, 3]\n", ":2:1: task.start_lefft: unknown key"},
      {"[task]\nobjects = [[1, 2, 3], [1, nan, 3]]\n",
       ":2:27: task.objects[1]: must be a finite number"},
      {"[task]\nobjects = [[1, 2, 3, 0, 0, 0, 2]]\n",
       ":2:12: task.objects[0]: its quaternion [qx, qy, qz, qw] is not a unit one"},
      {"[task]\nobjects = [[1, 2, 3, 0]]\n",
       ":2:12: task.objects[0]: must be [x, y, z] or [x, y, z, qx, qy, qz, qw] (m)"},
      {"[[joints]]\nnode_id = 1\n", ":1:1: joints: must be 7 [[joints]] tables"},
      {joints("", "") + "[[joints]]\nnode_id = 8\n", ":1:1: joints: must be 7"},
      {joints("node_id", "0"), ":2:11: joints[0].node_id: 0 is outside [1, 127]"},
      {joints("lower", "-3.0"), ":7:9: joints[0].lower: -3 is outside [-2.8973, 2.8973]"},
      {joints("upper", "-2.0"), ":8:9: joints[0].upper: must exceed lower"},
      {joints("gear_ratio", ""), ":1:1: joints[0].gear_ratio: is required"},
      {joints("direction", "0"), ":6:13: joints[0].direction: must be 1 or -1"},
      {joints("node_id", "1", "speed = 2\n"), ":9:1: joints[0].speed: unknown key"}};
  {
    RuntimeOptions o;
    std::string error;
    ASSERT_TRUE(read_runtime_config(write(dir, "good.toml", joints("", "")), o, error)) << error;
    ASSERT_TRUE(o.joints.has_value());
    EXPECT_EQ((*o.joints)[6].scaling.counts_per_radian, 1000.0);
  }
  for (const auto& [text, message] : bad) {
    const std::string path = write(dir, "bad.toml", text);
    RuntimeOptions o;
    std::string error;
    EXPECT_FALSE(read_runtime_config(path, o, error)) << text;
    EXPECT_NE(error.find(path + message), std::string::npos) << text << "\n-> " << error;
  }
  RuntimeOptions o;
  std::string error;
  EXPECT_FALSE(read_runtime_config((dir / "missing.toml").string(), o, error));
  EXPECT_NE(error.find("cannot read the configuration"), std::string::npos) << error;
  EXPECT_FALSE(read_runtime_config(dir.path().string(), o, error));
  EXPECT_NE(error.find("is a directory"), std::string::npos) << error;
}

TEST(RuntimeOptions, BadCommandLinesAreRefusedNamingTheOption) {
  const std::vector<std::string> base{"m.birp", "--follower-bus", "vcan0", "--leader-bus",
                                      "vcan1",  "--arm",          "left"};
  RuntimeOptions ok;
  ASSERT_EQ(parse(base, ok), ParseResult::Run);
  EXPECT_EQ(ok.model, "m.birp");
  const std::vector<std::vector<std::string>> bad{{"--arm", "middle"},
                                                  {"--horizon", "0"},
                                                  {"--horizon", "101"},
                                                  {"--cycle-us", "50"},
                                                  {"--cycle-us", "2000.5"},
                                                  {"--start-left", "1,2"},
                                                  {"--object", "1,nan,3"},
                                                  {"--object", "1,2,3,0,0,0,2"},
                                                  {"--task", "missing.task.json"},
                                                  {"--bogus"},
                                                  {"--bitrate", "fast"},
                                                  {"--priority", "100"},
                                                  {"--leader-format", "can"},
                                                  {"--heartbeat-timeout-ms", "50"},
                                                  {"second.birp"}};
  for (const std::vector<std::string>& extra : bad) {
    std::vector<std::string> args = base;
    args.insert(args.end(), extra.begin(), extra.end());
    RuntimeOptions o;
    EXPECT_EQ(parse(args, o), ParseResult::BadInput) << extra[0];
  }
  RuntimeOptions none;
  EXPECT_EQ(parse({}, none), ParseResult::BadInput);
  RuntimeOptions help;
  EXPECT_EQ(parse({"--help"}, help), ParseResult::Help);
  RuntimeOptions hex;
  std::vector<std::string> args = base;
  args.insert(args.end(), {"--leader-base-id", "0x700", "--cycle-us", "2000", "--no-realtime"});
  args.insert(args.end(),
              {"--object", "1,2,3", "--object", "4,5,6", "--horizon", "20", "--horizon", "25"});
  ASSERT_EQ(parse(args, hex), ParseResult::Run);
  EXPECT_EQ(hex.objects.size(), 2U);  // repeatable
  EXPECT_EQ(hex.horizon, 25U);        // the later one
  EXPECT_EQ(hex.leader_base_id, 0x700U);
  EXPECT_EQ(hex.cycle_ns, 2'000'000);
  EXPECT_FALSE(hex.realtime);
}

// Leader-follower takes a follower's bus, a leader's and an arm; synergistic a bus per arm. A
// setting of the other mode would be ignored: it is refused instead.
TEST(RuntimeOptions, EachModeTakesItsOwnBusesAndRefusesTheOthers) {
  const std::vector<std::string> both{"m.birp", "--mode",      "synergistic", "--left-bus",
                                      "can0",   "--right-bus", "can1"};
  RuntimeOptions o;
  ASSERT_EQ(parse(both, o), ParseResult::Run);
  EXPECT_EQ(o.mode, ControlMode::Synergistic);
  EXPECT_EQ(o.arm_bus[index(Arm::Left)], "can0");
  EXPECT_EQ(o.arm_bus[index(Arm::Right)], "can1");
  EXPECT_FALSE(o.follower.has_value());
  const std::vector<std::vector<std::string>> bad{
      {"m.birp", "--mode", "synergistic", "--left-bus", "can0", "--right-bus", "can0"},
      {"m.birp", "--mode", "synergistic", "--left-bus", "can0"},
      {"m.birp", "--mode", "synergistic", "--left-bus", "can0", "--right-bus", "can1", "--arm",
       "left"},
      {"m.birp", "--mode", "synergistic", "--left-bus", "can0", "--right-bus", "can1",
       "--leader-bus", "can2"},
      {"m.birp", "--follower-bus", "can0", "--leader-bus", "can1", "--arm", "left", "--left-bus",
       "can2"},
      {"m.birp", "--mode", "tracking", "--left-bus", "can0", "--right-bus", "can1"}};
  for (const std::vector<std::string>& args : bad) {
    RuntimeOptions r;
    EXPECT_EQ(parse(args, r), ParseResult::BadInput) << args.size();
  }
  const TempDir dir;
  const std::string config = write(dir, "two.toml",
                                   "model = \"m.birp\"\nmode = \"synergistic\"\n"
                                   "left_bus = \"can0\"\nright_bus = \"can1\"\n");
  RuntimeOptions filed;
  ASSERT_EQ(parse({"--config", config}, filed), ParseResult::Run);
  EXPECT_EQ(filed.mode, ControlMode::Synergistic);
  EXPECT_EQ(filed.arm_bus[index(Arm::Right)], "can1");
  // The shipped file names leader-follower's buses: --mode synergistic sets them aside.
  RuntimeOptions switched;
  ASSERT_EQ(parse({"--config", BIRP_DEFAULT_RUNTIME_CONFIG, "--mode", "synergistic", "--left-bus",
                   "can0", "--right-bus", "can1"},
                  switched),
            ParseResult::Run);
  EXPECT_TRUE(switched.follower_bus.empty());
  EXPECT_FALSE(switched.follower.has_value());
  RuntimeOptions back;
  ASSERT_EQ(parse({"--config", config, "--mode", "leader-follower", "--follower-bus", "can0",
                   "--leader-bus", "can1", "--arm", "left"},
                  back),
            ParseResult::Run);
  EXPECT_TRUE(back.arm_bus[index(Arm::Left)].empty());
  // One source naming both modes' buses conflicts.
  const std::string both_modes = write(dir, "both.toml",
                                       "model = \"m.birp\"\nmode = \"synergistic\"\n"
                                       "left_bus = \"can0\"\nright_bus = \"can1\"\n"
                                       "leader_bus = \"can2\"\n");
  RuntimeOptions conflicting;
  EXPECT_EQ(parse({"--config", both_modes}, conflicting), ParseResult::BadInput);
  const std::string wrong = write(dir, "wrong.toml", "mode = \"both\"\n");
  RuntimeOptions refused;
  EXPECT_EQ(parse({"--config", wrong}, refused), ParseResult::BadInput);
}

// The program refuses a bad configuration before it touches a bus: the interfaces named here do
// not exist, so getting past the check would end in another error.
TEST(RuntimeOptions, TheProgramRefusesABadConfigurationBeforeTheBus) {
  const TempDir dir;
  const std::string config = write(dir, "robot.toml",
                                   "model = \"missing.birp\"\narm = \"left\"\n"
                                   "follower_bus = \"nosuchcan0\"\nleader_bus = \"nosuchcan1\"\n");
  const std::string out = (dir / "stderr.txt").string();
  const auto run = [&](const std::string& args) {
    const std::string command = std::string(BIRP_RUNTIME_LAUNCHER) + " '" + BIRP_RUNTIME_PATH +
                                "' " + args + " 2>'" + out + "' >/dev/null";
    const int status = std::system(command.c_str());
    return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  };
  EXPECT_EQ(run("--config '" + config + "'"), 2);
  EXPECT_NE(read(out).find("cannot read the model blob"), std::string::npos) << read(out);
  // --check: the golden model bound to a task and the bus load computed, then exit 0, with the
  // interfaces (which do not exist) never opened.
  const std::string good =
      write(dir, "good.toml",
            "model = \"" + std::string(BIRP_GOLDEN_DIR) +
                "/model_v1_d3.birp\"\narm = \"left\"\n"
                "coordination = \"relative-frames\"\n"  // it has a relative-motion cost
                "follower_bus = \"nosuchcan0\"\nleader_bus = \"nosuchcan1\"\n"
                "[task]\nstart_left = [0.6, 0.2, 1.0]\nend_left = [0.7, 0.1, 1.1]\n");
  EXPECT_EQ(run("--config '" + good + "' --check"), 0) << read(out);
  EXPECT_EQ(run("--config '" + good + "'"), 1) << read(out);  // without --check: no such bus
  // The same frames from a task file as birp fit writes it.
  const std::string buses =
      write(dir, "buses.toml",
            "model = \"" + std::string(BIRP_GOLDEN_DIR) +
                "/model_v1_d3.birp\"\narm = \"left\"\n"
                "coordination = \"relative-frames\"\n"  // it has a relative-motion cost
                "follower_bus = \"nosuchcan0\"\nleader_bus = \"nosuchcan1\"\n");
  const std::string task =
      write(dir, "m.task.json",
            R"({"dimension": 3, "start": {"left": [0.6, 0.2, 1.0], "right": [0.6, -0.2, 1.0]},
                "end": {"left": [0.7, 0.1, 1.1], "right": [0.7, -0.1, 1.1]}, "objects": []})");
  EXPECT_EQ(run("--config '" + buses + "' --check"), 2);  // no frames: refused
  EXPECT_NE(read(out).find("the model uses this frame: give --start-left"), std::string::npos)
      << read(out);
  EXPECT_EQ(run("--config '" + buses + "' --task '" + task + "' --check"), 0) << read(out);
  // Both arms: every frame either arm's model uses (the right arm's object), then valid.
  // (Appended, not "'" + std::string: GCC 12 warns of an overlapping memcpy there, wrongly.)
  std::string synergistic = "'";
  synergistic += std::string(BIRP_GOLDEN_DIR) +
                 "/model_v1_d3.birp' --mode synergistic --left-bus nosuchcan0 --right-bus "
                 "nosuchcan1 --coordination relative-frames --task '";
  synergistic += task + "'";
  EXPECT_EQ(run(synergistic + " --check"), 2);
  EXPECT_NE(read(out).find("the model uses object 1: give 2 --object frames"), std::string::npos)
      << read(out);
  EXPECT_EQ(run(synergistic + " --object 0.7,0,1 --object 0.7,0,1 --check"), 0) << read(out);
  const std::string bad = write(dir, "bad.toml", "[drives]\nheartbeat_ms = 100\n");
  EXPECT_EQ(run("--config '" + bad + "'"), 2);
  EXPECT_NE(read(out).find(bad + ":1:2: drives: unknown key"), std::string::npos) << read(out);
}

}  // namespace
}  // namespace birp::runtime::app
