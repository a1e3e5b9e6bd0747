// The example frames in docs/protocol.md are real: each ```hex block's raw bytes carry a valid
// CRC-32C, its wire bytes are COBS(raw) + 0x00, the decoder accepts them and the decoded message
// reads as the "decodes as:" line below the block. Every v2 message type appears (issue 6).
#include <gtest/gtest.h>

#include <set>
#include <string>
#include <vector>

#include "doc_examples.h"
#include "robot/protocol.h"

using namespace visgrasp::robot;
using visgrasp::test::Bytes;

TEST(ProtocolDoc, ExampleFramesDecodeAsDocumented) {
  const std::string doc = visgrasp::test::readProtocolDoc();
  ASSERT_FALSE(doc.empty());
  EXPECT_NE(doc.find("visgrasp robot protocol v2"), std::string::npos);
  EXPECT_NE(doc.find("0xE3069283"), std::string::npos) << "the CRC check value is documented";
  const auto list = visgrasp::test::docExamples(doc);
  std::set<MessageType> seen;
  for (const visgrasp::test::DocExample& e : list) {
    SCOPED_TRACE("docs/protocol.md line " + std::to_string(e.line));
    ASSERT_GE(e.raw.size(), kHeaderSize + kCrcSize);
    ASSERT_FALSE(e.wire.empty());
    ASSERT_FALSE(e.decodes_as.empty()) << "no 'decodes as:' line after the block";
    // CRC-32C over the raw bytes before the CRC, little-endian at the end.
    const std::size_t body = e.raw.size() - kCrcSize;
    const std::uint32_t crc = crc32c(std::span(e.raw).first(body));
    for (std::size_t i = 0; i < kCrcSize; ++i) {
      EXPECT_EQ(e.raw[body + i], std::uint8_t(crc >> (8 * i))) << "CRC byte " << i;
    }
    // wire = COBS(raw) + 0x00.
    Bytes cobs(e.raw.size() + 2);
    cobs.resize(cobsEncode(e.raw, cobs));
    cobs.push_back(0);
    EXPECT_EQ(cobs, e.wire);
    // The decoder accepts exactly one frame and it reads as documented.
    Decoder d;
    std::vector<Frame> frames;
    d.feed(e.wire, [&](const Frame& f) { frames.push_back(f); });
    ASSERT_EQ(frames.size(), 1u) << "decoder stats: crc " << d.stats().crc_errors << " malformed "
                                 << d.stats().malformed;
    EXPECT_EQ(describe(frames[0]), e.decodes_as);
    // And re-encoding the decoded message gives the same bytes.
    EXPECT_EQ(encodeFrame(frames[0].message, frames[0].seq), e.wire);
    seen.insert(typeOf(frames[0].message));
  }
  for (MessageType t :
       {MessageType::Hello, MessageType::Heartbeat, MessageType::Velocity, MessageType::Gripper,
        MessageType::Stop, MessageType::HelloAck, MessageType::State, MessageType::Error}) {
    EXPECT_TRUE(seen.count(t)) << "no example frame for " << typeName(t);
  }
}
