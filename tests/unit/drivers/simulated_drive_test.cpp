// The simulated drive as a CANopen peer sees it: SDO server answers and abort codes, PDO mapping
// rules, heartbeat producer, NMT, and the joint dynamics within its limits.
#include <cmath>
#include <drivers/cob_id.hpp>
#include <drivers/sdo_client.hpp>
#include <drivers/simulated_drive.hpp>

#include <gtest/gtest.h>

#include "../../support/memory_can_bus.hpp"

namespace birp::drivers {
namespace {

constexpr std::uint8_t kNode = 9;

struct DriveRig {
  DriveRig() {
    joint.scaling = {1000.0, 10.0, 0.0, 1};
    joint.min_position = -1.0;
    joint.max_position = 0.5;
    joint.max_velocity = 1.0;
    drive.power_on(kNode, joint, {}, now, drive_bus);
    client.reset(kNode);
  }

  void pump() {
    CanFrame frame;
    while (is_ok(drive_bus.receive(frame, 0)))
      drive.on_frame(frame, now, drive_bus);
    drive.poll(now, drive_bus);
  }

  // One expedited transfer; the abort code (0 when it succeeded).
  std::uint32_t transfer(SdoKind kind, std::uint16_t index, std::uint8_t subindex,
                         std::uint8_t size = 0, std::uint32_t value = 0) {
    SdoRequest request{kind, index, subindex, size, value, 0};
    EXPECT_EQ(client.start(request, now, 1'000'000, master_bus), Status::Ok);
    pump();
    CanFrame frame;
    while (is_ok(master_bus.receive(frame, 0))) {
      if (frame.id == cob_id(FunctionCode::SdoTx, kNode)) (void)client.on_response(frame);
    }
    client.poll(now + 2'000'000, master_bus);
    const std::uint32_t abort = client.state() == SdoTransferState::Done ? 0 : client.abort_code();
    EXPECT_NE(client.state(), SdoTransferState::Pending);
    read = client.value();
    client.acknowledge();
    return abort;
  }

  void nmt(NmtCommand command) {
    EXPECT_EQ(master_bus.send(nmt_command_frame(command, kNode)), Status::Ok);
    pump();
  }

  // NMT start, then Shutdown, Switch on, Enable operation through SDO writes of 0x6040.
  void start_and_enable() {
    nmt(NmtCommand::Start);
    for (std::uint32_t controlword : {0x06U, 0x07U, 0x0FU}) {
      EXPECT_EQ(transfer(SdoKind::Download, 0x6040, 0, 2, controlword), 0U);
    }
  }

  void sync() {
    EXPECT_EQ(master_bus.send(sync_frame()), Status::Ok);
    pump();
  }

  testing::MemoryCanBus::Network network;
  testing::MemoryCanBus master_bus{network};
  testing::MemoryCanBus drive_bus{network};
  SimulatedJoint joint;
  SimulatedDrive drive;
  SdoClient client;
  std::int64_t now = 0;
  std::uint32_t read = 0;
};

using Abort = SdoAbortCode;
std::uint32_t code(Abort a) {
  return static_cast<std::uint32_t>(a);
}

TEST(SimulatedDrive, AnswersUploadsFromItsObjectDictionary) {
  DriveRig rig;
  EXPECT_EQ(rig.transfer(SdoKind::Upload, 0x1000, 0), 0U);
  EXPECT_EQ(rig.read, cia402::kServoDeviceType);
  EXPECT_EQ(rig.transfer(SdoKind::Upload, 0x1400, 1), 0U);
  EXPECT_EQ(rig.read, 0x200U + kNode);
  EXPECT_EQ(rig.transfer(SdoKind::Upload, 0x6502, 0), 0U);
  EXPECT_EQ(rig.read & (1U << 7U), 1U << 7U);  // cyclic synchronous position supported
  EXPECT_EQ(rig.transfer(SdoKind::Upload, 0x6041, 0), 0U);
  EXPECT_EQ(cia402::decode_statusword(static_cast<std::uint16_t>(rig.read)),
            cia402::State::SwitchOnDisabled);
}

TEST(SimulatedDrive, AbortsWithTheCiA301Codes) {
  DriveRig rig;
  EXPECT_EQ(rig.transfer(SdoKind::Upload, 0x2000, 0), code(Abort::NoObject));
  EXPECT_EQ(rig.transfer(SdoKind::Upload, 0x1017, 1), code(Abort::NoSubindex));
  EXPECT_EQ(rig.transfer(SdoKind::Download, 0x6041, 0, 2, 0), code(Abort::ReadOnly));
  EXPECT_EQ(rig.transfer(SdoKind::Download, 0x1017, 0, 4, 100), code(Abort::LengthMismatch));
  EXPECT_EQ(rig.transfer(SdoKind::Download, 0x6060, 0, 1, 1), code(Abort::ValueRange));
  // Mapping while the PDO is valid, an object that cannot be mapped, too many bits.
  EXPECT_EQ(rig.transfer(SdoKind::Download, 0x1600, 0, 1, 0), code(Abort::DeviceState));
  EXPECT_EQ(rig.transfer(SdoKind::Download, 0x1400, 1, 4, 0x8000'0200U + kNode), 0U);
  EXPECT_EQ(rig.transfer(SdoKind::Download, 0x1600, 0, 1, 0), 0U);
  EXPECT_EQ(rig.transfer(SdoKind::Download, 0x1600, 1, 4, 0x1017'0010U), code(Abort::CannotMap));
  EXPECT_EQ(rig.transfer(SdoKind::Download, 0x1600, 1, 4, 0x6041'0010U), code(Abort::CannotMap));
  EXPECT_EQ(rig.transfer(SdoKind::Download, 0x1600, 1, 4, 0x607A'0010U), code(Abort::CannotMap));
  for (std::uint8_t sub = 1; sub <= 3; ++sub) {
    EXPECT_EQ(rig.transfer(SdoKind::Download, 0x1600, sub, 4, 0x607A'0020U), 0U);
  }
  EXPECT_EQ(rig.transfer(SdoKind::Download, 0x1600, 0, 1, 3), code(Abort::MappingTooLong));
  EXPECT_EQ(rig.transfer(SdoKind::Download, 0x1600, 0, 1, 2), 0U);
  EXPECT_EQ(rig.transfer(SdoKind::Download, 0x1600, 1, 4, 0x6040'0010U),
            code(Abort::DeviceState));  // entries change only while sub 0 is 0
}

TEST(SimulatedDrive, AbortsSegmentedTransfers) {
  DriveRig rig;
  CanFrame frame;
  frame.id = cob_id(FunctionCode::SdoRx, kNode);
  frame.length = 8;
  frame.data = {0x21, 0x00, 0x10, 0x00, 4, 0, 0, 0};  // initiate segmented download of 0x1000
  CanFrame answer;
  ASSERT_EQ(rig.master_bus.receive(answer, 0), Status::Ok);  // the boot-up message
  ASSERT_EQ(rig.master_bus.send(frame), Status::Ok);
  rig.pump();
  ASSERT_EQ(rig.master_bus.receive(answer, 0), Status::Ok);
  SdoResponse response;
  ASSERT_EQ(decode_sdo_response(answer, response), Status::Ok);
  EXPECT_EQ(response.kind, SdoKind::Abort);
  EXPECT_EQ(response.index, 0x1000);
  EXPECT_EQ(response.abort_code, code(Abort::InvalidCommand));
}

TEST(SimulatedDrive, ProducesHeartbeatsAtTheConfiguredPeriod) {
  DriveRig rig;
  CanFrame frame;
  ASSERT_EQ(rig.master_bus.receive(frame, 0), Status::Ok);  // boot-up
  EXPECT_EQ(frame.id, 0x700U + kNode);
  EXPECT_EQ(frame.data[0], 0x00);
  EXPECT_EQ(rig.transfer(SdoKind::Download, 0x1017, 0, 2, 100), 0U);
  int heartbeats = 0;  // the one at 0 ms went out during the transfer
  for (rig.now = 1'000'000; rig.now <= 1'000'000'000; rig.now += 1'000'000) {
    rig.pump();
    while (is_ok(rig.master_bus.receive(frame, 0))) {
      if (frame.id == 0x700U + kNode) {
        EXPECT_EQ(frame.data[0], 0x7F);  // pre-operational
        ++heartbeats;
      }
    }
  }
  EXPECT_EQ(heartbeats, 10);  // at 100, 200, ..., 1000 ms
}

TEST(SimulatedDrive, ResetCommunicationRestoresTheDefaultMappingAndBootsUp) {
  DriveRig rig;
  EXPECT_EQ(rig.transfer(SdoKind::Download, 0x1800, 1, 4, 0x8000'0180U + kNode), 0U);
  EXPECT_EQ(rig.transfer(SdoKind::Download, 0x1A00, 0, 1, 0), 0U);
  CanFrame frame;
  while (is_ok(rig.master_bus.receive(frame, 0))) {
  }
  rig.nmt(NmtCommand::ResetCommunication);
  ASSERT_EQ(rig.master_bus.receive(frame, 0), Status::Ok);
  EXPECT_EQ(frame.id, 0x700U + kNode);
  EXPECT_EQ(frame.data[0], 0x00);
  EXPECT_EQ(rig.transfer(SdoKind::Upload, 0x1A00, 0), 0U);
  EXPECT_EQ(rig.read, 1U);
  EXPECT_EQ(rig.transfer(SdoKind::Upload, 0x1800, 1), 0U);
  EXPECT_EQ(rig.read, 0x180U + kNode);
}

TEST(SimulatedDrive, FollowsTheTargetWithinItsVelocityAndPositionLimits) {
  DriveRig rig;
  ASSERT_EQ(rig.transfer(SdoKind::Download, 0x1800, 2, 1, 1), 0U);   // TPDO on every SYNC
  ASSERT_EQ(rig.transfer(SdoKind::Download, 0x60C2, 1, 1, 10), 0U);  // 10 ms
  ASSERT_EQ(rig.transfer(SdoKind::Download, 0x6060, 0, 1, 8), 0U);
  ASSERT_EQ(rig.transfer(SdoKind::Download, 0x6065, 0, 4, 100'000), 0U);
  rig.start_and_enable();
  ASSERT_EQ(rig.drive.state(), cia402::State::OperationEnabled);
  // A target 0.3 rad away: 1 rad/s for 10 ms per SYNC moves 0.01 rad per SYNC.
  ASSERT_EQ(rig.transfer(SdoKind::Download, 0x607A, 0, 4, 3000), 0U);
  rig.sync();
  EXPECT_NEAR(rig.drive.position(), 0.01, 1e-12);
  for (int k = 0; k < 40; ++k)
    rig.sync();
  EXPECT_NEAR(rig.drive.position(), 0.3, 1e-12);
  // Past the upper limit (0.5 rad): clamped, internal limit active in the statusword.
  ASSERT_EQ(rig.transfer(SdoKind::Download, 0x607A, 0, 4, 9000), 0U);
  for (int k = 0; k < 40; ++k)
    rig.sync();
  EXPECT_NEAR(rig.drive.position(), 0.5, 1e-12);
  EXPECT_EQ(rig.transfer(SdoKind::Upload, 0x6041, 0), 0U);
  EXPECT_NE(rig.read & cia402::kInternalLimitActive, 0U);
  EXPECT_EQ(rig.transfer(SdoKind::Upload, 0x6064, 0), 0U);
  EXPECT_EQ(static_cast<std::int32_t>(rig.read), 5000);
}

TEST(SimulatedDrive, LeavingOperationalDropsThePowerStage) {
  DriveRig rig;
  ASSERT_EQ(rig.transfer(SdoKind::Download, 0x6060, 0, 1, 8), 0U);
  rig.start_and_enable();
  ASSERT_EQ(rig.drive.state(), cia402::State::OperationEnabled);
  rig.nmt(NmtCommand::EnterPreOperational);
  EXPECT_EQ(rig.drive.nmt_state(), NmtState::PreOperational);
  EXPECT_EQ(rig.drive.state(), cia402::State::SwitchOnDisabled);
}

}  // namespace
}  // namespace birp::drivers
