#include <fstream>
#include <string>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <birp/curi_arms.hpp>

namespace birp {
namespace {

// The constexpr tables are a transcription of the public description; this checks every number
// against the JSON in ../shared/data/curi (read from there, never copied into the project).
nlohmann::json load_description() {
  const std::string path = std::string(BIRP_SHARED_DIR) + "/data/curi/curi_arms.json";
  std::ifstream in(path);
  if (!in) ADD_FAILURE() << "cannot open " << path;
  return nlohmann::json::parse(in, nullptr, false);
}

void expect_same(const JointDescription& ours, const nlohmann::json& theirs) {
  SCOPED_TRACE(ours.name);
  EXPECT_EQ(std::string(ours.name), theirs.at("name").get<std::string>());
  EXPECT_EQ(ours.type == JointType::Revolute, theirs.at("type") == "revolute");
  for (std::size_t i = 0; i < 3; ++i) {
    EXPECT_DOUBLE_EQ(ours.xyz[i], theirs.at("origin_xyz")[i].get<double>());
    EXPECT_DOUBLE_EQ(ours.rpy[i], theirs.at("origin_rpy")[i].get<double>());
    if (ours.type == JointType::Revolute) {
      EXPECT_DOUBLE_EQ(ours.axis[i], theirs.at("axis")[i].get<double>());
    }
  }
  if (ours.type == JointType::Revolute) {
    EXPECT_DOUBLE_EQ(ours.lower, theirs.at("lower").get<double>());
    EXPECT_DOUBLE_EQ(ours.upper, theirs.at("upper").get<double>());
    EXPECT_DOUBLE_EQ(ours.velocity, theirs.at("velocity").get<double>());
  }
}

TEST(CuriDescription, MatchesThePublicRobotDescription) {
  const nlohmann::json description = load_description();
  ASSERT_FALSE(description.is_discarded());
  for (const auto side : {curi::Side::Left, curi::Side::Right}) {
    const auto& chain = description.at(side == curi::Side::Left ? "left" : "right");
    ASSERT_EQ(chain.size(), curi::kTorso.size() + 1 + curi::arm_joints(side).size());
    std::size_t i = 0;
    for (const auto& joint : curi::kTorso)
      expect_same(joint, chain[i++]);
    expect_same(curi::arm_mount(side, curi::ArmMount::V2), chain[i++]);
    for (const auto& joint : curi::arm_joints(side))
      expect_same(joint, chain[i++]);
    const auto& v1 =
        description.at("alternate_arm_mount_v1").at(side == curi::Side::Left ? "left" : "right");
    const auto& ours_v1 = curi::arm_mount(side, curi::ArmMount::V1);
    EXPECT_EQ(std::string(ours_v1.name), v1.at("name").get<std::string>());
    for (std::size_t k = 0; k < 3; ++k) {
      EXPECT_DOUBLE_EQ(ours_v1.xyz[k], v1.at("origin_xyz")[k].get<double>());
      EXPECT_DOUBLE_EQ(ours_v1.rpy[k], v1.at("origin_rpy")[k].get<double>());
    }
  }
}

}  // namespace
}  // namespace birp
