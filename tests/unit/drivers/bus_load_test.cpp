#include <drivers/bus_load.hpp>

#include <gtest/gtest.h>

namespace birp::drivers {
namespace {

TEST(BusLoad, ClassicFrameBitsFollowTheStuffingBound) {
  // 47 + 8n bits, and up to floor((34 + 8n - 1) / 4) stuff bits: 55 + 10n in the worst case.
  for (std::size_t n = 0; n <= 8; ++n) {
    const FrameBits bits = frame_bits(FrameFormat::Classic, false, n);
    EXPECT_EQ(bits.nominal_min, 47 + 8 * n);
    EXPECT_EQ(bits.nominal_max, 55 + 10 * n);
    EXPECT_EQ(bits.data_max, 0U);
  }
  EXPECT_EQ(frame_bits(FrameFormat::Classic, false, 8).nominal_max, 135U);  // platform.md
}

// platform.md: 7 joints, one 6-byte RPDO and TPDO each plus SYNC, on 1 Mbit/s.
TEST(BusLoad, MatchesThePlatformArithmeticForSevenJoints) {
  BusLoadConfig config;
  config.heartbeat_period_s = 1e9;  // the platform figures leave heartbeats out
  const std::array<std::array<double, 3>, 3> cases{
      {{1000.0, 1.377, 1.665}, {500.0, 0.6885, 0.8325}, {250.0, 0.34425, 0.41625}}};
  for (const auto& [rate, low, high] : cases) {
    config.cycle_rate_hz = rate;
    config.max_load = 10.0;
    BusLoad load;
    ASSERT_EQ(compute_bus_load(config, load), Status::Ok);
    EXPECT_NEAR(load.load_min, low, 1e-9) << rate;
    EXPECT_NEAR(load.load_max, high, 1e-9) << rate;
    EXPECT_EQ(load.frames_per_cycle, 15U);
  }
}

TEST(BusLoad, RefusesWhatDoesNotFitButStillGivesTheNumbers) {
  BusLoadConfig config;
  config.cycle_rate_hz = 1000.0;
  BusLoad load;
  EXPECT_EQ(compute_bus_load(config, load), Status::DoesNotFit);
  EXPECT_GT(load.load_max, 1.66);
  config.cycle_rate_hz = 250.0;
  EXPECT_EQ(compute_bus_load(config, load), Status::Ok);
  // Heartbeats add 7 frames of 1 byte per period.
  EXPECT_NEAR(load.load_max - 0.41625, 7 * 65 / 0.1 / 1e6, 1e-12);
}

TEST(BusLoad, CanFdWithABitRateSwitchShortensTheDataPhase) {
  const FrameBits slow = frame_bits(FrameFormat::Fd, false, 6);
  const FrameBits fast = frame_bits(FrameFormat::Fd, true, 6);
  EXPECT_EQ(slow.nominal_min, fast.nominal_min + fast.data_min);
  EXPECT_EQ(fast.nominal_min, 29U);  // arbitration 17 + ACK, EOF, IFS 12
  // Data phase: ESI + DLC 5, 48 data, stuff count 4, CRC-17, 6 fixed stuff bits, delimiter.
  EXPECT_EQ(fast.data_min, 5U + 48U + 4U + 17U + 6U + 1U);
  EXPECT_EQ(frame_bits(FrameFormat::Fd, true, 20).data_min, 5U + 160U + 4U + 21U + 7U + 1U);
  BusLoadConfig config;
  config.format = FrameFormat::Fd;
  config.cycle_rate_hz = 1000.0;
  config.data_bitrate = 5'000'000;
  BusLoad load;
  EXPECT_EQ(compute_bus_load(config, load), Status::Ok);
  EXPECT_LT(load.load_max, 0.8);
}

TEST(BusLoad, RefusesConfigurationsThatAreNotABus) {
  BusLoad load;
  BusLoadConfig config;
  config.cycle_rate_hz = 0.0;
  EXPECT_EQ(compute_bus_load(config, load), Status::InvalidArgument);
  config = {};
  config.rpdo_bytes = 12;  // over a classic frame
  EXPECT_EQ(compute_bus_load(config, load), Status::InvalidArgument);
  config = {};
  config.nominal_bitrate = 0;
  EXPECT_EQ(compute_bus_load(config, load), Status::InvalidArgument);
}

}  // namespace
}  // namespace birp::drivers
