#include <cmath>
#include <drivers/joint_scaling.hpp>
#include <limits>

#include <gtest/gtest.h>

namespace birp::drivers {
namespace {

TEST(JointScaling, CountsFollowTheDocumentedFormula) {
  const JointScaling scaling{1000.0, 50.0, 0.25, -1};
  std::int32_t counts = 0;
  ASSERT_EQ(to_counts(scaling, 0.75, counts), Status::Ok);
  EXPECT_EQ(counts, -25000);  // -1 * 1000 * 50 * (0.75 - 0.25)
  EXPECT_DOUBLE_EQ(to_radians(scaling, counts), 0.75);
  EXPECT_DOUBLE_EQ(to_radians(scaling, 0), 0.25);  // the offset is the angle at count 0
}

TEST(JointScaling, RoundTripsWithinHalfAnIncrement) {
  const JointScaling scaling{524288.0 / (2.0 * M_PI), 100.0, -0.1, 1};
  for (double q = -3.0; q <= 3.0; q += 0.137) {
    std::int32_t counts = 0;
    ASSERT_EQ(to_counts(scaling, q, counts), Status::Ok);
    EXPECT_NEAR(to_radians(scaling, counts), q, 0.5 / counts_per_joint_radian(scaling));
  }
}

TEST(JointScaling, RefusesWhatCannotBeRepresented) {
  const JointScaling scaling{1e6, 100.0, 0.0, 1};
  std::int32_t counts = 7;
  EXPECT_EQ(to_counts(scaling, 30.0, counts), Status::InvalidArgument);  // 3e9 > 2^31
  EXPECT_EQ(to_counts(scaling, std::numeric_limits<double>::quiet_NaN(), counts),
            Status::InvalidArgument);
  EXPECT_EQ(counts, 7);
  EXPECT_EQ(validate({0.0, 1.0, 0.0, 1}), Status::InvalidArgument);
  EXPECT_EQ(validate({1.0, -2.0, 0.0, 1}), Status::InvalidArgument);
  EXPECT_EQ(validate({1.0, 1.0, 0.0, 2}), Status::InvalidArgument);
  EXPECT_EQ(validate({1.0, 1.0, std::numeric_limits<double>::infinity(), 1}),
            Status::InvalidArgument);
  EXPECT_EQ(validate(scaling), Status::Ok);
}

}  // namespace
}  // namespace birp::drivers
