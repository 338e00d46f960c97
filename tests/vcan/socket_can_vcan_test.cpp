// SocketCanBus and BcmSyncProducer on a real (virtual) CAN interface.
#include <drivers/bcm_sync_producer.hpp>
#include <drivers/monotonic_clock.hpp>
#include <drivers/nmt.hpp>

#include <gtest/gtest.h>

#include "child_process.hpp"
#include "vcan_environment.hpp"

namespace birp::drivers {
namespace {

using testing::open_vcan;
using testing::vcan_interface;

TEST(SocketCanBus, SendsAndReceivesClassicAndFdFramesWithTimestamps) {
  SocketCanBus a = open_vcan(true);
  SocketCanBus b = open_vcan(true);
  CanFrame classic;
  classic.id = 0x123;
  classic.length = 3;
  classic.data = {1, 2, 3};
  CanFrame fd;
  fd.id = 0x1ABCDE;
  fd.extended = true;
  fd.fd = true;
  fd.bit_rate_switch = true;
  fd.length = 48;
  for (std::uint8_t i = 0; i < 48; ++i)
    fd.data[i] = i;
  ASSERT_EQ(a.send(classic), Status::Ok);
  ASSERT_EQ(a.send(fd), Status::Ok);
  CanFrame got;
  ASSERT_EQ(b.receive(got, 1'000'000), Status::Ok);
  EXPECT_EQ(got.id, 0x123U);
  EXPECT_FALSE(got.fd);
  EXPECT_EQ(got.length, 3);
  EXPECT_EQ(got.data[2], 3);
  EXPECT_GT(got.timestamp_ns, 0);
  ASSERT_EQ(b.receive(got, 1'000'000), Status::Ok);
  EXPECT_TRUE(got.fd);
  EXPECT_TRUE(got.extended);
  EXPECT_TRUE(got.bit_rate_switch);
  EXPECT_EQ(got.id, 0x1ABCDEU);
  EXPECT_EQ(got.length, 48);
  EXPECT_EQ(got.data[47], 47);
  EXPECT_EQ(a.counters().sent, 2U);
  EXPECT_EQ(b.counters().received, 2U);
}

// run-in-vcan's interface has the FD MTU; a closed bus has no interface to ask.
TEST(SocketCanBus, TellsTheInterfaceMtu) {
  SocketCanBus bus = open_vcan();
  int mtu = 0;
  ASSERT_EQ(bus.interface_mtu(mtu), Status::Ok) << "errno " << bus.last_errno();
  EXPECT_EQ(mtu, 72);
  bus.close();
  EXPECT_EQ(bus.interface_mtu(mtu), Status::NotReady);
}

TEST(SocketCanBus, ReceiveWaitsAtMostItsTimeout) {
  SocketCanBus bus = open_vcan();
  CanFrame frame;
  const std::int64_t start = monotonic_now_ns();
  EXPECT_EQ(bus.receive(frame, 0), Status::Timeout);
  EXPECT_EQ(bus.receive(frame, 50'000), Status::Timeout);
  const std::int64_t waited = monotonic_now_ns() - start;
  EXPECT_GE(waited, 50'000'000 - 1'000'000);
}

TEST(SocketCanBus, AClassicSocketRefusesFdFramesAndIllFormedOnes) {
  SocketCanBus bus = open_vcan(false);
  CanFrame frame;
  frame.fd = true;
  frame.length = 12;
  EXPECT_EQ(bus.send(frame), Status::InvalidArgument);
  frame = CanFrame{};
  frame.id = 0x800;  // 12 bits on an 11-bit identifier
  EXPECT_EQ(bus.send(frame), Status::InvalidArgument);
  frame.id = 0x100;
  frame.length = 9;
  EXPECT_EQ(bus.send(frame), Status::InvalidArgument);
}

TEST(SocketCanBus, FiltersInTheKernel) {
  SocketCanBus sender = open_vcan();
  SocketCanBus receiver = open_vcan();
  const std::array<CanFilter, 2> filters{{{0x180, 0x780, false}, {0x1000, 0x1FFFF000, true}}};
  ASSERT_EQ(receiver.set_filters(filters), Status::Ok);
  for (std::uint32_t id : {0x181U, 0x201U, 0x1FFU}) {
    CanFrame f;
    f.id = id;
    ASSERT_EQ(sender.send(f), Status::Ok);
  }
  CanFrame extended;
  extended.extended = true;
  extended.id = 0x1234;
  ASSERT_EQ(sender.send(extended), Status::Ok);
  extended.id = 0x181;  // extended 0x181 must not pass the standard filter
  ASSERT_EQ(sender.send(extended), Status::Ok);
  std::vector<std::uint32_t> got;
  CanFrame f;
  while (is_ok(receiver.receive(f, 100'000)))
    got.push_back(f.id);
  EXPECT_EQ(got, (std::vector<std::uint32_t>{0x181, 0x1FF, 0x1234}));
}

TEST(SocketCanBus, ReportsBusOffAndErrorPassiveFromErrorFrames) {
  SocketCanBus bus = open_vcan();
  const auto inject = [](const char* frame) {
    testing::ChildProcess cansend;
    ASSERT_TRUE(cansend.start({"cansend", vcan_interface(), frame}));
    EXPECT_EQ(cansend.wait(), 0);
  };
  inject("20000004#0010000000000000");  // controller problem: RX error passive
  CanFrame f;
  ASSERT_EQ(bus.receive(f, 1'000'000), Status::Ok);
  EXPECT_TRUE(f.error);
  EXPECT_EQ(bus.state(), BusState::ErrorPassive);
  inject("20000040#0000000000000000");  // bus-off
  ASSERT_EQ(bus.receive(f, 1'000'000), Status::Ok);
  EXPECT_EQ(bus.state(), BusState::BusOff);
  inject("20000100#0000000000000000");  // restarted
  ASSERT_EQ(bus.receive(f, 1'000'000), Status::Ok);
  EXPECT_EQ(bus.state(), BusState::ErrorActive);
  EXPECT_EQ(bus.counters().error_frames, 3U);
  SocketCanOptions quiet;
  quiet.report_errors = false;  // CAN_RAW_ERR_FILTER empty: no error frames at all
  SocketCanBus deaf;
  ASSERT_EQ(deaf.open(vcan_interface().c_str(), quiet), Status::Ok);
  inject("20000040#0000000000000000");
  EXPECT_EQ(deaf.receive(f, 200'000), Status::Timeout);
  EXPECT_EQ(deaf.state(), BusState::ErrorActive);
}

TEST(SocketCanBus, OpeningAMissingInterfaceIsAnError) {
  SocketCanBus bus;
  EXPECT_EQ(bus.open("birpnosuchcan"), Status::IoError);
  EXPECT_NE(bus.last_errno(), 0);
  CanFrame f;
  EXPECT_EQ(bus.send(f), Status::NotReady);
}

TEST(BcmSyncProducer, TheKernelSendsSyncUntilStopped) {
  SocketCanBus bus = open_vcan();
  BcmSyncProducer producer;
  ASSERT_EQ(producer.start(vcan_interface().c_str(), 10'000'000), Status::Ok)
      << "is can-bcm loaded?";
  int syncs = 0;
  const std::int64_t end = monotonic_now_ns() + 1'000'000'000;
  CanFrame f;
  while (monotonic_now_ns() < end) {
    if (is_ok(bus.receive(f, 10'000)) && is_sync(f)) ++syncs;
  }
  // 100 at 10 ms; an emulated machine's timers are loose, so only the order of magnitude.
  EXPECT_GT(syncs, 30);
  EXPECT_LT(syncs, 300);
  producer.stop();
  while (is_ok(bus.receive(f, 50'000))) {
  }
  EXPECT_EQ(bus.receive(f, 300'000), Status::Timeout);
}

}  // namespace
}  // namespace birp::drivers
