#include <drivers/sdo_client.hpp>

#include <gtest/gtest.h>

#include "../../support/memory_can_bus.hpp"

namespace birp::drivers {
namespace {

struct ClientRig {
  testing::MemoryCanBus::Network network;
  testing::MemoryCanBus client_bus{network};
  testing::MemoryCanBus server_bus{network};
  SdoClient client;
  ClientRig() { client.reset(4); }

  SdoRequest received() {
    CanFrame frame;
    EXPECT_EQ(server_bus.receive(frame, 0), Status::Ok);
    SdoRequest request;
    EXPECT_EQ(decode_sdo_request(frame, request), Status::Ok);
    return request;
  }
};

TEST(SdoClient, TimesOutAndTellsTheServer) {
  ClientRig rig;
  ASSERT_EQ(rig.client.start({SdoKind::Upload, 0x1000, 0, 0, 0, 0}, 0, 100, rig.client_bus),
            Status::Ok);
  EXPECT_EQ(rig.client.start({SdoKind::Upload, 0x1001, 0, 0, 0, 0}, 0, 100, rig.client_bus),
            Status::NotReady);  // one transfer at a time
  (void)rig.received();
  rig.client.poll(99, rig.client_bus);
  EXPECT_EQ(rig.client.state(), SdoTransferState::Pending);
  rig.client.poll(100, rig.client_bus);
  EXPECT_EQ(rig.client.state(), SdoTransferState::Failed);
  EXPECT_EQ(rig.client.result(), Status::Timeout);
  const SdoRequest abort = rig.received();
  EXPECT_EQ(abort.kind, SdoKind::Abort);
  EXPECT_EQ(abort.index, 0x1000);
  EXPECT_EQ(abort.abort_code, static_cast<std::uint32_t>(SdoAbortCode::Timeout));
}

TEST(SdoClient, AnAnswerForAnotherObjectIsAProtocolError) {
  ClientRig rig;
  ASSERT_EQ(rig.client.start({SdoKind::Download, 0x1017, 0, 2, 100, 0}, 0, 100, rig.client_bus),
            Status::Ok);
  SdoResponse wrong;
  wrong.kind = SdoKind::Download;
  wrong.index = 0x1018;
  EXPECT_EQ(rig.client.on_response(encode_sdo_response(4, wrong)), Status::ProtocolError);
  EXPECT_EQ(rig.client.state(), SdoTransferState::Failed);
  EXPECT_EQ(rig.client.result(), Status::ProtocolError);
}

TEST(SdoClient, KeepsAbortCodesAndIgnoresMalformedAnswers) {
  ClientRig rig;
  ASSERT_EQ(rig.client.start({SdoKind::Upload, 0x6061, 0, 0, 0, 0}, 0, 100, rig.client_bus),
            Status::Ok);
  CanFrame garbage;
  garbage.id = 0x584;
  garbage.length = 3;
  EXPECT_EQ(rig.client.on_response(garbage), Status::Malformed);
  EXPECT_EQ(rig.client.state(), SdoTransferState::Pending);
  SdoResponse abort;
  abort.kind = SdoKind::Abort;
  abort.index = 0x6061;
  abort.abort_code = 0x0800'0022;
  EXPECT_EQ(rig.client.on_response(encode_sdo_response(4, abort)), Status::Ok);
  EXPECT_EQ(rig.client.result(), Status::SdoAborted);
  EXPECT_EQ(rig.client.abort_code(), 0x0800'0022U);
  rig.client.acknowledge();
  EXPECT_EQ(rig.client.start({SdoKind::Download, 0x6060, 0, 5, 8, 0}, 0, 100, rig.client_bus),
            Status::InvalidArgument);
}

}  // namespace
}  // namespace birp::drivers
