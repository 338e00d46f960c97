// NMT, heartbeat, SYNC, SDO and EMCY frames: encoders against the byte layouts of CiA 301, and
// decoders refusing what does not fit.
#include <drivers/emcy.hpp>
#include <drivers/nmt.hpp>
#include <drivers/sdo.hpp>

#include <gtest/gtest.h>

namespace birp::drivers {
namespace {

TEST(Nmt, CommandFrameIsTwoBytesOnIdentifierZero) {
  const CanFrame frame = nmt_command_frame(NmtCommand::ResetCommunication, 5);
  EXPECT_EQ(frame.id, 0x000U);
  ASSERT_EQ(frame.length, 2);
  EXPECT_EQ(frame.data[0], 0x82);
  EXPECT_EQ(frame.data[1], 5);
  NmtCommand command = NmtCommand::Start;
  std::uint8_t node = 0;
  ASSERT_EQ(decode_nmt_command(frame, command, node), Status::Ok);
  EXPECT_EQ(command, NmtCommand::ResetCommunication);
  EXPECT_EQ(node, 5);
  CanFrame bad = frame;
  bad.data[0] = 0x03;
  EXPECT_EQ(decode_nmt_command(bad, command, node), Status::Malformed);
  bad = frame;
  bad.length = 1;
  EXPECT_EQ(decode_nmt_command(bad, command, node), Status::Malformed);
  bad = frame;
  bad.id = 0x001;
  EXPECT_EQ(decode_nmt_command(bad, command, node), Status::Ignored);
}

TEST(Nmt, HeartbeatCarriesTheStateOnSevenHundredPlusNode) {
  const CanFrame frame = heartbeat_frame(7, NmtState::Operational);
  EXPECT_EQ(frame.id, 0x707U);
  ASSERT_EQ(frame.length, 1);
  EXPECT_EQ(frame.data[0], 0x05);
  std::uint8_t node = 0;
  NmtState state = NmtState::BootUp;
  ASSERT_EQ(decode_heartbeat(frame, node, state), Status::Ok);
  EXPECT_EQ(node, 7);
  EXPECT_EQ(state, NmtState::Operational);
  CanFrame bad = frame;
  bad.data[0] = 0x06;
  EXPECT_EQ(decode_heartbeat(bad, node, state), Status::Malformed);
  bad = frame;
  bad.length = 2;
  EXPECT_EQ(decode_heartbeat(bad, node, state), Status::Malformed);
  bad.id = 0x700;  // node 0 does not exist
  EXPECT_EQ(decode_heartbeat(bad, node, state), Status::Ignored);
}

TEST(Nmt, SyncIsAnEmptyFrameOnEighty) {
  const CanFrame frame = sync_frame();
  EXPECT_EQ(frame.id, 0x080U);
  EXPECT_EQ(frame.length, 0);
  EXPECT_TRUE(is_sync(frame));
  CanFrame counter = frame;
  counter.length = 1;  // SYNC with a counter (CiA 301)
  EXPECT_TRUE(is_sync(counter));
  counter.length = 2;
  EXPECT_FALSE(is_sync(counter));
}

TEST(Sdo, ExpeditedDownloadRequestHasTheCiA301Layout) {
  SdoRequest request;
  request.kind = SdoKind::Download;
  request.index = 0x1017;
  request.subindex = 0;
  request.size = 2;
  request.value = 100;
  const CanFrame frame = encode_sdo_request(3, request);
  EXPECT_EQ(frame.id, 0x603U);
  ASSERT_EQ(frame.length, 8);
  const std::array<std::uint8_t, 8> expected{0x2B, 0x17, 0x10, 0x00, 100, 0, 0, 0};
  for (std::size_t i = 0; i < 8; ++i)
    EXPECT_EQ(frame.data[i], expected[i]) << i;
  SdoRequest decoded;
  ASSERT_EQ(decode_sdo_request(frame, decoded), Status::Ok);
  EXPECT_EQ(decoded.kind, SdoKind::Download);
  EXPECT_EQ(decoded.index, 0x1017);
  EXPECT_EQ(decoded.size, 2);
  EXPECT_EQ(decoded.value, 100U);
}

TEST(Sdo, UploadResponseAndAbortRoundTrip) {
  SdoResponse response;
  response.kind = SdoKind::Upload;
  response.index = 0x6061;
  response.size = 1;
  response.value = 8;
  CanFrame frame = encode_sdo_response(2, response);
  EXPECT_EQ(frame.id, 0x582U);
  EXPECT_EQ(frame.data[0], 0x4F);  // expedited, size indicated, 1 byte
  SdoResponse decoded;
  ASSERT_EQ(decode_sdo_response(frame, decoded), Status::Ok);
  EXPECT_EQ(decoded.kind, SdoKind::Upload);
  EXPECT_EQ(decoded.size, 1);
  EXPECT_EQ(decoded.value, 8U);
  frame.data[5] = 0xAA;  // bytes beyond the indicated size do not leak into the value
  ASSERT_EQ(decode_sdo_response(frame, decoded), Status::Ok);
  EXPECT_EQ(decoded.value, 8U);

  response.kind = SdoKind::Abort;
  response.abort_code = static_cast<std::uint32_t>(SdoAbortCode::NoObject);
  frame = encode_sdo_response(2, response);
  EXPECT_EQ(frame.data[0], 0x80);
  ASSERT_EQ(decode_sdo_response(frame, decoded), Status::Ok);
  EXPECT_EQ(decoded.kind, SdoKind::Abort);
  EXPECT_EQ(decoded.abort_code, 0x06020000U);
}

TEST(Sdo, RefusesSegmentedTransfersAndShortFrames) {
  CanFrame frame;
  frame.id = 0x601;
  frame.length = 8;
  frame.data[0] = 0x21;  // initiate download, segmented
  frame.data[1] = 0x00;
  frame.data[2] = 0x10;
  SdoRequest request;
  EXPECT_EQ(decode_sdo_request(frame, request), Status::Malformed);
  EXPECT_EQ(request.index, 0x1000);  // known, so that a server can abort the right object
  frame.length = 7;
  EXPECT_EQ(decode_sdo_request(frame, request), Status::Malformed);
  frame.length = 8;
  frame.data[0] = 0xE0;  // command specifier 7
  SdoResponse response;
  EXPECT_EQ(decode_sdo_response(frame, response), Status::Malformed);
}

TEST(Emcy, RoundTripsAndNeedsEightBytes) {
  Emcy emcy;
  emcy.code = 0x2310;
  emcy.error_register = 0x03;
  emcy.vendor = {1, 2, 3, 4, 5};
  const CanFrame frame = encode_emcy(4, emcy);
  EXPECT_EQ(frame.id, 0x084U);
  EXPECT_EQ(frame.data[0], 0x10);
  EXPECT_EQ(frame.data[1], 0x23);
  std::uint8_t node = 0;
  Emcy decoded;
  ASSERT_EQ(decode_emcy(frame, node, decoded), Status::Ok);
  EXPECT_EQ(node, 4);
  EXPECT_EQ(decoded.code, 0x2310);
  EXPECT_EQ(decoded.error_register, 0x03);
  EXPECT_EQ(decoded.vendor[4], 5);
  CanFrame bad = frame;
  bad.length = 6;
  EXPECT_EQ(decode_emcy(bad, node, decoded), Status::Malformed);
  bad = frame;
  bad.id = 0x080;  // SYNC, not an EMCY
  EXPECT_EQ(decode_emcy(bad, node, decoded), Status::Ignored);
}

}  // namespace
}  // namespace birp::drivers
