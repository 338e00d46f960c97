// Our bus-load arithmetic against can-utils' canbusload, on the frames of one arm's cycles.
#include <drivers/bus_load.hpp>
#include <drivers/monotonic_clock.hpp>
#include <drivers/nmt.hpp>
#include <fstream>
#include <sstream>

#include <gtest/gtest.h>

#include "child_process.hpp"
#include "vcan_environment.hpp"

namespace birp::drivers {
namespace {

using testing::ChildProcess;

struct Totals {
  std::uint64_t frames = 0;
  std::uint64_t bits = 0;
  int lines = 0;
};

// Sums canbusload's per-interval lines: " <if>@<bitrate> <frames> <bits> <payload bits> <load>%".
Totals read_canbusload(const std::string& path, const std::string& interface) {
  std::ifstream file(path);
  Totals totals;
  for (std::string text; std::getline(file, text);) {
    std::istringstream fields(text);
    std::string name;
    std::uint64_t frames = 0;
    std::uint64_t bits = 0;
    std::uint64_t payload = 0;
    std::string load;
    if (!(fields >> name >> frames >> bits >> payload >> load) ||
        name.rfind(interface + "@", 0) != 0 || load.back() != '%') {
      continue;
    }
    totals.frames += frames;
    totals.bits += bits;
    ++totals.lines;
  }
  return totals;
}

TEST(BusLoad, AgreesWithCanbusloadOnSevenJointCycles) {
  const std::string interface = testing::vcan_interface();
  ChildProcess worst;
  ChildProcess unstuffed;
  const std::string worst_log = testing::output_path("canbusload_worst.log");
  const std::string unstuffed_log = testing::output_path("canbusload_unstuffed.log");
  ASSERT_TRUE(
      worst.start({"canbusload", interface + "@1000000"}, worst_log, testing::Scheduling::Device));
  ASSERT_TRUE(unstuffed.start({"canbusload", "-i", interface + "@1000000"}, unstuffed_log,
                              testing::Scheduling::Device));
  sleep_until_ns(monotonic_now_ns() + 1'500'000'000);  // both listening, a line printed
  // 100 cycles of a 7-joint arm: 7 RPDOs and 7 TPDOs of 6 bytes, one SYNC.
  SocketCanBus bus = testing::open_vcan();
  constexpr int kCycles = 100;
  CanFrame pdo;
  pdo.length = 6;
  std::int64_t next = monotonic_now_ns();
  for (int k = 0; k < kCycles; ++k) {
    for (std::uint32_t node = 1; node <= 7; ++node) {
      pdo.id = 0x200 + node;
      ASSERT_EQ(bus.send(pdo), Status::Ok);
      pdo.id = 0x180 + node;
      ASSERT_EQ(bus.send(pdo), Status::Ok);
    }
    ASSERT_EQ(bus.send(sync_frame()), Status::Ok);
    next += 1'000'000;
    sleep_until_ns(next);
  }
  sleep_until_ns(monotonic_now_ns() + 2'500'000'000);  // the last interval printed
  worst.stop();
  unstuffed.stop();
  const Totals w = read_canbusload(worst_log, interface);
  const Totals u = read_canbusload(unstuffed_log, interface);
  ASSERT_GT(w.lines, 0) << "canbusload printed nothing usable";
  EXPECT_EQ(w.frames, 15U * kCycles);
  EXPECT_EQ(u.frames, 15U * kCycles);

  BusLoadConfig config;
  config.cycle_rate_hz = 1000.0;
  BusLoad load;
  (void)compute_bus_load(config, load);  // DoesNotFit at 1 kHz: the numbers are what we want
  const double ours_worst = load.cycle_time_max_s * 1e6 * kCycles;
  const double ours_unstuffed = load.cycle_time_min_s * 1e6 * kCycles;
  EXPECT_NEAR(static_cast<double>(w.bits), ours_worst, 1e-6) << "worst-case stuffing";
  EXPECT_NEAR(static_cast<double>(u.bits), ours_unstuffed, 1e-6) << "no stuffing";
  std::printf("canbusload: %llu bits worst case, %llu unstuffed; ours %.0f, %.0f\n",
              static_cast<unsigned long long>(w.bits), static_cast<unsigned long long>(u.bits),
              ours_worst, ours_unstuffed);
}

}  // namespace
}  // namespace birp::drivers
