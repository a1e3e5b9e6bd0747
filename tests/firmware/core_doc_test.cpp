// Every example frame of docs/protocol.md through the firmware core: its CRC-32C and COBS give
// the documented bytes, its decoder accepts exactly the frame; a host -> robot example acts on
// the core as the host's own decoder reads it, and each robot -> host example is what the core
// itself sends, byte for byte, in the situation its "decodes as" line describes.
#include <gtest/gtest.h>

#include <algorithm>
#include <set>

#include "core_board.h"
#include "doc_examples.h"

using namespace visgrasp::robot;
using visgrasp::test::Bytes;
using visgrasp::test::CoreBoard;

namespace {

// The first bytes the core sends in the example's situation.
Bytes producedByCore(std::uint8_t type) {
  CoreBoard b(5000);
  b.config.firmware = "visgrasp-sim 1.0";
  b.config.robot_id = 1001;
  b.init();
  switch (type) {
    case VG_MSG_HELLO_ACK:  // HELLO_ACK #0 ... nonce=0x9e3779b9 id=1001
      b.send(Hello{250, 20, 0x9E3779B9u});
      break;
    case VG_MSG_STATE:  // STATE #1 t=1000000us cmd=41 ticks=1234/-56 ... grip=moving
      b.ms = 5000 + 980;
      b.send(Hello{2000, 20, 1});
      b.tx.clear();
      b.send(GripperCommand{40, GripperAction::Close});
      b.send(VelocityCommand{41, 0, 0, 0, 0});
      b.ticks[0] = 1234;
      b.ticks[1] = -56;
      b.theta[0] = 0.25f;
      b.theta[1] = -0.5f;
      b.sense = VG_SENSE_OPEN;
      b.ranges[0] = 0.75f;
      b.run(20);
      break;
    case VG_MSG_ERROR:  // ERROR #0 code=5: a command before Hello
      b.send(VelocityCommand{1, 0.1f, 0, 0, 0});
      break;
  }
  const auto end = std::find(b.tx.begin(), b.tx.end(), std::uint8_t(0));
  return end == b.tx.end() ? Bytes{} : Bytes(b.tx.begin(), end + 1);
}

}  // namespace

TEST(FirmwareCoreDoc, EveryExampleFrameIsTheCoresOwn) {
  const auto list = visgrasp::test::docExamples(visgrasp::test::readProtocolDoc());
  std::set<int> types;
  for (const auto& e : list) {
    SCOPED_TRACE("docs/protocol.md line " + std::to_string(e.line) + ": " + e.decodes_as);
    ASSERT_GE(e.raw.size(), VG_HEADER_SIZE + VG_CRC_SIZE);
    const std::size_t body = e.raw.size() - VG_CRC_SIZE;
    EXPECT_EQ(vg_crc32c(0, e.raw.data(), body), vg_get_u32(e.raw.data() + body));
    Bytes cobs(e.raw.size() + 2);
    cobs.resize(vg_cobs_encode(e.raw.data(), e.raw.size(), cobs.data()));
    cobs.push_back(0);
    EXPECT_EQ(cobs, e.wire);
    vg_decoder d{};
    int ok = 0;
    for (std::uint8_t byte : e.wire) {
      const vg_frame_status s = vg_decoder_push(&d, byte);
      if (s == VG_FRAME_NONE) continue;
      ASSERT_EQ(s, VG_FRAME_OK);
      ++ok;
      EXPECT_EQ(Bytes(d.buf, d.buf + d.raw_size), e.raw);
    }
    EXPECT_EQ(ok, 1);
    const std::uint8_t type = e.raw[1];
    types.insert(type);
    if (type >= 0x80) {
      EXPECT_EQ(producedByCore(type), e.wire);
      continue;
    }
    // Host -> robot: the core does what the host's decoder reads in the frame.
    Frame f;
    ASSERT_EQ(decodeRaw(e.raw, f), DecodeStatus::Ok);
    CoreBoard b;
    b.init();
    if (type != VG_MSG_HELLO) b.send(Hello{2000, 20, 1});
    b.events.clear();
    b.rx.insert(b.rx.end(), e.wire.begin(), e.wire.end());
    b.ms += 100;
    b.poll();
    if (std::holds_alternative<Heartbeat>(f.message)) {
      EXPECT_TRUE(b.events.empty()) << "a heartbeat is no event";
      EXPECT_EQ(b.robot.counters.frames, 2u);
      EXPECT_EQ(b.robot.command_ms, b.ms) << "it re-armed the watchdog";
      continue;
    }
    ASSERT_FALSE(b.events.empty());
    const vg_event& ev = b.events.back();
    if (const auto* h = std::get_if<Hello>(&f.message)) {
      EXPECT_EQ(ev.kind, VG_EVENT_SESSION);
      EXPECT_EQ(ev.timeout_ms, h->command_timeout_ms);
      EXPECT_EQ(ev.period_ms, h->state_period_ms);
      EXPECT_EQ(ev.nonce, h->nonce);
    } else if (const auto* v = std::get_if<VelocityCommand>(&f.message)) {
      EXPECT_EQ(ev.kind, VG_EVENT_VELOCITY);
      EXPECT_EQ(ev.seq, v->seq);
      EXPECT_EQ(ev.u[0], v->v);
      EXPECT_EQ(ev.u[1], v->w);
      EXPECT_EQ(ev.u[2], v->dtheta1);
      EXPECT_EQ(ev.u[3], v->dtheta2);
    } else if (const auto* g = std::get_if<GripperCommand>(&f.message)) {
      EXPECT_EQ(ev.kind, VG_EVENT_GRIPPER);
      EXPECT_EQ(ev.seq, g->seq);
      EXPECT_EQ(ev.action, std::uint8_t(g->action));
    } else if (const auto* s = std::get_if<StopCommand>(&f.message)) {
      EXPECT_EQ(ev.kind, VG_EVENT_STOP);
      EXPECT_EQ(ev.seq, s->seq);
    } else {
      ADD_FAILURE() << "an example of no host -> robot type";
    }
  }
  EXPECT_EQ(types, (std::set<int>{VG_MSG_HELLO, VG_MSG_HEARTBEAT, VG_MSG_VELOCITY, VG_MSG_GRIPPER,
                                  VG_MSG_STOP, VG_MSG_HELLO_ACK, VG_MSG_STATE, VG_MSG_ERROR}));
}
