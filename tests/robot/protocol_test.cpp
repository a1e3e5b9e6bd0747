// Codec of the visgrasp robot protocol v2: CRC vector, COBS vectors and round trips, message
// round trips, and the decoder's handling of damaged input (issue 6).
#include <gtest/gtest.h>

#include <cmath>
#include <numeric>
#include <random>
#include <vector>

#include "robot/protocol.h"

using namespace visgrasp::robot;

namespace {

using Bytes = std::vector<std::uint8_t>;

Bytes cobs(const Bytes& in) {
  Bytes out(in.size() + in.size() / 254 + 1);
  out.resize(cobsEncode(in, out));
  return out;
}

std::vector<Frame> decodeAll(Decoder& d, const Bytes& stream) {
  std::vector<Frame> frames;
  d.feed(stream, [&](const Frame& f) { frames.push_back(f); });
  return frames;
}

Bytes concat(std::initializer_list<Bytes> parts) {
  Bytes out;
  for (const auto& p : parts) out.insert(out.end(), p.begin(), p.end());
  return out;
}

RobotState sampleState() {
  RobotState s;
  s.time_us = 123456789;
  s.last_command_seq = 77;
  s.left_ticks = -100000;
  s.right_ticks = 2147483647;
  s.theta1 = 0.3f;
  s.theta2 = -1.2f;
  s.faults = kFaultCommandTimeout | kFaultLowBattery;
  s.gripper = GripperState::Closed;
  s.range_count = kMaxRangeSensors;
  for (std::size_t i = 0; i < kMaxRangeSensors; ++i) s.ranges[i] = 0.1f * float(i);
  return s;
}

}  // namespace

TEST(Crc32c, StandardCheckValue) {
  const std::string check = "123456789";
  EXPECT_EQ(crc32c({reinterpret_cast<const std::uint8_t*>(check.data()), check.size()}),
            0xE3069283u);
}

TEST(Crc32c, IncrementalEqualsWhole) {
  const Bytes data = {1, 2, 3, 4, 5, 6, 7, 8, 9, 10};
  const std::uint32_t whole = crc32c(data);
  const std::uint32_t part = crc32c(std::span(data).subspan(4), crc32c(std::span(data).first(4)));
  EXPECT_EQ(whole, part);
  // RFC 3720 B.4 test vector: 32 bytes of zeros.
  EXPECT_EQ(crc32c(Bytes(32, 0)), 0x8A9136AAu);
}

TEST(Cobs, KnownVectors) {
  EXPECT_EQ(cobs({}), (Bytes{0x01}));
  EXPECT_EQ(cobs({0x00}), (Bytes{0x01, 0x01}));
  EXPECT_EQ(cobs({0x00, 0x00}), (Bytes{0x01, 0x01, 0x01}));
  EXPECT_EQ(cobs({0x11, 0x22, 0x00, 0x33}), (Bytes{0x03, 0x11, 0x22, 0x02, 0x33}));
  EXPECT_EQ(cobs({0x11, 0x22, 0x33, 0x44}), (Bytes{0x05, 0x11, 0x22, 0x33, 0x44}));
  EXPECT_EQ(cobs({0x11, 0x00, 0x00, 0x00}), (Bytes{0x02, 0x11, 0x01, 0x01, 0x01}));
  // 254 non-zero bytes: one full block, no closing code.
  Bytes run(254);
  std::iota(run.begin(), run.end(), std::uint8_t(1));
  Bytes expected = {0xFF};
  expected.insert(expected.end(), run.begin(), run.end());
  EXPECT_EQ(cobs(run), expected);
  // 255 bytes 01..FF: a full block then a block of one.
  Bytes run255(255);
  std::iota(run255.begin(), run255.end(), std::uint8_t(1));
  Bytes expected255 = expected;
  expected255.push_back(0x02);
  expected255.push_back(0xFF);
  EXPECT_EQ(cobs(run255), expected255);
}

TEST(Cobs, RoundTripRandomInputs) {
  std::mt19937 rng(6);
  for (int trial = 0; trial < 3000; ++trial) {
    Bytes in(rng() % 700);
    const int zero_share = int(rng() % 4);  // from no zeros to many zeros
    for (auto& b : in) b = (int(rng() % 4) < zero_share) ? 0 : std::uint8_t(rng());
    const Bytes enc = cobs(in);
    ASSERT_LE(enc.size(), in.size() + in.size() / 254 + 1);
    ASSERT_EQ(std::count(enc.begin(), enc.end(), 0), 0);
    Bytes dec(enc.size());
    const std::ptrdiff_t n = cobsDecode(enc, dec);
    ASSERT_EQ(n, std::ptrdiff_t(in.size()));
    dec.resize(std::size_t(n));
    ASSERT_EQ(dec, in);
  }
}

TEST(Cobs, RejectsMalformedInput) {
  Bytes out(16);
  EXPECT_EQ(cobsDecode(Bytes{0x05, 0x11, 0x22}, out), -1);        // code runs past the end
  EXPECT_EQ(cobsDecode(Bytes{0x03, 0x11, 0x00, 0x22}, out), -1);  // zero inside
  EXPECT_EQ(cobsDecode(Bytes{0x00}, out), -1);
  Bytes small(2);
  EXPECT_EQ(cobsDecode(Bytes{0x04, 1, 2, 3}, small), -1);  // output too small
}

TEST(Protocol, EveryMessageRoundTrips) {
  HelloAck ack;
  ack.capabilities = kCapArm | kCapGripper;
  ack.range_sensors = 3;
  ack.setFirmwareName("a-very-long-firmware-name-truncated");
  ErrorMessage err;
  err.code = ErrorCode::InvalidCommand;
  err.setText(std::string(100, 'x'));  // truncated to 64
  RobotState no_ranges = sampleState();
  no_ranges.range_count = 0;
  ack.nonce = 0xDEADBEEFu;
  ack.robot_id = 0x01020304u;
  const std::vector<Message> messages = {Hello{250, 20, 0xA1B2C3D4u},
                                         Heartbeat{},
                                         VelocityCommand{0xFFFFFFFFu, 0.3f, -1.0f, 0.8f, -1.0f},
                                         GripperCommand{5, GripperAction::Close},
                                         StopCommand{9},
                                         ack,
                                         sampleState(),
                                         no_ranges,
                                         err};
  std::uint16_t seq = 65530;  // crosses the wrap
  for (const Message& m : messages) {
    const Bytes wire = encodeFrame(m, seq);
    ASSERT_LE(wire.size(), kMaxWireFrame);
    ASSERT_EQ(wire.back(), 0);
    ASSERT_EQ(std::count(wire.begin(), wire.end(), 0), 1);
    Decoder d;
    const auto frames = decodeAll(d, wire);
    ASSERT_EQ(frames.size(), 1u) << describe({1, seq, m});
    EXPECT_EQ(frames[0].seq, seq);
    EXPECT_EQ(frames[0].message, m) << describe(frames[0]);
    EXPECT_EQ(typeOf(frames[0].message), typeOf(m));
    ++seq;
  }
  EXPECT_EQ(ack.firmwareName(), "a-very-long-firm");
  EXPECT_EQ(err.text().size(), kMaxErrorText);
}

TEST(Protocol, FieldsAreLittleEndianAtDocumentedOffsets) {
  std::array<std::uint8_t, kMaxRawFrame> raw{};
  const std::size_t n = encodeRaw(VelocityCommand{0x04030201u, 1.0f, 0, 0, -2.0f}, 0xBEEF, raw);
  ASSERT_EQ(n, kHeaderSize + 20 + kCrcSize);
  EXPECT_EQ(raw[0], kProtocolVersion);
  EXPECT_EQ(raw[1], 0x03);
  EXPECT_EQ(raw[2], 0xEF);  // seq low byte first
  EXPECT_EQ(raw[3], 0xBE);
  EXPECT_EQ((Bytes(raw.begin() + 4, raw.begin() + 8)), (Bytes{1, 2, 3, 4}));
  EXPECT_EQ((Bytes(raw.begin() + 8, raw.begin() + 12)), (Bytes{0x00, 0x00, 0x80, 0x3F}));  // 1.0f
  EXPECT_EQ((Bytes(raw.begin() + 20, raw.begin() + 24)), (Bytes{0x00, 0x00, 0x00, 0xC0}));
  const std::uint32_t crc = crc32c(std::span(raw).first(24));
  EXPECT_EQ(raw[24], crc & 0xFF);
  EXPECT_EQ(raw[27], crc >> 24);
}

TEST(Decoder, GarbageBeforeAFrameCostsAtMostThatFrame) {
  const Bytes a = encodeFrame(StopCommand{1}, 1);
  const Bytes b = encodeFrame(StopCommand{2}, 2);
  const Bytes garbage = {0x13, 0x37, 0xAA, 0x55, 0x01};
  {  // garbage without delimiter merges with a: a is lost, b decodes
    Decoder d;
    const auto frames = decodeAll(d, concat({garbage, a, b}));
    ASSERT_EQ(frames.size(), 1u);
    EXPECT_EQ(frames[0].message, Message(StopCommand{2}));
    EXPECT_EQ(d.stats().resyncs, 1u);
    EXPECT_EQ(d.stats().bytes_skipped, garbage.size() + a.size() - 1);
  }
  {  // a leading delimiter flushes the garbage: both decode
    Decoder d;
    const auto frames = decodeAll(d, concat({garbage, {0x00}, a, b}));
    ASSERT_EQ(frames.size(), 2u);
    EXPECT_EQ(d.stats().errors(), 1u);
  }
}

TEST(Decoder, CountsEachClassOfBadFrame) {
  Decoder d;
  Bytes crc_bad = encodeFrame(Heartbeat{}, 0);
  crc_bad[crc_bad.size() - 2] ^= 0x10;  // a CRC byte
  decodeAll(d, crc_bad);
  EXPECT_EQ(d.stats().crc_errors, 1u);

  decodeAll(d, concat({Bytes(500, 0x41), {0x00}}));
  EXPECT_EQ(d.stats().oversize, 1u);

  decodeAll(d, Bytes{0x03, 0x01, 0x00});  // too short for header + CRC
  EXPECT_EQ(d.stats().malformed, 1u);

  // Valid CRC but unknown type / other version / wrong payload length.
  auto framed = [](Bytes raw) {
    const std::uint32_t crc = crc32c(raw);
    for (int i = 0; i < 4; ++i) raw.push_back(std::uint8_t(crc >> (8 * i)));
    Bytes wire = cobs(raw);
    wire.push_back(0);
    return wire;
  };
  decodeAll(d, framed({kProtocolVersion, 0x7E, 0, 0}));
  EXPECT_EQ(d.stats().unknown_type, 1u);
  decodeAll(d, framed({1, 0x02, 0, 0}));  // a v1 heartbeat
  EXPECT_EQ(d.stats().bad_version, 1u);
  decodeAll(d, framed({kProtocolVersion, 0x05, 0, 0, 1, 2}));  // Stop with 2 payload bytes
  EXPECT_EQ(d.stats().malformed, 2u);
  decodeAll(d, framed({kProtocolVersion, 0x01, 0, 0, 0xFA, 0, 0x14, 0}));  // a v1-sized Hello
  EXPECT_EQ(d.stats().malformed, 3u);

  EXPECT_EQ(d.stats().frames, 0u);
  EXPECT_EQ(d.stats().resyncs, 7u);
  // Empty frames (repeated delimiters) are not errors.
  decodeAll(d, Bytes(10, 0x00));
  EXPECT_EQ(d.stats().resyncs, 7u);
  // And the decoder still works afterwards.
  EXPECT_EQ(decodeAll(d, encodeFrame(Heartbeat{}, 1)).size(), 1u);
}

TEST(Decoder, ChunkingDoesNotMatter) {
  Bytes stream;
  for (std::uint32_t i = 0; i < 50; ++i) {
    const Bytes f = encodeFrame(VelocityCommand{i, 0.01f * float(i), 0, 0, 0}, std::uint16_t(i));
    stream.insert(stream.end(), f.begin(), f.end());
  }
  Decoder whole, bytewise;
  const auto expected = decodeAll(whole, stream);
  std::vector<Frame> got;
  for (std::uint8_t b : stream) {
    bytewise.feed(std::span(&b, 1), [&](const Frame& f) { got.push_back(f); });
  }
  ASSERT_EQ(expected.size(), 50u);
  ASSERT_EQ(got.size(), expected.size());
  for (std::size_t i = 0; i < got.size(); ++i) EXPECT_EQ(got[i].message, expected[i].message);
}

TEST(Protocol, DescribeNamesTypeAndFields) {
  const std::string line = describe({1, 12, VelocityCommand{40, 0.1f, -0.02f, 0, 0}});
  EXPECT_EQ(line, "VEL #12 seq=40 v=0.100 w=-0.020 dth1=0.000 dth2=0.000");
  ErrorMessage e;
  e.code = ErrorCode::NotReady;
  e.setText("bad\nline");
  EXPECT_EQ(describe({1, 1, e}), "ERROR #1 code=5 \"bad?line\"");
}

// The v2 layouts (docs/protocol.md section 4): Hello 8 bytes with the nonce at offset 4, HelloAck
// 31 bytes with the nonce at 23 and the robot id at 27, all little-endian.
TEST(Protocol, V2HelloCarriesTheNonceAndHelloAckTheRobotsIdentity) {
  std::array<std::uint8_t, kMaxRawFrame> raw{};
  ASSERT_EQ(encodeRaw(Hello{250, 20, 0x04030201u}, 0, raw), kHeaderSize + 8 + kCrcSize);
  EXPECT_EQ(raw[0], 2);
  EXPECT_EQ((Bytes(raw.begin() + 4, raw.begin() + 12)), (Bytes{0xFA, 0, 0x14, 0, 1, 2, 3, 4}));
  HelloAck ack;
  ack.setFirmwareName("fw");
  ack.nonce = 0x04030201u;
  ack.robot_id = 0x0D0C0B0Au;
  ASSERT_EQ(encodeRaw(ack, 0, raw), kHeaderSize + 31 + kCrcSize);
  EXPECT_EQ(raw[kHeaderSize], 2);  // protocol_version
  EXPECT_EQ((Bytes(raw.begin() + kHeaderSize + 23, raw.begin() + kHeaderSize + 31)),
            (Bytes{1, 2, 3, 4, 0x0A, 0x0B, 0x0C, 0x0D}));
}

// A good-CRC frame of another version is counted and reported with its version byte; a frame
// of this version is not.
TEST(Decoder, ReportsAForeignVersionToTheReceiver) {
  Bytes raw = {1, 0x02, 0, 0};  // a v1 heartbeat
  const std::uint32_t crc = crc32c(raw);
  for (int i = 0; i < 4; ++i) raw.push_back(std::uint8_t(crc >> (8 * i)));
  Bytes wire = cobs(raw);
  wire.push_back(0);
  const Bytes ours = encodeFrame(Heartbeat{}, 0);
  wire.insert(wire.end(), ours.begin(), ours.end());
  Decoder d;
  std::vector<int> foreign;
  int frames = 0;
  d.feed(
      wire, [&](const Frame&) { ++frames; }, [&](std::uint8_t v) { foreign.push_back(v); });
  EXPECT_EQ(foreign, std::vector<int>{1});
  EXPECT_EQ(frames, 1);
  EXPECT_EQ(d.stats().bad_version, 1u);
}

// Values a newer peer may send get through, raw: an Error code outside 1..7, a State's gripper
// byte above 4, a Gripper action other than 0/1 (the robot judges it, not the decoder).
TEST(Decoder, NewerPeersValuesGetThroughRaw) {
  ErrorMessage e;
  e.code = ErrorCode(9);
  e.setText("from the future");
  RobotState s = sampleState();
  s.gripper = GripperState(7);
  const GripperCommand g{3, GripperAction(5)};
  for (const Message& m : std::vector<Message>{e, s, g}) {
    Decoder d;
    const auto frames = decodeAll(d, encodeFrame(m, 1));
    ASSERT_EQ(frames.size(), 1u) << describe({kProtocolVersion, 1, m});
    EXPECT_EQ(frames[0].message, m);
  }
  EXPECT_EQ(describe({kProtocolVersion, 1, e}), "ERROR #1 code=9 \"from the future\"");
  EXPECT_NE(describe({kProtocolVersion, 1, s}).find("grip=unknown(7)"), std::string::npos);
  EXPECT_EQ(describe({kProtocolVersion, 1, g}), "GRIPPER #1 seq=3 action=5");
}
