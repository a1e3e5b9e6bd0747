// Property test of the streaming decoder: a million frames, clean or damaged (random bytes, bit
// flips, truncations, dropped/inserted bytes, concatenations), fed in random chunks (issue 6).
// Oracle, computed without the decoder: split the stream at 0x00; a chunk is a good frame only
// if it is exactly the bytes of a frame we encoded; every other non-empty chunk must be counted
// as an error, and the decoded frames must be exactly the good ones, in order.
#include <gtest/gtest.h>

#include <random>
#include <string>
#include <unordered_map>
#include <vector>

#include "robot/protocol.h"

using namespace visgrasp::robot;

namespace {

using Bytes = std::vector<std::uint8_t>;

float randomFloat(std::mt19937_64& rng) {
  return std::uniform_real_distribution<float>(-4.0f, 4.0f)(rng);
}

Message randomMessage(std::mt19937_64& rng) {
  const auto u32 = [&] { return std::uint32_t(rng()); };
  switch (rng() % 8) {
    case 0:
      return Hello{std::uint16_t(rng()), std::uint16_t(rng()), u32()};
    case 1:
      return Heartbeat{};
    case 2:
      return VelocityCommand{u32(), randomFloat(rng), randomFloat(rng), randomFloat(rng),
                             randomFloat(rng)};
    case 3:
      return GripperCommand{u32(), GripperAction(rng() % 4)};  // 2, 3: judged by the robot
    case 4:
      return StopCommand{u32()};
    case 5: {
      HelloAck a;
      a.capabilities = std::uint8_t(rng() % 4);
      a.range_sensors = std::uint8_t(rng() % 9);
      a.command_timeout_ms = std::uint16_t(rng());
      a.setFirmwareName(std::string(rng() % 17, char('a' + rng() % 26)));
      a.nonce = u32();
      a.robot_id = u32();
      return a;
    }
    case 6: {
      RobotState s;
      s.time_us = u32();
      s.last_command_seq = u32();
      s.left_ticks = std::int32_t(u32());
      s.right_ticks = std::int32_t(u32());
      s.theta1 = randomFloat(rng);
      s.theta2 = randomFloat(rng);
      s.faults = std::uint16_t(rng());
      s.gripper = GripperState(rng() % 8);  // 5..7: a newer robot's, kept raw
      s.range_count = std::uint8_t(rng() % (kMaxRangeSensors + 1));
      for (std::size_t i = 0; i < s.range_count; ++i) s.ranges[i] = randomFloat(rng);
      return s;
    }
    default: {
      ErrorMessage e;
      e.code = ErrorCode(rng() % 10);  // 0, 8, 9: a newer peer's, kept raw
      e.setText(std::string(rng() % 65, char('A' + rng() % 26)));
      return e;
    }
  }
}

struct CleanRecord {
  std::size_t start;  // offset in the batch stream
  bool after_damage;  // the unit before it was damaged (it may be lost with that damage)
};

}  // namespace

TEST(DecoderFuzz, MillionFramesCountedAndResynchronisedWithinOneFrame) {
  constexpr int kBatches = 100;
  constexpr int kUnitsPerBatch = 10000;  // 1,000,000 units, most of them frames
  std::mt19937_64 rng(20061);
  Decoder decoder;
  std::uint64_t expected_errors = 0, expected_frames = 0, damaged_units = 0, lost_after_damage = 0;
  std::uint64_t frames_in_stream = 0;
  std::uint16_t seq = 0;
  Bytes stream;
  std::vector<CleanRecord> clean;
  std::vector<Frame> decoded;
  std::unordered_map<std::string, Frame> intended;  // wire bytes -> frame, every unit's frame

  for (int batch = 0; batch < kBatches; ++batch) {
    stream.clear();
    clean.clear();
    decoded.clear();
    intended.clear();
    bool previous_damaged = false;
    for (int unit = 0; unit < kUnitsPerBatch; ++unit) {
      const Message m = randomMessage(rng);
      const Bytes wire = encodeFrame(m, seq);
      intended.emplace(std::string(wire.begin(), wire.end()), Frame{kProtocolVersion, seq, m});
      ++frames_in_stream;
      const unsigned kind = unsigned(rng() % 100);
      if (kind < 55) {  // clean frame (runs of these are concatenations)
        clean.push_back({stream.size(), previous_damaged});
        stream.insert(stream.end(), wire.begin(), wire.end());
        previous_damaged = false;
        ++seq;
        continue;
      }
      Bytes bad = wire;
      if (kind < 65) {  // random bytes, zeros included
        bad.resize(1 + rng() % 300);
        const bool with_zeros = rng() % 2 == 0;  // without zeros, long runs are oversize
        for (auto& b : bad) {
          b = (with_zeros && rng() % 8 == 0) ? std::uint8_t(0) : std::uint8_t(1 + rng() % 255);
        }
      } else if (kind < 80) {  // 1..3 bit flips anywhere, delimiter included
        const int flips = 1 + int(rng() % 3);
        for (int i = 0; i < flips; ++i) bad[rng() % bad.size()] ^= std::uint8_t(1u << (rng() % 8));
      } else if (kind < 90) {  // truncation: the sender stopped mid-frame
        bad.resize(rng() % (wire.size() - 1));
      } else if (kind < 95) {  // a byte dropped
        bad.erase(bad.begin() + std::ptrdiff_t(rng() % (bad.size() - 1)));
      } else {  // a byte inserted inside (a 0x00 at either end would leave the frame intact)
        bad.insert(bad.begin() + std::ptrdiff_t(1 + rng() % (bad.size() - 2)), std::uint8_t(rng()));
      }
      if (bad == wire) {  // e.g. two flips of the same bit: not damaged after all
        clean.push_back({stream.size(), previous_damaged});
        stream.insert(stream.end(), wire.begin(), wire.end());
        previous_damaged = false;
        ++seq;
        continue;
      }
      stream.insert(stream.end(), bad.begin(), bad.end());
      previous_damaged = true;
      ++damaged_units;
      ++seq;
    }
    stream.push_back(0);  // end of batch: flush whatever is pending

    // Oracle: chunks between delimiters. A chunk is good iff its bytes are exactly some unit's
    // frame (usually a clean one; rarely damage re-forms one, e.g. a truncation to the first
    // byte followed by a frame that lost its first byte).
    std::vector<Frame> good;
    std::vector<std::size_t> good_starts;
    for (std::size_t i = 0, chunk_start = 0; i < stream.size(); ++i) {
      if (stream[i] != 0) continue;
      if (i > chunk_start) {
        const auto it = intended.find(std::string(stream.begin() + std::ptrdiff_t(chunk_start),
                                                  stream.begin() + std::ptrdiff_t(i + 1)));
        if (it != intended.end()) {
          good.push_back(it->second);
          good_starts.push_back(chunk_start);
        } else {
          ++expected_errors;
        }
      }
      chunk_start = i + 1;
    }
    expected_frames += good.size();

    // Decoder, fed in random chunk sizes.
    for (std::size_t pos = 0; pos < stream.size();) {
      const std::size_t n = std::min<std::size_t>(1 + rng() % 512, stream.size() - pos);
      decoder.feed(std::span(stream).subspan(pos, n),
                   [&](const Frame& f) { decoded.push_back(f); });
      pos += n;
    }

    ASSERT_EQ(decoded.size(), good.size()) << "batch " << batch;
    for (std::size_t i = 0; i < good.size(); ++i) {
      ASSERT_EQ(decoded[i].seq, good[i].seq) << "batch " << batch << " frame " << i;
      ASSERT_EQ(decoded[i].message, good[i].message) << describe(decoded[i]);
    }
    // Resynchronisation within one frame: a clean frame is lost only if damage came right
    // before it; the frame after that always decodes.
    std::size_t g = 0;
    for (const CleanRecord& c : clean) {
      while (g < good_starts.size() && good_starts[g] < c.start) ++g;
      if (g < good_starts.size() && good_starts[g] == c.start) continue;
      ASSERT_TRUE(c.after_damage) << "a clean frame after a clean frame was lost, batch " << batch;
      ++lost_after_damage;
    }
  }

  const DecoderStats& s = decoder.stats();
  EXPECT_EQ(s.frames, expected_frames);
  EXPECT_EQ(s.errors(), expected_errors);
  EXPECT_EQ(s.resyncs, expected_errors);
  EXPECT_GE(s.errors(), damaged_units / 2);  // the oracle really sees damage
  EXPECT_GE(frames_in_stream, 1000000u);
  EXPECT_GT(s.crc_errors, 0u);
  EXPECT_GT(s.malformed, 0u);
  EXPECT_GT(s.oversize, 0u);
  std::printf(
      "[fuzz] units %llu (damaged %llu), bytes %llu, frames ok %llu, crc %llu, malformed %llu, "
      "oversize %llu, bad version %llu, unknown type %llu, resyncs %llu, bytes skipped %llu, "
      "clean frames lost right after damage %llu\n",
      (unsigned long long)frames_in_stream, (unsigned long long)damaged_units,
      (unsigned long long)s.bytes, (unsigned long long)s.frames, (unsigned long long)s.crc_errors,
      (unsigned long long)s.malformed, (unsigned long long)s.oversize,
      (unsigned long long)s.bad_version, (unsigned long long)s.unknown_type,
      (unsigned long long)s.resyncs, (unsigned long long)s.bytes_skipped,
      (unsigned long long)lost_after_damage);
}
