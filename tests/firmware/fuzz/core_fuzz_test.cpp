// The firmware core's decoder and robot under ASan and UBSan (this executable compiles the C
// core itself with -fsanitize=address,undefined): a million frames, clean or damaged (random
// bytes, bit flips, truncations, dropped and inserted bytes, lost delimiters), fed to the
// streaming decoder and to a robot core in one stream. Oracle, computed without the decoder:
// split the stream at 0x00; a chunk that is exactly one frame we encoded gets that frame's
// status (good, bad payload length, unknown type, foreign version), every other non-empty chunk
// is an error, and a good frame's raw bytes come out as they went in.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <random>
#include <string_view>
#include <unordered_map>
#include <vector>

#include "vg_robot.h"

namespace {

using Bytes = std::vector<std::uint8_t>;

struct Encoded {
  Bytes raw, wire;  // wire without the delimiter
  vg_frame_status status;
};

std::size_t payloadSize(std::uint8_t type, std::mt19937_64& rng, std::uint8_t* payload) {
  switch (type) {
    case VG_MSG_HELLO:
      return VG_HELLO_SIZE;
    case VG_MSG_HEARTBEAT:
      return 0;
    case VG_MSG_VELOCITY:
      return VG_VELOCITY_SIZE;
    case VG_MSG_GRIPPER:
      return VG_GRIPPER_SIZE;
    case VG_MSG_STOP:
      return VG_STOP_SIZE;
    case VG_MSG_HELLO_ACK:
      return VG_HELLO_ACK_SIZE;
    case VG_MSG_STATE: {
      const std::uint8_t n = std::uint8_t(rng() % (VG_MAX_RANGE_SENSORS + 1));
      payload[27] = n;
      return VG_STATE_FIXED_SIZE + 4u * n;
    }
    default:
      return 1 + rng() % (VG_MAX_ERROR_TEXT + 1);
  }
}

Encoded randomFrame(std::mt19937_64& rng) {
  static const std::uint8_t kTypes[] = {VG_MSG_HELLO,   VG_MSG_HEARTBEAT, VG_MSG_VELOCITY,
                                        VG_MSG_GRIPPER, VG_MSG_STOP,      VG_MSG_HELLO_ACK,
                                        VG_MSG_STATE,   VG_MSG_ERROR};
  Encoded e;
  e.status = VG_FRAME_OK;
  std::uint8_t type = kTypes[rng() % 8];
  // Host -> robot frames most of the time, so the robot core has work to do.
  if (rng() % 4 != 0) type = kTypes[rng() % 5];
  std::uint8_t payload[VG_MAX_PAYLOAD];
  for (std::size_t i = 0; i < VG_MAX_PAYLOAD; i += 8) {  // a third of the bytes zero
    const std::uint64_t r = rng();
    for (std::size_t k = 0; k < 8; ++k) {
      const std::uint8_t b = std::uint8_t(r >> (8 * k));
      payload[i + k] = b % 3 == 0 ? 0 : b;
    }
  }
  if (type == VG_MSG_VELOCITY && rng() % 8 == 0) {  // now and then a NaN or an infinity
    const float bad = rng() % 2 ? NAN : INFINITY;
    std::memcpy(&payload[4 + 4 * (rng() % 4)], &bad, 4);
  } else if (type == VG_MSG_VELOCITY) {
    for (int i = 0; i < 4; ++i) {
      const float v = std::uniform_real_distribution<float>(-3, 3)(rng);
      std::memcpy(&payload[4 + 4 * i], &v, 4);
    }
  }
  if (type == VG_MSG_GRIPPER) payload[4] = std::uint8_t(rng() % 3);
  if (type == VG_MSG_HELLO) {  // mostly short timeouts, so the watchdog fires too
    payload[0] = std::uint8_t(50 + rng() % 100);
    payload[1] = 0;
  }
  std::size_t size = payloadSize(type, rng, payload);
  const unsigned odd = unsigned(rng() % 20);
  if (odd == 0 && size < VG_MAX_PAYLOAD && type != VG_MSG_ERROR) {
    ++size;  // a length that does not fit the type
    e.status = VG_FRAME_MALFORMED;
  } else if (odd == 1) {
    type = std::uint8_t(0x06 + rng() % 0x70);  // a type v2 does not have
    e.status = VG_FRAME_UNKNOWN_TYPE;
  }
  std::uint8_t raw[VG_MAX_RAW_FRAME];
  std::memcpy(raw + VG_HEADER_SIZE, payload, size);
  if (odd == 2) {  // another version byte, CRC good
    const std::size_t n = vg_frame_seal(raw, type, std::uint16_t(rng()), size);
    raw[0] = 1;
    vg_put_u32(raw + n - 4, vg_crc32c(0, raw, n - 4));
    e.status = VG_FRAME_BAD_VERSION;
    e.raw.assign(raw, raw + n);
  } else {
    e.raw.assign(raw, raw + vg_frame_seal(raw, type, std::uint16_t(rng()), size));
  }
  e.wire.resize(e.raw.size() + 2);
  e.wire.resize(vg_cobs_encode(e.raw.data(), e.raw.size(), e.wire.data()));
  return e;
}

// A robot core on a board made of a byte stream and plain fields.
struct FuzzBoard {
  std::uint32_t ms = 0;
  const Bytes* in = nullptr;
  std::size_t at = 0, limit = 0;  // uart_read gives in[at, limit)
  std::uint64_t tx_frames = 0, tx_bad = 0;
  bool motors_finite = true;
  vg_decoder tx{};
  vg_board board{};
  vg_config config{};
  vg_robot robot{};
  FuzzBoard() {
    config.firmware = "fuzz";
    config.range_sensors = 3;
    config.default_command_timeout_ms = 250;
    config.default_state_period_ms = 20;
    config.wheel_radius = 0.075f;
    config.wheel_base = 0.4f;
    config.limits[0] = 0.3f;
    config.limits[2] = 0.8f;
    config.gripper_timeout_ms = 100;
    board.ctx = this;
    board.millis = [](void* c) { return self(c).ms; };
    board.uart_read = [](void* c) {
      FuzzBoard& b = self(c);
      return b.at < b.limit ? int((*b.in)[b.at++]) : -1;
    };
    board.uart_write = [](void* c, const std::uint8_t* d, std::size_t n) {
      FuzzBoard& b = self(c);
      for (std::size_t i = 0; i < n; ++i) {
        const vg_frame_status s = vg_decoder_push(&b.tx, d[i]);
        if (s == VG_FRAME_NONE) continue;
        ++b.tx_frames;
        b.tx_bad += s != VG_FRAME_OK;
      }
    };
    board.set_wheels = [](void* c, float l, float r) {
      self(c).motors_finite &=
          std::isfinite(l) && std::isfinite(r) && std::fabs(l) < 100 && std::fabs(r) < 100;
    };
    board.set_joints = [](void* c, float a, float b) {
      self(c).motors_finite &= std::isfinite(a) && std::isfinite(b);
    };
    board.set_gripper = [](void*, std::uint8_t) {};
    board.read_encoders = [](void*, std::int32_t* l, std::int32_t* r) { *l = *r = 1; };
    board.read_joints = [](void*, float* a, float* b) { *a = *b = 0.5f; };
    board.read_gripper = [](void* c) { return std::uint8_t(self(c).ms / 7 % 6); };  // any
    board.read_ranges = [](void*, float* out, std::uint8_t n) {
      for (std::uint8_t i = 0; i < n; ++i) out[i] = 1.0f;
    };
    board.estop = [](void* c) { return std::uint8_t(self(c).ms % 1000 < 50); };
    board.faults = [](void* c) { return std::uint16_t(self(c).ms); };
    vg_robot_init(&robot, &config, &board);
  }
  static FuzzBoard& self(void* c) { return *static_cast<FuzzBoard*>(c); }
};

}  // namespace

TEST(FirmwareCoreFuzz, MillionFramesUnderSanitizersCountedAndResynchronised) {
  constexpr int kBatches = 100, kPerBatch = 10000;
  std::mt19937_64 rng(20261217);
  vg_decoder d{};
  FuzzBoard robot;
  std::uint64_t good = 0, errors = 0, decoded_good = 0, decoded_errors = 0, frames = 0;
  for (int batch = 0; batch < kBatches; ++batch) {
    std::vector<Encoded> batch_frames;
    batch_frames.reserve(kPerBatch);
    std::unordered_map<std::string_view, const Encoded*> sent;  // by wire bytes
    Bytes stream, unit;
    for (int i = 0; i < kPerBatch; ++i, ++frames) {
      const Encoded& e = batch_frames.emplace_back(randomFrame(rng));
      unit = e.wire;
      bool delimiter = true;
      switch (rng() % 10) {
        case 0:  // a bit flipped
          unit[rng() % unit.size()] ^= std::uint8_t(1u << (rng() % 8));
          break;
        case 1:  // cut short
          unit.resize(rng() % unit.size());
          break;
        case 2:  // a byte lost
          unit.erase(unit.begin() + std::ptrdiff_t(rng() % unit.size()));
          break;
        case 3:  // a byte inserted
          unit.insert(unit.begin() + std::ptrdiff_t(rng() % unit.size()), std::uint8_t(rng()));
          break;
        case 4:  // the delimiter lost: runs into the next frame
          delimiter = false;
          break;
        case 5:  // line noise before it, long runs now and then
          for (std::size_t k = rng() % (rng() % 8 == 0 ? 300 : 20); k > 0; --k)
            stream.push_back(std::uint8_t(rng()));
          stream.push_back(0);
          break;
        default:
          break;
      }
      stream.insert(stream.end(), unit.begin(), unit.end());
      if (delimiter) stream.push_back(0);
      sent.emplace(std::string_view(reinterpret_cast<const char*>(e.wire.data()), e.wire.size()),
                   &e);
    }
    stream.push_back(0);  // the batch ends with its last frame
    // The oracle.
    std::vector<const Encoded*> expected_ok;
    std::uint64_t expected_errors = 0;
    for (std::size_t i = 0, start = 0; i < stream.size(); ++i) {
      if (stream[i] != 0) continue;
      if (i > start) {
        const auto it =
            sent.find(std::string_view(reinterpret_cast<const char*>(&stream[start]), i - start));
        if (it != sent.end() && it->second->status == VG_FRAME_OK)
          expected_ok.push_back(it->second);
        else
          ++expected_errors;
      }
      start = i + 1;
    }
    // The decoder.
    std::size_t next_ok = 0;
    std::uint64_t batch_errors = 0;
    for (std::uint8_t byte : stream) {
      const vg_frame_status s = vg_decoder_push(&d, byte);
      if (s == VG_FRAME_NONE) continue;
      if (s != VG_FRAME_OK) {
        ++batch_errors;
        continue;
      }
      ASSERT_LT(next_ok, expected_ok.size()) << "batch " << batch;
      const Bytes& raw = expected_ok[next_ok]->raw;
      ASSERT_TRUE(d.raw_size == raw.size() && std::memcmp(d.buf, raw.data(), raw.size()) == 0)
          << "batch " << batch;
      ++next_ok;
    }
    ASSERT_EQ(next_ok, expected_ok.size()) << "batch " << batch;
    ASSERT_EQ(batch_errors, expected_errors) << "batch " << batch;
    good += expected_ok.size();
    errors += expected_errors;
    decoded_good += next_ok;
    decoded_errors += batch_errors;
    // The robot core on the same stream, a millisecond per 30 bytes.
    robot.in = &stream;
    robot.at = 0;
    while (robot.at < stream.size()) {
      robot.limit = std::min(stream.size(), robot.at + 30);
      robot.ms += rng() % 400 == 0 ? 300 : 1;  // now and then a quiet line: the watchdog
      vg_robot_poll(&robot.robot);
    }
  }
  EXPECT_EQ(frames, std::uint64_t(kBatches) * kPerBatch);
  EXPECT_EQ(decoded_good, good);
  EXPECT_EQ(decoded_errors, errors);
  // About 40 % of the units arrive as good frames (damage, odd frames, lost delimiters).
  EXPECT_GT(good, frames * 3 / 10);
  EXPECT_GT(errors, frames / 4);
  // The robot counted what its decoder saw, acted on it, and everything it sent is a good frame.
  const vg_counters& c = robot.robot.counters;
  EXPECT_EQ(c.frames, good);
  EXPECT_EQ(std::uint64_t(c.crc_errors) + c.malformed + c.oversize + c.bad_version + c.unknown_type,
            errors);
  EXPECT_GT(robot.tx_frames, 10000u);
  EXPECT_EQ(robot.tx_bad, 0u);
  EXPECT_EQ(c.frames_sent, robot.tx_frames);
  EXPECT_TRUE(robot.motors_finite);
  EXPECT_GT(c.watchdog_stops, 0u);
}
