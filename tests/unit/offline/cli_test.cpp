// `birp` as a user runs it: exit statuses, messages, and what is (not) written.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <sstream>
#include <sys/wait.h>
#include <vector>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "temp_dir.hpp"

namespace {

using birp::testing::TempDir;

const std::string kTake =
    std::string(BIRP_SHARED_DIR) + "/data/optitrack/Take 2023-03-29 06.23.40 PM.csv";

std::string read(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

struct CliRun {
  int status = -1;
  std::string out;
  std::string err;
};

// Runs `birp ARGS` in `dir` (through the emulator in a cross build: BIRP_CLI_LAUNCHER).
CliRun birp(const TempDir& dir, const std::string& args) {
  const std::string command = "cd '" + dir.path().string() + "' && " + BIRP_CLI_LAUNCHER + " '" +
                              BIRP_CLI + "' " + args + " >stdout.txt 2>stderr.txt";
  const int raw = std::system(command.c_str());
  CliRun r;
  r.status = WIFEXITED(raw) ? WEXITSTATUS(raw) : -1;
  r.out = read(dir / "stdout.txt");
  r.err = read(dir / "stderr.txt");
  return r;
}

std::size_t lines(const std::string& text) {
  return static_cast<std::size_t>(std::count(text.begin(), text.end(), '\n'));
}

TEST(Cli, EveryCommandHasHelp) {
  const TempDir dir;
  for (const std::string command : {"import", "synth", "fit", "inspect", "generate", "plot",
                                    "paper", "sweep", "meet", "fk", "ik", "review"}) {
    const CliRun r = birp(dir, command + " --help");
    EXPECT_EQ(r.status, 0) << command;
    EXPECT_NE(r.out.find("usage: birp " + command), std::string::npos) << command;
    EXPECT_NE(r.out.find("--help"), std::string::npos) << command;
  }
  EXPECT_EQ(birp(dir, "--help").status, 0);
}

TEST(Cli, BadCommandLinesExitWithTwoAndSayWhy) {
  const TempDir dir;
  EXPECT_EQ(birp(dir, "").status, 2);
  EXPECT_EQ(birp(dir, "frobnicate").status, 2);
  CliRun r = birp(dir, "fit");
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.err.find("expected 1 argument(s), got 0"), std::string::npos) << r.err;
  r = birp(dir, "fit demos.csv -o m.birp --bogus");
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.err.find("The following argument was not expected: --bogus"), std::string::npos)
      << r.err;
  r = birp(dir, "synth bezier2d -o d.csv --demos");
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.err.find("--demos: 1 required N missing"), std::string::npos) << r.err;
  r = birp(dir, "fk --q ready --arm left --arm right");
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.err.find("--arm: At Most 1 required but received 2"), std::string::npos) << r.err;
  r = birp(dir, "fk --q ready --json=0");  // a flag takes no value
  EXPECT_EQ(r.status, 2);
  EXPECT_EQ(r.out, "");
  r = birp(dir, "synth bezier2d -o d.csv --demos 3");  // the paper's set is fixed
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.err.find("--demos is for pouring and box"), std::string::npos) << r.err;
  EXPECT_FALSE(std::filesystem::exists(dir / "d.csv"));
  // Settings the blob could not hold are refused before the demonstrations are even read.
  // So are absurd ones, which it refuses as implausible (they made no motion, or one of 1e35 m).
  for (const std::string bad :
       {"--control-cost 0", "--samples 1", "--tolerance -1", "--min-precision 10 --max-precision 1",
        "--sigma-ctrl -2", "--control-cost 1e38", "--sigma-ctrl 1e38", "--max-precision 1e38",
        "--sigma-repr 1e38", "--sigma-repr 0"}) {
    r = birp(dir, "fit missing.csv -o m.birp " + bad);
    EXPECT_EQ(r.status, 2) << bad;
    EXPECT_NE(r.err.find(" must be "), std::string::npos) << bad << ": " << r.err;
  }
  // Not-a-number and infinity are refused wherever a number is read.
  r = birp(dir, "synth pouring -o d.csv --demos nan");
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.err.find("'nan' is not a number"), std::string::npos) << r.err;
  ASSERT_EQ(birp(dir, "synth bezier2d -o d.csv").status, 0);
  r = birp(dir, "plot --motion d.csv --meet nan,0 -o p.svg");
  EXPECT_NE(r.status, 0);
  EXPECT_NE(r.err.find("'nan,0' is not 2 comma-separated numbers"), std::string::npos) << r.err;
  EXPECT_FALSE(std::filesystem::exists(dir / "p.svg"));
  // A directory or a device where a file belongs: a message, not an exception's name.
  const std::string folder = dir.path().string();
  const std::vector<std::pair<std::string, std::string>> not_files{
      {"inspect " + folder, folder + " is a directory, not a file"},
      {"inspect /dev/zero", "/dev/zero is not a regular file"},
      {"import motive " + folder + " --left L --right R -o y.csv", " is a directory, not a file"}};
  for (const auto& [args, message] : not_files) {
    r = birp(dir, args);
    EXPECT_EQ(r.status, 1) << args;
    EXPECT_NE(r.err.find(message), std::string::npos) << args << ": " << r.err;
  }
  r = birp(dir, "fit missing.csv -o m.birp");
  EXPECT_EQ(r.status, 1);
  EXPECT_NE(r.err.find("cannot open missing.csv"), std::string::npos) << r.err;
  EXPECT_FALSE(std::filesystem::exists(dir / "m.birp"));
}

// The robot description's commands: what they refuse, and why (their numbers are checked against
// independent kinematics by kinematics_cli_test.py).
TEST(Cli, KinematicsRefusesBadInputNamingTheOption) {
  const TempDir dir;
  const std::vector<std::pair<std::string, std::string>> bad{
      {"fk", "--q is required"},
      {"fk --q 0,0,0,-1,0,1", "--q: '0,0,0,-1,0,1' is not 7 comma-separated numbers"},
      {"fk --q 0,0,0,-1,0,1,inf", "is not 7 comma-separated numbers"},
      {"fk --q 0,0,0,0,0,1,0", "--q: joint 4 at 0 rad is outside its range [-3.0718, -0.0698]"},
      {"fk --q ready --arm middle", "--arm: 'middle' is not one of left, right"},
      {"fk --q ready --mount v3", "--mount: 'v3' is not one of v2, v1"},
      {"fk --q ready --tool gripper", "--tool: 'gripper' is not one of flange, hand, tcp"},
      {"fk --q ready --frame world", "--frame: 'world' is not one of base, link0"},
      {"fk --q ready --torso 0,0.6,0",
       "--torso: 0.6 rad is outside torso_actuated_joint2's range [-1.2, 0.5]"},
      {"ik", "--pose is required"},
      {"ik --pose 0.5,0.3", "--pose: '0.5,0.3' is not 3 comma-separated numbers"},
      {"ik --pose 0.5,0.3,1,0,0,0", "is not 3 comma-separated numbers"},
      {"ik --pose 0.5,0.3,1,0,0,0,0.9", "--pose: the quaternion's norm is 0.9, not 1"},
      {"ik --pose 0.5,0.3,1 --seed 0,0,0,-1,0,4,0", "--seed: joint 6 at 4 rad is outside"},
      {"ik --pose 0.5,0.3,1 --iterations 0", "--iterations must be in [1, 100000]"}};
  for (const auto& [args, message] : bad) {
    const CliRun r = birp(dir, args);
    EXPECT_EQ(r.status, 2) << args;
    EXPECT_NE(r.err.find(message), std::string::npos) << args << ": " << r.err;
    EXPECT_EQ(r.out, "") << args;
  }
  // Out of reach is not a usage error: the closest posture is printed, the exit status is 1.
  const CliRun r = birp(dir, "ik --arm right --pose 0,0,3");
  EXPECT_EQ(r.status, 1);
  EXPECT_NE(r.out.find("right arm, mount v2, torso 0,0,0 rad, tool tcp: unreachable"),
            std::string::npos)
      << r.out;
  EXPECT_NE(r.err.find("the pose is out of reach: the closest posture found is "),
            std::string::npos)
      << r.err;
}

// The simulated arm's limits file for a posture, and the review of a run standing at it: the
// arm held where the motion's follower stays is 0 mm from the plan; a follower 5 cm off, 50 mm.
TEST(Cli, ReviewMeasuresARunAgainstItsMotion) {
  const TempDir dir;
  CliRun r = birp(dir, "ik --arm right --pose 0.65,-0.25,1.0 --json --sim-arm-limits limits.csv");
  ASSERT_EQ(r.status, 0) << r.err;
  const std::vector<double> q = nlohmann::json::parse(r.out).at("q").get<std::vector<double>>();
  std::istringstream limits(read(dir / "limits.csv"));
  std::string line;
  std::getline(limits, line);
  EXPECT_EQ(line, "min,max,max_velocity,initial");
  std::string run = "time_s,phase,status,arm_phase,leader_x,leader_y,leader_z,ref_x,ref_y,ref_z";
  for (int j = 1; j <= 7; ++j)
    run += ",measured_q" + std::to_string(j);
  run += "\n";
  std::string joints;
  for (std::size_t j = 0; std::getline(limits, line); ++j) {
    ASSERT_LT(j, q.size());
    EXPECT_DOUBLE_EQ(std::stod(line.substr(line.rfind(',') + 1)), q[j]) << line;
    joints.append(",").append(line, line.rfind(',') + 1);
  }
  for (const char* status : {"waiting for the leader", "tracking", "finished"})
    run += std::string("0.1,0.5,") + status + ",operation enabled,0,0,0,0.65,-0.25,1.0" + joints +
           "\n";
  std::ofstream(dir / "run.csv") << run;
  std::ofstream(dir / "motion.csv")
      << "demo,time,left_x,left_y,left_z,right_x,right_y,right_z\n"
         "0,0,0.6,0.2,1,0.65,-0.25,1.0\n0,1,0.6,0.2,1,0.65,-0.20,1.0\n";
  r = birp(dir, "review run.csv --motion motion.csv --arm right -o run.svg");
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_NE(r.out.find("3 cycles logged, 2 commanded"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("to the plan: RMS 25.0 mm"), std::string::npos) << r.out;  // half way
  EXPECT_NE(r.out.find("to the reference: RMS 0.0 mm"), std::string::npos) << r.out;
  EXPECT_NE(read(dir / "run.svg").find("<svg"), std::string::npos);
  const std::vector<std::pair<std::string, std::string>> bad{
      {"review run.csv --arm right", "--motion is required"},
      {"review run.csv --motion motion.csv", "--arm (the follower, or both) is required"},
      {"review run.csv --motion motion.csv --arm right --frame link0", "--frame: the motion"},
      {"review run.csv --motion motion.csv --arm right -o run.csv", "run.csv"},
      // The command line is refused before any file is read.
      {"review run.csv --motion nowhere.csv --arm lft",
       "--arm: 'lft' is not one of left, right, both"},
      {"review run.csv --motion nowhere.csv --arm both --tool paw", "--tool: 'paw' is not one of"}};
  for (const auto& [args, message] : bad) {
    r = birp(dir, args);
    EXPECT_EQ(r.status, 2) << args;
    EXPECT_NE(r.err.find(message), std::string::npos) << args << ": " << r.err;
  }
  r = birp(dir, "review motion.csv --motion motion.csv --arm right");
  EXPECT_EQ(r.status, 1);
  EXPECT_NE(r.err.find("motion.csv: no column 'status'"), std::string::npos) << r.err;
  r = birp(dir, "review run.csv --motion motion.csv --arm both");
  EXPECT_EQ(r.status, 1);
  EXPECT_NE(r.err.find("run.csv: no column 'left_arm_phase'"), std::string::npos) << r.err;
}

// A synergistic run's log has both arms' columns, prefixed: each hand against its plan, and the
// distance between the hands against the plan's.
TEST(Cli, ReviewMeasuresBothArmsOfASynergisticRun) {
  const TempDir dir;
  std::string header = "time_s,phase,status";
  std::string joints;
  for (const auto& [arm, pose] : {std::pair{"left", "0.6,0.2,1.0"}, {"right", "0.65,-0.25,1.0"}}) {
    const CliRun ik = birp(dir, std::string("ik --json --arm ") + arm + " --pose " + pose);
    ASSERT_EQ(ik.status, 0) << ik.err;
    // append, not operator+ on temporaries: GCC 12's -Wrestrict misfires on those (aarch64 -O2).
    for (const char* column : {"_arm_phase", "_ref_x", "_ref_y", "_ref_z"})
      header.append(",").append(arm).append(column);
    joints.append(",operation enabled,").append(pose);
    for (int j = 1; j <= 7; ++j)
      header.append(",").append(arm).append("_measured_q").append(std::to_string(j));
    for (const double q : nlohmann::json::parse(ik.out).at("q").get<std::vector<double>>())
      joints.append(",").append(std::to_string(q));
  }
  std::string run = header + "\n";
  for (const char* status : {"not started", "tracking", "finished"})
    run += std::string("0.1,0.5,") + status + joints + "\n";
  std::ofstream(dir / "run.csv") << run;
  std::ofstream(dir / "motion.csv")
      << "demo,time,left_x,left_y,left_z,right_x,right_y,right_z\n"
         "0,0,0.6,0.2,1,0.65,-0.25,1.0\n0,1,0.6,0.2,1,0.65,-0.20,1.0\n";
  CliRun r = birp(dir, "review run.csv --motion motion.csv --arm both -o run.svg");
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_NE(r.out.find("3 cycles logged, 2 commanded; both arms"), std::string::npos) << r.out;
  // The left hand is where its plan is; the right is half way from its plan's start to its end.
  EXPECT_NE(r.out.find("to the plan: RMS 0.0 mm"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("to the plan: RMS 25.0 mm"), std::string::npos) << r.out;
  // |(0.05, 0.45)| - |(0.05, 0.425)|, the right hand 25 mm further from the left than planned.
  EXPECT_NE(r.out.find("the hands' distance against the plan's: RMS 24.8 mm"), std::string::npos)
      << r.out;
  EXPECT_NE(read(dir / "run.svg").find("<svg"), std::string::npos);
  r = birp(dir, "review run.csv --motion motion.csv --arm both --json");
  ASSERT_EQ(r.status, 0) << r.err;
  const nlohmann::json j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j.at("right").at("distance_m").size(), 2U);
  EXPECT_NEAR(j.at("hand_distance_error_m")[0].get<double>(), 0.0248, 1e-4);
  r = birp(dir, "review run.csv --motion motion.csv --arm right");
  EXPECT_EQ(r.status, 1);
  EXPECT_NE(r.err.find("no column"), std::string::npos) << r.err;
}

// Box carrying, synergistic: synth, fit with every coordination, inspect, generate for a moved
// box, export the left hand for birp-leader, plot.
TEST(Cli, BoxCarryingPipeline) {
  const TempDir dir;
  ASSERT_EQ(birp(dir, "synth box --demos 6 -o box.csv").status, 0);
  CliRun r = birp(dir, "fit box.csv -o box.birp --coordination all --frames start,box,box@end");
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_NE(r.err.find("converged after"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("object 1 (box@end)"), std::string::npos) << r.err;
  EXPECT_EQ(r.err.find("warning"), std::string::npos) << r.err;  // K 5, P 4: within the runtime's
  ASSERT_TRUE(std::filesystem::exists(dir / "box.task.json"));
  r = birp(dir, "inspect box.birp --components");
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_NE(r.out.find("valid birp model blob, format 1.0"), std::string::npos);
  EXPECT_NE(r.out.find("relative motion: 5 components, 2 frames"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("runtime default capacity (K <= 8, P <= 4): fits"), std::string::npos);

  // Move the box's destination 5 cm and generate.
  nlohmann::json task = nlohmann::json::parse(read(dir / "box.task.json"));
  task["objects"][1]["position"][1] = task["objects"][1]["position"][1].get<double>() + 0.05;
  std::ofstream(dir / "moved.json") << task.dump();
  r = birp(dir, "generate box.birp --task moved.json -o motion.csv --leader-csv leader.csv");
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_NE(r.err.find("mode all"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("(converged)"), std::string::npos) << r.err;
  const std::string leader = read(dir / "leader.csv");
  EXPECT_EQ(leader.substr(0, leader.find('\n')), "time,x,y,z,qx,qy,qz,qw");
  EXPECT_EQ(lines(leader), 101U);  // header + the model's 100 phase samples
  EXPECT_EQ(lines(read(dir / "motion.csv")), 101U);
  // A second output that cannot be written: the first is not written either (it was, before
  // a command's outputs were committed together).
  r = birp(dir, "generate box.birp --task moved.json -o motion2.csv --leader-csv no/leader.csv");
  EXPECT_EQ(r.status, 1);
  EXPECT_NE(r.err.find("no/leader.csv"), std::string::npos) << r.err;
  EXPECT_FALSE(std::filesystem::exists(dir / "motion2.csv"));
  r = birp(dir, "fit box.csv -o box2.birp --frames start,box,box@end --task-out no/box2.json");
  EXPECT_EQ(r.status, 1);
  EXPECT_NE(r.err.find("no/box2.json"), std::string::npos) << r.err;
  EXPECT_FALSE(std::filesystem::exists(dir / "box2.birp"));

  r = birp(dir, "plot --demos box.csv --model box.birp --motion motion.csv -o box.svg");
  ASSERT_EQ(r.status, 0) << r.err;
  // demonstrations, their hands' rotations (the box demonstrations carry orientations), 2 arms x
  // 4 frames, the motion
  EXPECT_NE(r.err.find("(11 panels)"), std::string::npos) << r.err;
  EXPECT_NE(read(dir / "box.svg").find("left in frame object 1 (box@end)"), std::string::npos);
  // A task file without the model's objects: the object frames' panels were dropped silently.
  task["objects"] = nlohmann::json::array();
  std::ofstream(dir / "no_objects.json") << task.dump();
  r = birp(dir, "plot --demos box.csv --model box.birp --task no_objects.json -o partial.svg");
  EXPECT_EQ(r.status, 1);
  EXPECT_NE(r.err.find("is object 0, which the task file does not name (it names 0 objects)"),
            std::string::npos)
      << r.err;
  EXPECT_FALSE(std::filesystem::exists(dir / "partial.svg"));
}

// Pouring, leader-follower: the follower's model has no end frame; the leader's motion comes
// from a file in birp-leader's format.
TEST(Cli, PouringLeaderFollowerPipeline) {
  const TempDir dir;
  ASSERT_EQ(birp(dir, "synth pouring -o pour.npy").status, 0);
  CliRun r = birp(dir,
                  "fit pour.npy -o pour.birp --coordination none --left-frames start,end "
                  "--right-frames start,relative");
  ASSERT_EQ(r.status, 0) << r.err;
  ASSERT_EQ(birp(dir,
                 "generate pour.birp --task pour.task.json --mode independent -o solo.csv "
                 "--leader-csv leader.csv --leader-csv-arm left")
                .status,
            0);
  r = birp(dir,
           "generate pour.birp --task pour.task.json --mode leader-follower --leader left "
           "--leader-trajectory leader.csv -o follow.csv");
  ASSERT_EQ(r.status, 0) << r.err;
  // A leader out of any range: an error, not a motion of infinities written with exit 0.
  {
    std::ofstream huge(dir / "huge.csv");
    huge << "time,x,y,z,qx,qy,qz,qw\n0,1e300,0,1,0,0,0,1\n1,-1e300,0,1,0,0,0,1\n";
  }
  r = birp(dir,
           "generate pour.birp --task pour.task.json --mode leader-follower --leader left "
           "--leader-trajectory huge.csv -o huge_follow.csv");
  EXPECT_EQ(r.status, 1);
  EXPECT_NE(r.err.find("within 1000 of the origin"), std::string::npos) << r.err;
  EXPECT_FALSE(std::filesystem::exists(dir / "huge_follow.csv"));
  r = birp(dir, "generate pour.birp --task pour.task.json --mode coordinated -o x.csv");
  EXPECT_EQ(r.status, 1);
  EXPECT_NE(r.err.find("does the model support this mode"), std::string::npos) << r.err;
  EXPECT_FALSE(std::filesystem::exists(dir / "x.csv"));
}

// The column `name` of a canonical CSV (header on the first line).
std::vector<double> csv_column(const std::string& text, const std::string& name) {
  std::istringstream in(text);
  std::string line;
  std::getline(in, line);
  std::vector<std::string> header;
  std::istringstream cells(line);
  for (std::string cell; std::getline(cells, cell, ',');)
    header.push_back(cell);
  const auto at = std::find(header.begin(), header.end(), name);
  if (at == header.end()) return {};
  const auto column = static_cast<std::size_t>(at - header.begin());
  std::vector<double> out;
  while (std::getline(in, line)) {
    std::istringstream row(line);
    std::string cell;
    for (std::size_t c = 0; c <= column; ++c)
      std::getline(row, cell, ',');
    out.push_back(std::stod(cell));
  }
  return out;
}

// Pose models from the command line: fit with --orientation writes a 2.0 pose blob, inspect
// says so, generate writes unit quaternions for both hands, the leader's motion read back with
// its orientations gives the same follower (to 1e-3: the file's leader has its rates from
// central differences, the generated one from the tracker), and what a pose model cannot do is
// refused, writing nothing.
TEST(Cli, PoseModelsFromFitToGenerate) {
  const TempDir dir;
  ASSERT_EQ(birp(dir, "synth pouring --demos 4 -o pour.csv").status, 0);
  CliRun r = birp(dir,
                  "fit pour.csv -o pour.birp --orientation on --components 3 "
                  "--left-frames start,end,cup --right-frames start,end,relative,cup");
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_NE(r.err.find("orientation: learned (a pose model)"), std::string::npos) << r.err;
  r = birp(dir, "inspect pour.birp --json");
  ASSERT_EQ(r.status, 0) << r.err;
  const nlohmann::json summary = nlohmann::json::parse(r.out);
  EXPECT_EQ(summary["format"], "2.0");
  EXPECT_EQ(summary["state"], "poses");
  EXPECT_EQ(summary["right"]["frames"].size(), 4U);
  r = birp(dir, "inspect pour.birp --components");
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_NE(r.out.find("orientation (x y z w)"), std::string::npos) << r.out;

  r = birp(dir,
           "generate pour.birp --task pour.task.json --mode leader-follower -o lf.csv "
           "--leader-csv leader.csv");
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_NE(r.err.find("with orientation"), std::string::npos) << r.err;
  const std::string motion = read(dir / "lf.csv");
  for (const std::string hand : {"left", "right"}) {
    const std::vector<double> qx = csv_column(motion, hand + "_qx");
    const std::vector<double> qy = csv_column(motion, hand + "_qy");
    const std::vector<double> qz = csv_column(motion, hand + "_qz");
    const std::vector<double> qw = csv_column(motion, hand + "_qw");
    ASSERT_FALSE(qw.empty()) << hand;
    for (std::size_t t = 0; t < qw.size(); ++t) {
      EXPECT_NEAR(qx[t] * qx[t] + qy[t] * qy[t] + qz[t] * qz[t] + qw[t] * qw[t], 1.0, 1e-9);
    }
  }
  // The bottle hand tilts by more than a radian about the cup's x axis (the synthetic pour).
  const std::vector<double> qw = csv_column(motion, "right_qw");
  EXPECT_LT(std::abs(qw.back()), std::cos(0.5));
  r = birp(dir,
           "generate pour.birp --task pour.task.json --mode leader-follower "
           "--leader-trajectory leader.csv -o again.csv");
  ASSERT_EQ(r.status, 0) << r.err;
  const std::string again = read(dir / "again.csv");
  for (const std::string column : {"right_x", "right_z", "right_qx", "right_qw"}) {
    const std::vector<double> a = csv_column(motion, column);
    const std::vector<double> b = csv_column(again, column);
    ASSERT_EQ(a.size(), b.size());
    for (std::size_t t = 0; t < a.size(); ++t)
      EXPECT_NEAR(a[t], b[t], 1e-3) << column << " at " << t;
  }

  // The plot shows the orientations: each hand's rotation over the phase, for the
  // demonstrations and the motion, and triads along the motion (10 samples apart, 3 axes).
  r = birp(dir, "plot --demos pour.csv --motion lf.csv -o pose.svg");
  ASSERT_EQ(r.status, 0) << r.err;
  const std::string svg = read(dir / "pose.svg");
  EXPECT_NE(svg.find("demonstrations: rotation from the start (rad) over the phase"),
            std::string::npos);
  EXPECT_NE(svg.find("motion: rotation from the start (rad) over the phase"), std::string::npos);
  std::size_t x_axes = 0;
  for (std::size_t at = svg.find("#e41a1c"); at != std::string::npos;
       at = svg.find("#e41a1c", at + 1)) {
    ++x_axes;
  }
  EXPECT_GE(x_axes, 2U * (qw.size() / 10));
  // The model in its frames: a panel per hand and frame (4 + 4: repr gives the left hand the
  // relative frame too), each component's mean orientation there a triad (3 components x 8
  // panels x-axes).
  r = birp(dir, "plot --demos pour.csv --model pour.birp -o model.svg");
  ASSERT_EQ(r.status, 0) << r.err;
  const std::string model_svg = read(dir / "model.svg");
  for (const std::string title : {"left in frame start", "right in frame relative"})
    EXPECT_NE(model_svg.find(title), std::string::npos) << title;
  std::size_t model_x_axes = 0;
  for (std::size_t at = model_svg.find("#e41a1c"); at != std::string::npos;
       at = model_svg.find("#e41a1c", at + 1)) {
    ++model_x_axes;
  }
  EXPECT_EQ(model_x_axes, 3U * 8U);

  r = birp(dir, "generate pour.birp --task pour.task.json --mode coordinated -o x.csv");
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.err.find("coordination in control is positional"), std::string::npos) << r.err;
  r = birp(dir, "generate pour.birp --task pour.task.json --acceleration 2 -o x.csv");
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.err.find("not accelerated"), std::string::npos) << r.err;
  r = birp(dir, "generate pour.birp --task pour.task.json --leader-csv-arm middle -o x.csv");
  EXPECT_EQ(r.status, 2);
  r = birp(dir, "fit pour.csv -o x.birp --orientation on --coordination all");
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.err.find("ctrl and all are positional"), std::string::npos) << r.err;
  r = birp(dir,
           "generate pour.birp --start-left 0.6,0.2,1 --start-right 0.6,-0.2,1 "
           "--end-left 0.8,0,1 --end-right 0.8,-0.1,1.1 -o x.csv");
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.err.find("a pose model needs --task"), std::string::npos) << r.err;
  {
    nlohmann::json task = nlohmann::json::parse(read(dir / "pour.task.json"));
    task.erase("start_orientation");
    task.erase("end_orientation");
    std::ofstream(dir / "bare.task.json") << task.dump();
  }
  r = birp(dir, "generate pour.birp --task bare.task.json -o x.csv");
  EXPECT_EQ(r.status, 1);
  EXPECT_NE(r.err.find("a pose model needs the hands' orientations"), std::string::npos) << r.err;
  EXPECT_FALSE(std::filesystem::exists(dir / "x.csv"));

  ASSERT_EQ(birp(dir, "synth bezier2d -o planar.csv").status, 0);
  r = birp(dir, "fit planar.csv -o planar.birp --orientation on");
  EXPECT_EQ(r.status, 1);
  EXPECT_NE(r.err.find("carry no hand orientations"), std::string::npos) << r.err;
  EXPECT_FALSE(std::filesystem::exists(dir / "planar.birp"));
  ASSERT_EQ(birp(dir, "synth bezier3d -o spatial.csv").status, 0);
  r = birp(dir, "plot --demos spatial.csv --model pour.birp -o spatial.svg");
  EXPECT_EQ(r.status, 1);
  EXPECT_NE(r.err.find("a pose model, for demonstrations with orientations"), std::string::npos)
      << r.err;
  EXPECT_FALSE(std::filesystem::exists(dir / "spatial.svg"));
  r = birp(dir, "fit pour.csv -o x.birp --orientation sometimes");
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.err.find("--orientation must be auto, on or off, not 'sometimes'"), std::string::npos)
      << r.err;
}

// The real Motive take, with orientation, for a box put elsewhere: import, fit on its one
// demonstration, generate. At the start both hands are at their given poses; what they do next
// is the one demonstration's motion seen from the frames (docs/method-notes.md "One
// demonstration").
TEST(Cli, TheRealTakeWithOrientationForAMovedBox) {
  const TempDir dir;
  ASSERT_EQ(
      birp(dir, "import motive '" + kTake + "' --left Left --right Right --object Box -o take.csv")
          .status,
      0);
  CliRun r = birp(
      dir, "fit take.csv -o take.birp --orientation auto --frames start,end,box --components 4");
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_NE(r.err.find("orientation: learned"), std::string::npos) << r.err;
  nlohmann::json task = nlohmann::json::parse(read(dir / "take.task.json"));
  task["objects"][0]["position"][0] = task["objects"][0]["position"][0].get<double>() + 0.10;
  task["objects"][0]["position"][1] = task["objects"][0]["position"][1].get<double>() + 0.05;
  std::ofstream(dir / "moved.task.json") << task.dump();
  r = birp(dir, "generate take.birp --task moved.task.json -o moved.csv");
  ASSERT_EQ(r.status, 0) << r.err;
  ASSERT_EQ(birp(dir, "generate take.birp --task take.task.json -o unmoved.csv").status, 0);
  const std::string motion = read(dir / "moved.csv");
  // Moving the box moves the hands (by more than 1 cm somewhere): the box frame is used.
  const std::vector<double> moved_x = csv_column(motion, "left_x");
  const std::vector<double> unmoved_x = csv_column(read(dir / "unmoved.csv"), "left_x");
  ASSERT_EQ(moved_x.size(), unmoved_x.size());
  double largest_change = 0.0;
  for (std::size_t t = 0; t < moved_x.size(); ++t)
    largest_change = std::max(largest_change, std::abs(moved_x[t] - unmoved_x[t]));
  EXPECT_GT(largest_change, 0.01);
  const std::vector<double> qw = csv_column(motion, "left_qw");
  const std::vector<double> qx = csv_column(motion, "left_qx");
  ASSERT_EQ(qw.size(), 100U);
  const std::vector<double> start = task["start_orientation"]["left"].get<std::vector<double>>();
  // q and -q are one orientation: compare |<q, start>|.
  EXPECT_NEAR(
      std::abs(qx[0] * start[0] + qw[0] * start[3] + csv_column(motion, "left_qy")[0] * start[1] +
               csv_column(motion, "left_qz")[0] * start[2]),
      1.0, 1e-9);
}

// No command overwrites one of its inputs, or writes two outputs to one file: refused (exit 2,
// both named) before any work, whatever the path's spelling, the input left as it was.
TEST(Cli, NoOutputOverwritesAnInputOrAnotherOutput) {
  const TempDir dir;
  ASSERT_EQ(birp(dir, "synth pouring --demos 3 -o pour.csv").status, 0);
  ASSERT_EQ(birp(dir, "fit pour.csv -o pour.birp --coordination none --components 2").status, 0);
  std::filesystem::copy_file(kTake, dir / "take.csv");
  std::filesystem::create_directory(dir / "sub");
  const std::string demos = read(dir / "pour.csv");
  const std::string model = read(dir / "pour.birp");
  const std::string take = read(dir / "take.csv");
  struct Case {
    std::string args;
    std::string message;
  };
  const std::vector<Case> cases{
      {"fit pour.csv -o pour.csv", "--output pour.csv is the input DEMOS"},
      {"fit pour.csv -o sub/../pour.csv", "--output sub/../pour.csv is the input DEMOS"},
      {"fit pour.csv -o m.birp --task-out ./pour.csv", "--task-out ./pour.csv is the input DEMOS"},
      {"fit pour.csv -o m.birp --task-out m.birp", "--task-out and --output are the same file"},
      {"import motive take.csv --left Left --right Right -o take.csv",
       "--output take.csv is the input TAKE"},
      {"generate pour.birp --task pour.task.json -o pour.birp",
       "--output pour.birp is the input MODEL"},
      {"generate pour.birp --task pour.task.json -o pour.task.json",
       "--output pour.task.json is the input --task"},
      {"generate pour.birp --task pour.task.json -o m.csv --leader-csv ./m.csv",
       "--leader-csv and --output are the same file"},
      {"generate pour.birp --task pour.task.json -o sub/m.csv --leader-csv sub/../sub/m.csv",
       "--leader-csv and --output are the same file"},
      {"plot --demos pour.csv -o pour.csv", "--output pour.csv is the input --demos"},
      {"plot --demos pour.csv --model pour.birp -o pour.task.json",
       "--output pour.task.json is the input --task (default)"},
  };
  for (const Case& c : cases) {
    const CliRun r = birp(dir, c.args);
    EXPECT_EQ(r.status, 2) << c.args;
    EXPECT_NE(r.err.find(c.message), std::string::npos) << c.args << ": " << r.err;
  }
  EXPECT_EQ(read(dir / "pour.csv"), demos);
  EXPECT_EQ(read(dir / "pour.birp"), model);
  EXPECT_EQ(read(dir / "take.csv"), take);
  EXPECT_FALSE(std::filesystem::exists(dir / "m.birp"));
  EXPECT_FALSE(std::filesystem::exists(dir / "m.csv"));
  EXPECT_FALSE(std::filesystem::exists(dir / "sub" / "m.csv"));
}

TEST(Cli, ImportsTheRealTakeAndRefusesBrokenOnesWritingNothing) {
  const TempDir dir;
  CliRun r =
      birp(dir, "import motive '" + kTake + "' --left Left --right Right --object Box -o take.csv");
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_NE(r.err.find("906 frames at 120 Hz"), std::string::npos) << r.err;
  EXPECT_EQ(lines(read(dir / "take.csv")), 907U);
  r = birp(dir, "import motive '" + kTake +
                    "' --left Left --right Right --segments auto --rest-speed 0.1 --list-segments");
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_NE(r.out.find("segment 1:"), std::string::npos) << r.out;

  r = birp(dir, "import motive '" + kTake + "' --left Left --right Right --object Cup -o cup.csv");
  EXPECT_EQ(r.status, 1);
  EXPECT_NE(r.err.find("no rigid body 'Cup'"), std::string::npos) << r.err;
  EXPECT_FALSE(std::filesystem::exists(dir / "cup.csv"));
  {
    std::ifstream in(kTake, std::ios::binary);
    std::ofstream out(dir / "short.csv", std::ios::binary);
    std::string line;
    for (int i = 0; i < 300 && std::getline(in, line); ++i)
      out << line << '\n';
  }
  r = birp(dir, "import motive short.csv --left Left --right Right -o short_out.csv");
  EXPECT_EQ(r.status, 1);
  EXPECT_NE(r.err.find("truncated"), std::string::npos) << r.err;
  for (const auto& entry : std::filesystem::directory_iterator(dir.path()))
    EXPECT_EQ(entry.path().filename().string().find("short_out"), std::string::npos)
        << entry.path();
}

TEST(Cli, InspectRefusesCorruptBlobsAndFitWarnsBeyondTheRuntimesCapacity) {
  const TempDir dir;
  ASSERT_EQ(birp(dir, "synth bezier2d -o b.csv").status, 0);
  CliRun r = birp(dir, "fit b.csv -o b.birp --samples 50 --components 10");
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_NE(r.err.find("warning: 10 components and 3 frames exceed the runtime's default capacity"),
            std::string::npos)
      << r.err;
  std::string blob = read(dir / "b.birp");
  blob[200] = static_cast<char>(blob[200] ^ 0x01);
  std::ofstream(dir / "bad.birp", std::ios::binary) << blob;
  r = birp(dir, "inspect bad.birp");
  EXPECT_EQ(r.status, 1);
  EXPECT_NE(r.err.find("checksum mismatch"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("at byte " + std::to_string(blob.size() - 4)), std::string::npos) << r.err;
  r = birp(dir, "inspect b.csv");
  EXPECT_EQ(r.status, 1);
  EXPECT_NE(r.err.find("bad magic"), std::string::npos) << r.err;
}

TEST(Cli, InspectJsonSaysWhatTheTextSays) {
  const TempDir dir;
  ASSERT_EQ(birp(dir, "synth bezier3d -o b.csv").status, 0);
  ASSERT_EQ(birp(dir, "fit b.csv -o b.birp --samples 50 --coordination all --components 3").status,
            0);
  const CliRun text = birp(dir, "inspect b.birp");
  const CliRun json = birp(dir, "inspect b.birp --json --components");
  ASSERT_EQ(json.status, 0) << json.err;
  const nlohmann::json j = nlohmann::json::parse(json.out);
  EXPECT_EQ(j["label"], "birp fit all K=3");
  EXPECT_EQ(j["dimension"], 3);
  EXPECT_EQ(j["bytes"], read(dir / "b.birp").size());
  char crc[16];
  std::snprintf(crc, sizeof crc, "CRC-32 %08x", j["crc32"].get<unsigned>());
  EXPECT_NE(text.out.find(crc), std::string::npos) << text.out;
  EXPECT_EQ(j["timing"]["phase_samples"], 50);
  EXPECT_EQ(j["left"]["frames"], nlohmann::json({"start", "end", "relative (weight 20)"}));
  EXPECT_EQ(j["relative"]["component"].size(), 3U);
  EXPECT_EQ(j["right"]["component"][0]["in_frames"][0]["position"].size(), 3U);
  EXPECT_TRUE(j["fits_runtime_capacity"]);
  const CliRun components = birp(dir, "inspect b.birp --components");
  for (std::size_t k = 0; k < 3; ++k) {
    char line[96];
    std::snprintf(line, sizeof line, "component %zu: prior %.4f, phase mean %.4f", k,
                  j["left"]["component"][k]["prior"].get<double>(),
                  j["left"]["component"][k]["phase_mean"].get<double>());
    EXPECT_NE(components.out.find(line), std::string::npos) << line << "\n" << components.out;
  }
  EXPECT_FALSE(
      nlohmann::json::parse(birp(dir, "inspect b.birp --json").out)["left"].contains("component"));
}

TEST(Cli, PaperWritesTheTableJsonFiguresAndModels) {
  const TempDir dir;
  const CliRun r = birp(dir, "paper --out results");
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_EQ(lines(r.out), 13U);  // header + 12 rows
  EXPECT_NE(r.out.find("leader_follower_3d   repr"), std::string::npos) << r.out;
  const nlohmann::json j = nlohmann::json::parse(read(dir / "results" / "paper.json"));
  EXPECT_EQ(j.at("experiments").size(), 12U);
  for (const char* figure : {"bezier2d", "bezier3d", "leader_follower_2d", "leader_follower_3d"})
    EXPECT_TRUE(std::filesystem::exists(dir / "results" / (std::string(figure) + ".svg")))
        << figure;
  EXPECT_TRUE(std::filesystem::exists(dir / "results" / "models" / "bezier3d_all.birp"));
  EXPECT_EQ(birp(dir, "inspect results/models/bezier3d_all.birp").status, 0);
}

TEST(Cli, MeetWritesTheHeldOutTableAndJson) {
  const TempDir dir;
  const CliRun r = birp(dir, "meet --out results --components 4");
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_EQ(lines(r.out), 13U);  // header + 12 rows
  EXPECT_NE(r.out.find("further than none"), std::string::npos) << r.out;
  const nlohmann::json j = nlohmann::json::parse(read(dir / "results" / "meet.json"));
  ASSERT_EQ(j.at("grid").size(), 12U);
  EXPECT_EQ(j.at("grid")[0].at("situations"), 27);
  for (const char* figure : {"bezier2d", "bezier3d", "leader_follower_2d", "leader_follower_3d"})
    EXPECT_TRUE(std::filesystem::exists(dir / "results" / (std::string(figure) + "_meet.svg")))
        << figure;
  EXPECT_EQ(birp(dir, "meet --components 0").status, 2);
}

}  // namespace
