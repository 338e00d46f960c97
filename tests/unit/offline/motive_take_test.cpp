#include <fstream>
#include <offline/motive_import.hpp>
#include <offline/motive_take.hpp>
#include <sstream>

#include <gtest/gtest.h>

#include "temp_dir.hpp"

namespace birp::offline {
namespace {

const std::string kTake =
    std::string(BIRP_SHARED_DIR) + "/data/optitrack/Take 2023-03-29 06.23.40 PM.csv";
constexpr std::size_t kFirstDataLine = 7;  // 0-based: line 8 of the file holds frame 0
constexpr std::size_t kLeftRotationX = 2;  // 0-based columns of the Left rigid body
constexpr std::size_t kLeftPositionX = 6;

// The take's lines with their CR endings, for making broken copies.
std::vector<std::string> take_lines() {
  std::ifstream in(kTake, std::ios::binary);
  EXPECT_TRUE(in.good()) << "cannot read the real take " << kTake
                         << " (BIRP_SHARED_DIR points at ../shared)";
  std::vector<std::string> lines;
  for (std::string line; std::getline(in, line);)
    lines.push_back(line);
  return lines;
}

std::vector<std::string> fields(const std::string& line) {
  std::vector<std::string> out;
  std::stringstream in(line);
  for (std::string f; std::getline(in, f, ',');)
    out.push_back(f);
  if (!line.empty() && line.back() == ',') out.emplace_back();
  return out;
}

std::string joined(const std::vector<std::string>& f) {
  std::string out;
  for (std::size_t i = 0; i < f.size(); ++i)
    out += (i == 0 ? "" : ",") + f[i];
  return out;
}

// Sets columns [first, first + count) of data frames [from, to] to `value`.
void set_cells(std::vector<std::string>& lines, std::size_t from, std::size_t to, std::size_t first,
               std::size_t count, const std::string& value) {
  for (std::size_t frame = from; frame <= to; ++frame) {
    std::string& line = lines[kFirstDataLine + frame];
    const bool cr = !line.empty() && line.back() == '\r';
    if (cr) line.pop_back();
    std::vector<std::string> f = fields(line);
    for (std::size_t c = first; c < first + count; ++c)
      f[c] = value;
    line = joined(f) + (cr ? "\r" : "");
  }
}

struct BrokenCopy {
  testing::TempDir dir;
  std::filesystem::path path = dir / "take.csv";
  explicit BrokenCopy(const std::vector<std::string>& lines) {
    std::ofstream out(path, std::ios::binary);
    for (const std::string& l : lines)
      out << l << '\n';
  }
};

// The take's hands as the importer is told them.
MotiveImportOptions hands() {
  MotiveImportOptions options;
  options.left = "Left";
  options.right = "Right";
  return options;
}

std::string import_error(const std::filesystem::path& path,
                         std::vector<std::string> bodies = {"Left", "Right", "Box"}) {
  try {
    (void)import_motive(read_motive_take(path, bodies), hands());
  } catch (const std::exception& e) {
    return e.what();
  }
  return "no error";
}

TEST(MotiveTake, TheRealTakeImportsCleanly) {
  const MotiveTake take = read_motive_take(kTake, {"Left", "Right", "Box"});
  EXPECT_EQ(take.info.at("Format Version"), "1.23");
  EXPECT_EQ(take.frame_rate, 120.0);
  EXPECT_EQ(take.length_units, "Millimeters");
  EXPECT_EQ(take.metres_per_unit, 1e-3);
  EXPECT_EQ(take.rigid_bodies, (std::vector<std::string>{"Left", "Right", "Box"}));
  ASSERT_EQ(take.frame.size(), 906U);
  EXPECT_EQ(take.frame.front(), 0);
  EXPECT_EQ(take.frame.back(), 905);
  EXPECT_DOUBLE_EQ(take.time.back(), 905.0 / 120.0);
  for (const auto& [name, samples] : take.samples)
    EXPECT_FALSE(samples.hasNaN()) << name;

  MotiveImportOptions options = hands();
  options.objects = {{"Box", "box"}};
  const DemonstrationSet set = import_motive(take, options);
  ASSERT_EQ(set.demos.size(), 1U);
  const Demonstration& demo = set.demos[0];
  ASSERT_EQ(demo.samples(), 906U);
  EXPECT_NEAR(demo.duration(), 7.5417, 1e-4);
  EXPECT_EQ(set.object_names, std::vector<std::string>{"box"});
  // The first row, read here independently: Left at (X, Y, Z) mm in Motive's Y-up frame is at
  // (-Z, -X, Y) m in the robot's Z-up frame.
  const std::vector<std::string> row = fields(take_lines()[kFirstDataLine]);
  const Eigen::Vector3d motive(std::stod(row[kLeftPositionX]), std::stod(row[kLeftPositionX + 1]),
                               std::stod(row[kLeftPositionX + 2]));
  EXPECT_LT(
      (demo.arm[0].position.col(0) - 1e-3 * Eigen::Vector3d(-motive.z(), -motive.x(), motive.y()))
          .norm(),
      1e-12);
  EXPECT_GT(demo.arm[0].position(1, 0), demo.arm[1].position(1, 0));  // the left hand is at +y
  // The README: the hands are 0.47-1.31 m apart; every quaternion is unit and continuous.
  const Eigen::VectorXd apart = (demo.arm[0].position - demo.arm[1].position).colwise().norm();
  EXPECT_GT(apart.minCoeff(), 0.4);
  EXPECT_LT(apart.maxCoeff(), 1.4);
  for (const BodyTrack* body : {&demo.arm[0], &demo.arm[1], &demo.objects[0]}) {
    EXPECT_TRUE(body->position.allFinite());
    for (std::size_t t = 1; t < body->orientation.size(); ++t)
      EXPECT_GT(body->orientation[t].coeffs().dot(body->orientation[t - 1].coeffs()), 0.0);
  }
}

TEST(MotiveTake, RefusesTruncatedCopies) {
  std::vector<std::string> lines = take_lines();
  lines.resize(lines.size() - 100);
  EXPECT_NE(import_error(BrokenCopy(lines).path)
                .find("806 data rows, line 1 says 906 exported frames (truncated file?)"),
            std::string::npos);
  lines.back().resize(lines.back().size() / 2);  // cut inside the last row
  const std::string error = import_error(BrokenCopy(lines).path);
  EXPECT_NE(error.find(":813: "), std::string::npos) << error;
  EXPECT_NE(error.find("the header has 95 (truncated file?)"), std::string::npos) << error;
}

TEST(MotiveTake, NamesMissingBodies) {
  EXPECT_NE(import_error(kTake, {"Left", "Cup"})
                .find("no rigid body 'Cup' (rigid bodies: Left, Right, Box)"),
            std::string::npos);
  std::vector<std::string> lines = take_lines();
  std::size_t at = 0;
  while ((at = lines[3].find(",Left,")) != std::string::npos)
    lines[3].replace(at, 6, ",Lft,");
  EXPECT_NE(import_error(BrokenCopy(lines).path).find("no rigid body 'Left'"), std::string::npos);
}

// Two rigid bodies under one name: which one is meant cannot be told, so neither is taken.
TEST(MotiveTake, RefusesARigidBodyNameGivenTwice) {
  std::vector<std::string> lines = take_lines();
  std::size_t at = 0;
  while ((at = lines[3].find(",Box,")) != std::string::npos)
    lines[3].replace(at, 5, ",Right,");
  const std::string error = import_error(BrokenCopy(lines).path, {"Left", "Right"});
  EXPECT_NE(error.find("two rigid bodies are named 'Right' (the second from column "),
            std::string::npos)
      << error;
}

TEST(MotiveTake, RefusesUnknownUnitsAndRotationTypes) {
  std::vector<std::string> lines = take_lines();
  const auto with = [&](const std::string& from, const std::string& to) {
    std::vector<std::string> copy = lines;
    copy[0].replace(copy[0].find(from), from.size(), to);
    return import_error(BrokenCopy(copy).path);
  };
  EXPECT_NE(with("Millimeters", "Inches").find("length units 'Inches'"), std::string::npos);
  EXPECT_NE(with("Length Units", "Units").find("line 1 has no 'Length Units'"), std::string::npos);
  EXPECT_NE(
      with("Rotation Type,Quaternion", "Rotation Type,XYZ").find("Rotation Type = Quaternion"),
      std::string::npos);
  EXPECT_NE(with("Format Version", "Version").find("not a Motive CSV export"), std::string::npos);
}

TEST(MotiveTake, NamesGarbageCellsByLineColumnAndBody) {
  std::vector<std::string> lines = take_lines();
  set_cells(lines, 100, 100, kLeftRotationX, 1, "abc");
  const std::string error = import_error(BrokenCopy(lines).path);
  EXPECT_NE(error.find(":108: column 3 (Left Rotation X): 'abc' is not a number"),
            std::string::npos)
      << error;
  // Columns that are not read (here a marker of Left) may hold anything.
  std::vector<std::string> markers = take_lines();
  set_cells(markers, 100, 100, 10, 1, "abc");
  EXPECT_EQ(import_error(BrokenCopy(markers).path), "no error");
}

// A frame number beyond the integers a double holds exactly was converted to long: undefined
// behaviour (found by the Motive fuzz target: "1.11111e+50 is outside the range of ... 'long'").
TEST(MotiveTake, RefusesFrameNumbersOutOfRange) {
  for (const std::string bad : {"1e50", "-1", "9007199254740994"}) {
    std::vector<std::string> lines = take_lines();
    set_cells(lines, 100, 100, 0, 1, bad);
    const std::string error = import_error(BrokenCopy(lines).path);
    EXPECT_NE(error.find(":108: frame number '" + bad + "' is not an integer in [0, 2^53]"),
              std::string::npos)
        << error;
  }
}

// Newer Motive versions add a `Parent` header row: the header is found by content.
TEST(MotiveTake, FindsTheHeaderWithAParentRow) {
  std::vector<std::string> lines = take_lines();
  lines.insert(lines.begin() + 5, ",Parent" + std::string(93, ',') + "\r");
  const MotiveTake take = read_motive_take(BrokenCopy(lines).path, {"Left"});
  const MotiveTake original = read_motive_take(kTake, {"Left"});
  EXPECT_EQ(take.samples.at("Left"), original.samples.at("Left"));
}

TEST(MotiveTake, InterpolatesShortOcclusionsAndRefusesLongOnes) {
  MotiveImportOptions options = hands();
  const DemonstrationSet original =
      import_motive(read_motive_take(kTake, {"Left", "Right"}), options);
  std::vector<std::string> lines = take_lines();
  set_cells(lines, 200, 204, kLeftRotationX, 7, "");  // 5 frames, 50 ms
  const DemonstrationSet filled =
      import_motive(read_motive_take(BrokenCopy(lines).path, {"Left", "Right"}), options);
  // Linear interpolation over 50 ms of a hand moving below 1 m/s: within a few millimetres.
  const double error =
      (filled.demos[0].arm[0].position - original.demos[0].arm[0].position).cwiseAbs().maxCoeff();
  EXPECT_GT(error, 0.0);
  EXPECT_LT(error, 3e-3);
  for (std::size_t t = 199; t <= 205; ++t)
    EXPECT_GT(std::abs(filled.demos[0].arm[0].orientation[t].coeffs().dot(
                  original.demos[0].arm[0].orientation[t].coeffs())),
              0.999);

  set_cells(lines, 200, 259, kLeftRotationX, 7, "");  // 0.5 s
  const std::string long_gap = import_error(BrokenCopy(lines).path, {"Left", "Right"});
  EXPECT_NE(long_gap.find("Left is occluded in frames 200-259"), std::string::npos) << long_gap;
  EXPECT_NE(long_gap.find("longer than --max-gap 0.1 s"), std::string::npos) << long_gap;
  std::vector<std::string> at_start = take_lines();
  set_cells(at_start, 0, 2, kLeftRotationX, 7, "");
  EXPECT_NE(
      import_error(BrokenCopy(at_start).path, {"Left", "Right"}).find("up to the first frame"),
      std::string::npos);
}

TEST(MotiveTake, MakesQuaternionSignsContinuous) {
  MotiveImportOptions options = hands();
  const DemonstrationSet original =
      import_motive(read_motive_take(kTake, {"Left", "Right"}), options);
  std::vector<std::string> lines = take_lines();
  for (std::size_t frame = 1; frame < 906; frame += 2) {
    std::string& line = lines[kFirstDataLine + frame];
    line.pop_back();  // CR
    std::vector<std::string> f = fields(line);
    for (std::size_t c = kLeftRotationX; c < kLeftRotationX + 4; ++c)
      f[c] = std::to_string(-std::stod(f[c]));
    line = joined(f) + "\r";
  }
  const DemonstrationSet flipped =
      import_motive(read_motive_take(BrokenCopy(lines).path, {"Left", "Right"}), options);
  const auto& q = flipped.demos[0].arm[0].orientation;
  for (std::size_t t = 1; t < q.size(); ++t) {
    EXPECT_GT(q[t].coeffs().dot(q[t - 1].coeffs()), 0.0) << t;
    EXPECT_NEAR(std::abs(q[t].coeffs().dot(original.demos[0].arm[0].orientation[t].coeffs())), 1.0,
                1e-6);
  }
}

}  // namespace
}  // namespace birp::offline
