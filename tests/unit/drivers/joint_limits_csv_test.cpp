#include "joint_limits_csv.hpp"

#include <string>

#include <gtest/gtest.h>

namespace birp::drivers::tools {
namespace {

SimulatedArmConfig two_joints() {
  SimulatedArmConfig config;
  config.joint_count = 2;
  return config;
}

TEST(JointLimitsCsv, ReadsLimitsWithAndWithoutInitialPositions) {
  SimulatedArmConfig config = two_joints();
  std::string error;
  ASSERT_TRUE(parse_joint_limits("min,max,max_velocity,initial\r\n-1,2,0.5,1.5\r\n\n-3,-1,2\n",
                                 "limits.csv", config, error))
      << error;
  EXPECT_EQ(config.joints[0].min_position, -1.0);
  EXPECT_EQ(config.joints[0].max_position, 2.0);
  EXPECT_EQ(config.joints[0].max_velocity, 0.5);
  EXPECT_EQ(config.joints[0].initial_position, 1.5);
  EXPECT_EQ(config.joints[1].initial_position, -2.0);  // mid-range by default
}

// Each was accepted line by line before (min above max, velocity 0) and left to the arm's
// power-on, which could only say "the joint limits or node IDs do not make an arm".
TEST(JointLimitsCsv, RefusesWhatMakesNoJointNamingTheLine) {
  const struct {
    const char* text;
    const char* message;
  } cases[] = {
      {"2,1,1\n-1,1,1\n", "limits.csv:1: min is not below max"},
      {"1,1,1\n-1,1,1\n", "limits.csv:1: min is not below max"},
      {"-1,1,1\n-1,1,0\n", "limits.csv:2: max_velocity is not above zero"},
      {"-1,1,1,2\n-1,1,1\n", "limits.csv:1: the initial position is outside [min, max]"},
      {"-1,1,1\n-1,nan,1\n", "limits.csv:2: expected min,max,max_velocity[,initial]"},
      {"-1,1\n", "limits.csv:1: expected min,max,max_velocity[,initial]"},
      {"-1,1,1\n", "limits.csv has 1 joints, expected 2"},
      {"-1,1,1\n-1,1,1\n-1,1,1\n", "limits.csv:3: more than 2 joints"},
  };
  for (const auto& c : cases) {
    SimulatedArmConfig config = two_joints();
    const SimulatedArmConfig before = config;
    std::string error;
    EXPECT_FALSE(parse_joint_limits(c.text, "limits.csv", config, error)) << c.text;
    EXPECT_EQ(error, c.message) << c.text;
    EXPECT_EQ(config.joints[0].max_position, before.joints[0].max_position) << "half-read";
  }
}

TEST(JointLimitsCsv, RefusesWhatIsNotAFile) {
  SimulatedArmConfig config = two_joints();
  std::string error;
  EXPECT_FALSE(read_joint_limits("/dev/zero", config, error));
  EXPECT_EQ(error, "/dev/zero is a device, not a file");
}

}  // namespace
}  // namespace birp::drivers::tools
