// visgrasp robot protocol v2: codec (see protocol.h and docs/protocol.md).
#include "robot/protocol.h"

#include <algorithm>
#include <bit>
#include <cmath>
#include <cstdio>
#include <cstring>

namespace visgrasp::robot {

namespace {

constexpr std::array<std::uint32_t, 256> makeCrcTable() {
  std::array<std::uint32_t, 256> t{};
  for (std::uint32_t i = 0; i < 256; ++i) {
    std::uint32_t c = i;
    for (int k = 0; k < 8; ++k) c = (c & 1u) ? (c >> 1) ^ 0x82F63B78u : c >> 1;
    t[i] = c;
  }
  return t;
}
constexpr auto kCrcTable = makeCrcTable();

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

// Payload sizes (docs/protocol.md section 4).
constexpr std::size_t kHelloSize = 8;
constexpr std::size_t kHelloAckSize = 15 + kFirmwareNameSize;  // 31
constexpr std::size_t kStateFixed = 28;  // RobotState payload without the ranges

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

// Decodes the payload of `type`; false when its length does not fit the layout.
bool readPayload(MessageType type, Reader r, std::size_t len, Message& out) {
  switch (type) {
    case MessageType::Hello: {
      if (len != kHelloSize) return false;
      Hello m;
      m.command_timeout_ms = r.u16();
      m.state_period_ms = r.u16();
      m.nonce = r.u32();
      out = m;
      return true;
    }
    case MessageType::Heartbeat:
      if (len != 0) return false;
      out = Heartbeat{};
      return true;
    case MessageType::Velocity: {
      if (len != 20) return false;
      VelocityCommand m;
      m.seq = r.u32();
      m.v = r.f32();
      m.w = r.f32();
      m.dtheta1 = r.f32();
      m.dtheta2 = r.f32();
      out = m;
      return true;
    }
    case MessageType::Gripper: {
      if (len != 5) return false;
      GripperCommand m;
      m.seq = r.u32();
      m.action = static_cast<GripperAction>(r.u8());  // any byte: the robot judges it
      out = m;
      return true;
    }
    case MessageType::Stop: {
      if (len != 4) return false;
      out = StopCommand{r.u32()};
      return true;
    }
    case MessageType::HelloAck: {
      if (len != kHelloAckSize) return false;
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
      return true;
    }
    case MessageType::State: {
      if (len < kStateFixed) return false;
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
      if (m.range_count > kMaxRangeSensors || len != kStateFixed + 4u * m.range_count) return false;
      for (std::size_t i = 0; i < m.range_count; ++i) m.ranges[i] = r.f32();
      out = m;
      return true;
    }
    case MessageType::Error: {
      if (len < 1 || len > 1 + kMaxErrorText) return false;
      ErrorMessage m;
      m.code = static_cast<ErrorCode>(r.u8());  // any code: a newer peer's
      m.text_size = std::uint8_t(len - 1);
      for (std::size_t i = 0; i < m.text_size; ++i) m.text_data[i] = static_cast<char>(r.u8());
      out = m;
      return true;
    }
  }
  return false;
}

bool knownType(std::uint8_t t) {
  switch (static_cast<MessageType>(t)) {
    case MessageType::Hello:
    case MessageType::Heartbeat:
    case MessageType::Velocity:
    case MessageType::Gripper:
    case MessageType::Stop:
    case MessageType::HelloAck:
    case MessageType::State:
    case MessageType::Error:
      return true;
  }
  return false;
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
  crc = ~crc;
  for (std::uint8_t b : data) crc = kCrcTable[(crc ^ b) & 0xFFu] ^ (crc >> 8);
  return ~crc;
}

std::size_t cobsEncode(std::span<const std::uint8_t> in, std::span<std::uint8_t> out) {
  std::size_t code_at = 0, n = 1;
  std::uint8_t code = 1;
  for (std::size_t i = 0; i < in.size(); ++i) {
    if (in[i] == 0) {
      out[code_at] = code;
      code_at = n++;
      code = 1;
      continue;
    }
    out[n++] = in[i];
    if (++code == 0xFF) {
      out[code_at] = code;
      if (i + 1 == in.size()) return n;  // a full block at the end needs no closing code
      code_at = n++;
      code = 1;
    }
  }
  out[code_at] = code;
  return n;
}

std::ptrdiff_t cobsDecode(std::span<const std::uint8_t> in, std::span<std::uint8_t> out) {
  std::size_t i = 0, n = 0;
  while (i < in.size()) {
    const std::uint8_t code = in[i++];
    if (code == 0) return -1;
    const std::size_t run = code - 1u;
    if (i + run > in.size() || n + run > out.size()) return -1;
    for (std::size_t k = 0; k < run; ++k) {
      if (in[i + k] == 0) return -1;
      out[n++] = in[i + k];
    }
    i += run;
    // A code below 0xFF stands for a zero after its run, except at the very end.
    if (code != 0xFF && i < in.size()) {
      if (n >= out.size()) return -1;
      out[n++] = 0;
    }
  }
  return std::ptrdiff_t(n);
}

std::size_t encodeRaw(const Message& m, std::uint16_t seq,
                      std::span<std::uint8_t, kMaxRawFrame> out) {
  Writer w{out.data()};
  w.u8(kProtocolVersion);
  w.u8(static_cast<std::uint8_t>(typeOf(m)));
  w.u16(seq);
  std::visit([&w](const auto& msg) { writePayload(w, msg); }, m);
  w.u32(crc32c({out.data(), w.n}));
  return w.n;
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
  if (raw.size() < kHeaderSize + kCrcSize || raw.size() > kMaxRawFrame) {
    return DecodeStatus::Malformed;
  }
  const std::size_t body = raw.size() - kCrcSize;
  Reader crc_reader{raw.data() + body};
  if (crc_reader.u32() != crc32c(raw.first(body))) return DecodeStatus::CrcError;
  Reader r{raw.data()};
  const std::uint8_t version = r.u8();
  const std::uint8_t type = r.u8();
  const std::uint16_t seq = r.u16();
  if (version != kProtocolVersion) {
    out.version = version;
    out.seq = seq;
    return DecodeStatus::BadVersion;
  }
  if (!knownType(type)) return DecodeStatus::UnknownType;
  if (!readPayload(static_cast<MessageType>(type), Reader{raw.data() + kHeaderSize},
                   body - kHeaderSize, out.message)) {
    return DecodeStatus::Malformed;
  }
  out.version = version;
  out.seq = seq;
  return DecodeStatus::Ok;
}

bool Decoder::finish() {
  DecodeStatus status = DecodeStatus::Malformed;
  foreign_version_ = 0;
  if (overflow_) {
    ++stats_.oversize;
  } else {
    const std::ptrdiff_t n = cobsDecode({buf_.data(), len_}, raw_);
    if (n >= 0) status = decodeRaw({raw_.data(), std::size_t(n)}, frame_);
    switch (status) {
      case DecodeStatus::Ok:
        ++stats_.frames;
        return true;
      case DecodeStatus::CrcError:
        ++stats_.crc_errors;
        break;
      case DecodeStatus::Malformed:
        ++stats_.malformed;
        break;
      case DecodeStatus::BadVersion:
        ++stats_.bad_version;
        foreign_version_ = frame_.version;
        break;
      case DecodeStatus::UnknownType:
        ++stats_.unknown_type;
        break;
    }
  }
  ++stats_.resyncs;
  stats_.bytes_skipped += len_;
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
