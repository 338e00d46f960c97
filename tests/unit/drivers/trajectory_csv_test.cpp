#include "trajectory_csv.hpp"

#include <cmath>
#include <cstdio>
#include <string>

#include <gtest/gtest.h>

namespace birp::drivers::tools {
namespace {

std::string write_file(const std::string& name, const std::string& text) {
  const std::string path = ::testing::TempDir() + name;
  std::FILE* f = std::fopen(path.c_str(), "w");
  std::fputs(text.c_str(), f);
  std::fclose(f);
  return path;
}

TEST(TrajectoryCsv, ReadsAndInterpolates) {
  const std::string path = write_file("traj_ok.csv",
                                      "time,x,y,z,qx,qy,qz,qw\n"
                                      "0.0,0,0,0,0,0,0,1\n"
                                      "1.0,1,2,3,0,0,1,0\n");
  std::vector<TrajectorySample> samples;
  std::string error;
  ASSERT_TRUE(read_trajectory_csv(path.c_str(), samples, error)) << error;
  ASSERT_EQ(samples.size(), 2U);
  const LeaderPose mid = sample_trajectory(samples, 0.5);
  EXPECT_DOUBLE_EQ(mid.position[1], 1.0);
  EXPECT_NEAR(mid.orientation[2], std::sqrt(0.5), 1e-12);  // half way round z
  EXPECT_NEAR(mid.orientation[3], std::sqrt(0.5), 1e-12);
  EXPECT_DOUBLE_EQ(sample_trajectory(samples, 7.0).position[2], 3.0);  // clamped
}

TEST(TrajectoryCsv, RefusesBadFilesNamingTheLine) {
  std::vector<TrajectorySample> samples;
  std::string error;
  EXPECT_FALSE(read_trajectory_csv("/nonexistent/traj.csv", samples, error));
  const std::string header = write_file("traj_header.csv", "t,x,y,z\n0,0,0,0\n");
  EXPECT_FALSE(read_trajectory_csv(header.c_str(), samples, error));
  EXPECT_NE(error.find(":1:"), std::string::npos);
  const std::string order = write_file("traj_order.csv",
                                       "time,x,y,z,qx,qy,qz,qw\n1,0,0,0,0,0,0,1\n"
                                       "1,0,0,0,0,0,0,1\n");
  EXPECT_FALSE(read_trajectory_csv(order.c_str(), samples, error));
  EXPECT_NE(error.find(":3:"), std::string::npos);
  const std::string quaternion =
      write_file("traj_q.csv", "time,x,y,z,qx,qy,qz,qw\n0,0,0,0,0,0,0,2\n");
  EXPECT_FALSE(read_trajectory_csv(quaternion.c_str(), samples, error));
  const std::string number =
      write_file("traj_num.csv", "time,x,y,z,qx,qy,qz,qw\n0,0,zero,0,0,0,0,1\n");
  EXPECT_FALSE(read_trajectory_csv(number.c_str(), samples, error));
  EXPECT_TRUE(samples.empty());
}

// A stream that never ends (a device) is refused, not read until memory runs out.
TEST(TrajectoryCsv, RefusesWhatIsNotAFile) {
  std::vector<TrajectorySample> samples;
  std::string error;
  EXPECT_FALSE(read_trajectory_csv("/dev/zero", samples, error));
  EXPECT_EQ(error, "/dev/zero is a device, not a file");
}

}  // namespace
}  // namespace birp::drivers::tools
