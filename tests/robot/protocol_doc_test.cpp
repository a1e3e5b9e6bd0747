// The example frames in docs/protocol.md are real: each ```hex block's raw bytes carry a valid
// CRC-32C, its wire bytes are COBS(raw) + 0x00, the decoder accepts them and the decoded message
// reads as the "decodes as:" line below the block. Every v2 message type appears (issue 6).
#include <gtest/gtest.h>

#include <fstream>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include "robot/protocol.h"
#include "visgrasp_paths.h"

using namespace visgrasp::robot;

namespace {

using Bytes = std::vector<std::uint8_t>;

std::string readDoc() {
  const std::string path = std::string(VISGRASP_RESOURCE_DIR) + "/../docs/protocol.md";
  std::ifstream in(path);
  EXPECT_TRUE(in.good()) << "cannot open " << path;
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

Bytes parseHex(const std::string& text) {
  Bytes out;
  std::istringstream in(text);
  std::string tok;
  while (in >> tok) {
    EXPECT_EQ(tok.size(), 2u) << "bad hex byte '" << tok << "'";
    out.push_back(std::uint8_t(std::stoul(tok, nullptr, 16)));
  }
  return out;
}

struct Example {
  Bytes raw, wire;
  std::string decodes_as;
  int line;
};

std::vector<Example> examples(const std::string& doc) {
  std::vector<Example> out;
  std::istringstream in(doc);
  std::string line;
  int n = 0;
  while (std::getline(in, line)) {
    ++n;
    if (line != "```hex") continue;
    Example e;
    e.line = n;
    while (std::getline(in, line) && line != "```") {
      ++n;
      if (line.rfind("raw:", 0) == 0) e.raw = parseHex(line.substr(4));
      if (line.rfind("wire:", 0) == 0) e.wire = parseHex(line.substr(5));
    }
    ++n;
    while (std::getline(in, line) && line.empty()) ++n;
    ++n;
    const std::string prefix = "decodes as: `";
    if (line.rfind(prefix, 0) == 0 && line.back() == '`') {
      e.decodes_as = line.substr(prefix.size(), line.size() - prefix.size() - 1);
    }
    out.push_back(e);
  }
  return out;
}

}  // namespace

TEST(ProtocolDoc, ExampleFramesDecodeAsDocumented) {
  const std::string doc = readDoc();
  ASSERT_FALSE(doc.empty());
  EXPECT_NE(doc.find("visgrasp robot protocol v2"), std::string::npos);
  EXPECT_NE(doc.find("0xE3069283"), std::string::npos) << "the CRC check value is documented";
  const auto list = examples(doc);
  std::set<MessageType> seen;
  for (const Example& e : list) {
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
