// visgrasp robot protocol v2: codec (see protocol.h and docs/protocol.md).
#include "robot/protocol.h"

#include <algorithm>
#include <bit>
#include <cmath>
#include <cstdio>
#include <cstring>

namespace visgrasp::robot {

namespace {

static_assert(kProtocolVersion == VG_PROTOCOL_VERSION && kHeaderSize == VG_HEADER_SIZE &&
              kCrcSize == VG_CRC_SIZE && kMaxRawFrame == VG_MAX_RAW_FRAME &&
              kMaxEncodedFrame == VG_MAX_ENCODED_FRAME &&
              kMaxRangeSensors == VG_MAX_RANGE_SENSORS && kMaxErrorText == VG_MAX_ERROR_TEXT &&
              kFirmwareNameSize == VG_FIRMWARE_NAME_SIZE);

// Little-endian writer into a fixed buffer (callers size it from the message layout).
struct Writer {
  std::uint8_t* p;
  std::size_t n = 0;
  void u8(std::uint8_t v) { p[n++] = v; }
  void u16(std::uint16_t v) {
    u8(std::uint8_t(v));
    u8(std::uint8_t(v >> 8));
  }
  void u32(std::uint32_t v) {
    u16(std::uint16_t(v));
    u16(std::uint16_t(v >> 16));
  }
  void i32(std::int32_t v) { u32(static_cast<std::uint32_t>(v)); }
  void f32(float v) { u32(std::bit_cast<std::uint32_t>(v)); }
  void bytes(const char* s, std::size_t len) {
    std::memcpy(p + n, s, len);
    n += len;
  }
};

// Little-endian reader; the caller has checked the payload length first.
struct Reader {
  const std::uint8_t* p;
  std::size_t n = 0;
  std::uint8_t u8() { return p[n++]; }
  std::uint16_t u16() {
    std::uint16_t lo = u8();
    return std::uint16_t(lo | (std::uint16_t(u8()) << 8));
  }
  std::uint32_t u32() {
    std::uint32_t lo = u16();
    return lo | (std::uint32_t(u16()) << 16);
  }
  std::int32_t i32() { return static_cast<std::int32_t>(u32()); }
  float f32() { return std::bit_cast<float>(u32()); }
};

void writePayload(Writer& w, const Hello& m) {
  w.u16(m.command_timeout_ms);
  w.u16(m.state_period_ms);
  w.u32(m.nonce);
}
void writePayload(Writer&, const Heartbeat&) {}
void writePayload(Writer& w, const VelocityCommand& m) {
  w.u32(m.seq);
  w.f32(m.v);
  w.f32(m.w);
  w.f32(m.dtheta1);
  w.f32(m.dtheta2);
}
void writePayload(Writer& w, const GripperCommand& m) {
  w.u32(m.seq);
  w.u8(static_cast<std::uint8_t>(m.action));
}
void writePayload(Writer& w, const StopCommand& m) {
  w.u32(m.seq);
}
void writePayload(Writer& w, const HelloAck& m) {
  w.u8(m.protocol_version);
  w.u8(m.capabilities);
  w.u8(m.range_sensors);
  w.u16(m.command_timeout_ms);
  w.u16(m.state_period_ms);
  w.bytes(m.firmware.data(), m.firmware.size());
  w.u32(m.nonce);
  w.u32(m.robot_id);
}
void writePayload(Writer& w, const RobotState& m) {
  w.u32(m.time_us);
  w.u32(m.last_command_seq);
  w.i32(m.left_ticks);
  w.i32(m.right_ticks);
  w.f32(m.theta1);
  w.f32(m.theta2);
  w.u16(m.faults);
  w.u8(static_cast<std::uint8_t>(m.gripper));
  const std::size_t count = std::min<std::size_t>(m.range_count, kMaxRangeSensors);
  w.u8(std::uint8_t(count));
  for (std::size_t i = 0; i < count; ++i) w.f32(m.ranges[i]);
}
void writePayload(Writer& w, const ErrorMessage& m) {
  w.u8(static_cast<std::uint8_t>(m.code));
  w.bytes(m.text_data.data(), std::min<std::size_t>(m.text_size, kMaxErrorText));
}

// Reads the payload of `type`, whose length vg_frame_check has found to fit the layout.
void readPayload(MessageType type, Reader r, std::size_t len, Message& out) {
  switch (type) {
    case MessageType::Hello: {
      Hello m;
      m.command_timeout_ms = r.u16();
      m.state_period_ms = r.u16();
      m.nonce = r.u32();
      out = m;
      return;
    }
    case MessageType::Heartbeat:
      out = Heartbeat{};
      return;
    case MessageType::Velocity: {
      VelocityCommand m;
      m.seq = r.u32();
      m.v = r.f32();
      m.w = r.f32();
      m.dtheta1 = r.f32();
      m.dtheta2 = r.f32();
      out = m;
      return;
    }
    case MessageType::Gripper: {
      GripperCommand m;
      m.seq = r.u32();
      m.action = static_cast<GripperAction>(r.u8());  // any byte: the robot judges it
      out = m;
      return;
    }
    case MessageType::Stop: {
      out = StopCommand{r.u32()};
      return;
    }
    case MessageType::HelloAck: {
      HelloAck m;
      m.protocol_version = r.u8();
      m.capabilities = r.u8();
      m.range_sensors = r.u8();
      m.command_timeout_ms = r.u16();
      m.state_period_ms = r.u16();
      for (auto& c : m.firmware) c = static_cast<char>(r.u8());
      m.nonce = r.u32();
      m.robot_id = r.u32();
      out = m;
      return;
    }
    case MessageType::State: {
      RobotState m;
      m.time_us = r.u32();
      m.last_command_seq = r.u32();
      m.left_ticks = r.i32();
      m.right_ticks = r.i32();
      m.theta1 = r.f32();
      m.theta2 = r.f32();
      m.faults = r.u16();
      m.gripper = static_cast<GripperState>(r.u8());  // any byte: a newer robot's state
      m.range_count = r.u8();
      for (std::size_t i = 0; i < m.range_count; ++i) m.ranges[i] = r.f32();
      out = m;
      return;
    }
    case MessageType::Error: {
      ErrorMessage m;
      m.code = static_cast<ErrorCode>(r.u8());  // any code: a newer peer's
      m.text_size = std::uint8_t(len - 1);
      for (std::size_t i = 0; i < m.text_size; ++i) m.text_data[i] = static_cast<char>(r.u8());
      out = m;
      return;
    }
  }
}

// A raw frame that passed vg_frame_check, read into out.
void readFrame(std::span<const std::uint8_t> raw, Frame& out) {
  readPayload(static_cast<MessageType>(raw[1]), Reader{raw.data() + kHeaderSize},
              raw.size() - kHeaderSize - kCrcSize, out.message);
  out.version = raw[0];
  out.seq = vg_get_u16(raw.data() + 2);
}

std::string fmt(const char* f, auto... args) {
  char buf[160];
  const int n = std::snprintf(buf, sizeof buf, f, args...);
  return std::string(buf, std::size_t(std::clamp(n, 0, int(sizeof buf) - 1)));
}

std::string printable(std::string_view s) {
  std::string out;
  for (char c : s) out += (c >= 0x20 && c < 0x7f) ? c : '?';
  return out;
}

std::string gripperName(GripperState g) {
  switch (g) {
    case GripperState::Open:
      return "open";
    case GripperState::Closed:
      return "closed";
    case GripperState::Moving:
      return "moving";
    case GripperState::Holding:
      return "holding";
    case GripperState::Unknown:
      return "unknown";
  }
  return fmt("unknown(%u)", unsigned(g));  // a value this version does not know
}

std::string actionName(GripperAction a) {
  switch (a) {
    case GripperAction::Open:
      return "open";
    case GripperAction::Close:
      return "close";
  }
  return fmt("action=%u", unsigned(a));
}

}  // namespace

std::string_view HelloAck::firmwareName() const {
  const auto end = std::find(firmware.begin(), firmware.end(), '\0');
  return {firmware.data(), std::size_t(end - firmware.begin())};
}

void HelloAck::setFirmwareName(std::string_view name) {
  firmware.fill('\0');
  std::copy_n(name.begin(), std::min(name.size(), firmware.size()), firmware.begin());
}

bool RobotState::operator==(const RobotState& o) const {
  return time_us == o.time_us && last_command_seq == o.last_command_seq &&
         left_ticks == o.left_ticks && right_ticks == o.right_ticks && theta1 == o.theta1 &&
         theta2 == o.theta2 && faults == o.faults && gripper == o.gripper &&
         range_count == o.range_count && range_count <= kMaxRangeSensors &&
         std::equal(ranges.begin(), ranges.begin() + range_count, o.ranges.begin());
}

void ErrorMessage::setText(std::string_view t) {
  text_size = std::uint8_t(std::min(t.size(), kMaxErrorText));
  text_data.fill('\0');
  std::copy_n(t.begin(), text_size, text_data.begin());
}

MessageType typeOf(const Message& m) {
  static constexpr MessageType kTypes[] = {
      MessageType::Hello, MessageType::Heartbeat, MessageType::Velocity, MessageType::Gripper,
      MessageType::Stop,  MessageType::HelloAck,  MessageType::State,    MessageType::Error};
  static_assert(std::size(kTypes) == std::variant_size_v<Message>);
  return kTypes[m.index()];
}

const char* typeName(MessageType t) {
  switch (t) {
    case MessageType::Hello:
      return "HELLO";
    case MessageType::Heartbeat:
      return "HEARTBEAT";
    case MessageType::Velocity:
      return "VEL";
    case MessageType::Gripper:
      return "GRIPPER";
    case MessageType::Stop:
      return "STOP";
    case MessageType::HelloAck:
      return "HELLO_ACK";
    case MessageType::State:
      return "STATE";
    case MessageType::Error:
      return "ERROR";
  }
  return "UNKNOWN";
}

std::uint32_t crc32c(std::span<const std::uint8_t> data, std::uint32_t crc) {
  return vg_crc32c(crc, data.data(), data.size());
}

std::size_t cobsEncode(std::span<const std::uint8_t> in, std::span<std::uint8_t> out) {
  return vg_cobs_encode(in.data(), in.size(), out.data());
}

std::ptrdiff_t cobsDecode(std::span<const std::uint8_t> in, std::span<std::uint8_t> out) {
  const std::size_t n = vg_cobs_decode(in.data(), in.size(), out.data(), out.size());
  return n == VG_COBS_ERROR ? -1 : std::ptrdiff_t(n);
}

std::size_t encodeRaw(const Message& m, std::uint16_t seq,
                      std::span<std::uint8_t, kMaxRawFrame> out) {
  Writer w{out.data() + kHeaderSize};
  std::visit([&w](const auto& msg) { writePayload(w, msg); }, m);
  return vg_frame_seal(out.data(), static_cast<std::uint8_t>(typeOf(m)), seq, w.n);
}

std::size_t encodeFrame(const Message& m, std::uint16_t seq,
                        std::span<std::uint8_t, kMaxWireFrame> out) {
  std::array<std::uint8_t, kMaxRawFrame> raw;
  const std::size_t raw_size = encodeRaw(m, seq, raw);
  const std::size_t n = cobsEncode({raw.data(), raw_size}, out);
  out[n] = 0;
  return n + 1;
}

std::vector<std::uint8_t> encodeFrame(const Message& m, std::uint16_t seq) {
  std::array<std::uint8_t, kMaxWireFrame> buf;
  const std::size_t n = encodeFrame(m, seq, std::span<std::uint8_t, kMaxWireFrame>(buf));
  return {buf.begin(), buf.begin() + std::ptrdiff_t(n)};
}

DecodeStatus decodeRaw(std::span<const std::uint8_t> raw, Frame& out) {
  switch (vg_frame_check(raw.data(), raw.size())) {
    case VG_FRAME_OK:
      break;
    case VG_FRAME_CRC_ERROR:
      return DecodeStatus::CrcError;
    case VG_FRAME_BAD_VERSION:
      out.version = raw[0];
      out.seq = vg_get_u16(raw.data() + 2);
      return DecodeStatus::BadVersion;
    case VG_FRAME_UNKNOWN_TYPE:
      return DecodeStatus::UnknownType;
    default:
      return DecodeStatus::Malformed;
  }
  readFrame(raw, out);
  return DecodeStatus::Ok;
}

bool Decoder::finish(vg_frame_status status) {
  switch (status) {
    case VG_FRAME_OK:
      readFrame({decoder_.buf, decoder_.raw_size}, frame_);
      ++stats_.frames;
      return true;
    case VG_FRAME_CRC_ERROR:
      ++stats_.crc_errors;
      break;
    case VG_FRAME_OVERSIZE:
      ++stats_.oversize;
      break;
    case VG_FRAME_BAD_VERSION:
      ++stats_.bad_version;
      break;
    case VG_FRAME_UNKNOWN_TYPE:
      ++stats_.unknown_type;
      break;
    default:
      ++stats_.malformed;
      break;
  }
  ++stats_.resyncs;
  stats_.bytes_skipped += decoder_.frame_size;
  return false;
}

std::string describe(const Frame& f) {
  const std::string head = fmt("%s #%u", typeName(typeOf(f.message)), unsigned(f.seq));
  struct Visitor {
    std::string operator()(const Hello& m) const {
      return fmt(" timeout=%ums period=%ums nonce=0x%08x", unsigned(m.command_timeout_ms),
                 unsigned(m.state_period_ms), unsigned(m.nonce));
    }
    std::string operator()(const Heartbeat&) const { return {}; }
    std::string operator()(const VelocityCommand& m) const {
      return fmt(" seq=%u v=%.3f w=%.3f dth1=%.3f dth2=%.3f", unsigned(m.seq), double(m.v),
                 double(m.w), double(m.dtheta1), double(m.dtheta2));
    }
    std::string operator()(const GripperCommand& m) const {
      return fmt(" seq=%u %s", unsigned(m.seq), actionName(m.action).c_str());
    }
    std::string operator()(const StopCommand& m) const { return fmt(" seq=%u", unsigned(m.seq)); }
    std::string operator()(const HelloAck& m) const {
      return fmt(" v%u caps=0x%02x ranges=%u timeout=%ums period=%ums fw=\"%s\" nonce=0x%08x id=%u",
                 unsigned(m.protocol_version), unsigned(m.capabilities), unsigned(m.range_sensors),
                 unsigned(m.command_timeout_ms), unsigned(m.state_period_ms),
                 printable(m.firmwareName()).c_str(), unsigned(m.nonce), unsigned(m.robot_id));
    }
    std::string operator()(const RobotState& m) const {
      std::string s = fmt(" t=%uus cmd=%u ticks=%d/%d th1=%.4f th2=%.4f grip=%s faults=0x%04x",
                          unsigned(m.time_us), unsigned(m.last_command_seq), int(m.left_ticks),
                          int(m.right_ticks), double(m.theta1), double(m.theta2),
                          gripperName(m.gripper).c_str(), unsigned(m.faults));
      if (m.range_count > 0) s += " ranges=";
      for (std::size_t i = 0; i < m.range_count && i < kMaxRangeSensors; ++i) {
        s += fmt(i ? ",%.3f" : "%.3f", double(m.ranges[i]));
      }
      return s;
    }
    std::string operator()(const ErrorMessage& m) const {
      return fmt(" code=%u \"%s\"", unsigned(m.code), printable(m.text()).c_str());
    }
  };
  return head + std::visit(Visitor{}, f.message);
}

}  // namespace visgrasp::robot
