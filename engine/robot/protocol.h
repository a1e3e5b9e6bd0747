#pragma once
// visgrasp robot protocol v2 (docs/protocol.md), the host's side: message layouts as C++ types,
// an encoder and a streaming decoder. The framing (CRC-32C, COBS, the frame check, the byte-wise
// decoder) is the robot firmware's own C code (firmware/src/vg_proto.h): one implementation for
// both ends. Plain C++20, no Qt, no allocation on the decode path, bounded buffers.
#include <array>
#include <cstddef>
#include <cstdint>
#include <span>
#include <string>
#include <string_view>
#include <variant>
#include <vector>

#include "vg_proto.h"

namespace visgrasp::robot {

inline constexpr std::uint8_t kProtocolVersion = 2;
inline constexpr std::size_t kHeaderSize = 4;   // version u8, type u8, seq u16
inline constexpr std::size_t kCrcSize = 4;      // CRC-32C, little-endian
inline constexpr std::size_t kMaxPayload = 72;  // bound on any payload (frozen framing)
inline constexpr std::size_t kMaxRawFrame = kHeaderSize + kMaxPayload + kCrcSize;  // 80
// COBS adds one byte per started 254-byte block; frames are shorter than one block.
inline constexpr std::size_t kMaxEncodedFrame = kMaxRawFrame + 1;   // without the delimiter
inline constexpr std::size_t kMaxWireFrame = kMaxEncodedFrame + 1;  // with the 0x00 delimiter
inline constexpr std::size_t kMaxRangeSensors = 8;
inline constexpr std::size_t kMaxErrorText = 64;
inline constexpr std::size_t kFirmwareNameSize = 16;

// Message type codes (byte 1 of every frame). Host -> robot below 0x80, robot -> host above.
enum class MessageType : std::uint8_t {
  Hello = 0x01,
  Heartbeat = 0x02,
  Velocity = 0x03,
  Gripper = 0x04,
  Stop = 0x05,
  HelloAck = 0x81,
  State = 0x82,
  Error = 0x83,
};

// Capability bits of HelloAck::capabilities.
enum Capability : std::uint8_t { kCapArm = 1u << 0, kCapGripper = 1u << 1 };

// Fault bits of RobotState::faults.
enum Fault : std::uint16_t {
  kFaultCommandTimeout = 1u << 0,  // the robot's watchdog stopped the motors (no command in time)
  kFaultEstop = 1u << 1,           // emergency stop pressed
  kFaultMotor = 1u << 2,           // motor driver fault / overcurrent
  kFaultJointLimit = 1u << 3,      // a joint reached a limit and was stopped
  kFaultEncoder = 1u << 4,         // encoder reading implausible
  kFaultGripper = 1u << 5,         // gripper did not reach its position
  kFaultLowBattery = 1u << 6,
  kFaultInvalidCommand = 1u << 7,  // the last command was rejected (non-finite or out of range)
};

// Holding: closed on an object (the jaws stopped before closing fully). A decoded State keeps any
// other byte as it came (a newer robot's state); receivers treat it as Unknown.
enum class GripperState : std::uint8_t {
  Open = 0,
  Closed = 1,
  Moving = 2,
  Unknown = 3,
  Holding = 4
};
// A decoded Gripper command keeps any other byte as it came; the robot rejects it
// (Error(InvalidCommand)).
enum class GripperAction : std::uint8_t { Open = 0, Close = 1 };

// A decoded Error keeps a code outside 1..7 as it came (a newer peer's); show it as a number.
enum class ErrorCode : std::uint8_t {
  BadFrame = 1,            // a frame failed its CRC or length check
  UnsupportedVersion = 2,  // header version byte not supported
  UnknownType = 3,
  InvalidCommand = 4,  // non-finite or out-of-range value: the robot stopped
  NotReady = 5,        // command before a successful Hello: send Hello first
  CommandTimeout = 6,  // the robot-side watchdog stopped the motors
  HardwareFault = 7,
};

// Host -> robot: opens a session. 0 asks for the robot's default.
struct Hello {
  std::uint16_t command_timeout_ms = 0;
  std::uint16_t state_period_ms = 0;
  std::uint32_t nonce = 0;  // the host link's session nonce (random, non-zero), echoed in HelloAck
  bool operator==(const Hello&) const = default;
};
// Host -> robot: keeps the session alive while no command is due (feeds the robot watchdog).
struct Heartbeat {
  bool operator==(const Heartbeat&) const = default;
};
// Host -> robot: u = [v_B, w_B, dtheta1, dtheta2] (m/s, rad/s, rad/s, rad/s).
struct VelocityCommand {
  std::uint32_t seq = 0;
  float v = 0, w = 0, dtheta1 = 0, dtheta2 = 0;
  bool operator==(const VelocityCommand&) const = default;
};
struct GripperCommand {
  std::uint32_t seq = 0;
  GripperAction action = GripperAction::Open;
  bool operator==(const GripperCommand&) const = default;
};
// Host -> robot: all motors to zero velocity now.
struct StopCommand {
  std::uint32_t seq = 0;
  bool operator==(const StopCommand&) const = default;
};
// Robot -> host: answer to Hello, with the values in effect.
struct HelloAck {
  std::uint8_t protocol_version = kProtocolVersion;
  std::uint8_t capabilities = 0;  // Capability bits
  std::uint8_t range_sensors = 0;
  std::uint16_t command_timeout_ms = 250;
  std::uint16_t state_period_ms = 20;
  std::array<char, kFirmwareNameSize> firmware{};  // ASCII, NUL-padded
  std::uint32_t nonce = 0;                         // the nonce of the Hello this answers
  std::uint32_t robot_id = 0;  // the robot's serial number (0: none); with firmware, its identity
  std::string_view firmwareName() const;
  void setFirmwareName(std::string_view name);
  bool operator==(const HelloAck&) const = default;
};
// Robot -> host: measured state, sent every state period while a session is open.
struct RobotState {
  std::uint32_t time_us = 0;           // robot clock, wraps after 2^32 us (71.6 min)
  std::uint32_t last_command_seq = 0;  // seq of the last command applied (velocity/gripper/stop)
  std::int32_t left_ticks = 0, right_ticks = 0;  // cumulative wheel encoder counts, + = forward
  float theta1 = 0, theta2 = 0;                  // rad
  std::uint16_t faults = 0;                      // Fault bits
  GripperState gripper = GripperState::Unknown;
  std::uint8_t range_count = 0;                  // <= kMaxRangeSensors
  std::array<float, kMaxRangeSensors> ranges{};  // m, 0 = no echo; [range_count, 8) unused
  bool operator==(const RobotState& o) const;    // compares the used ranges only
};
struct ErrorMessage {
  ErrorCode code = ErrorCode::BadFrame;
  std::uint8_t text_size = 0;
  std::array<char, kMaxErrorText> text_data{};  // UTF-8, not NUL-terminated on the wire
  std::string_view text() const { return {text_data.data(), text_size}; }
  void setText(std::string_view t);  // truncated to kMaxErrorText bytes
  bool operator==(const ErrorMessage&) const = default;
};

using Message = std::variant<Hello, Heartbeat, VelocityCommand, GripperCommand, StopCommand,
                             HelloAck, RobotState, ErrorMessage>;

// One decoded frame: header fields and the message.
struct Frame {
  std::uint8_t version = kProtocolVersion;
  std::uint16_t seq = 0;  // per-sender frame counter, +1 per frame, wraps
  Message message;
};

MessageType typeOf(const Message& m);
const char* typeName(MessageType t);

// CRC-32C (Castagnoli, reflected poly 0x82F63B78, init and xorout 0xFFFFFFFF).
// crc32c("123456789") == 0xE3069283.
std::uint32_t crc32c(std::span<const std::uint8_t> data, std::uint32_t crc = 0);

// COBS (Cheshire & Baker 1999). Encoded output holds no 0x00; out needs in.size()+in.size()/254+1
// bytes. Returns the bytes written.
std::size_t cobsEncode(std::span<const std::uint8_t> in, std::span<std::uint8_t> out);
// Returns the decoded size, or -1 on a malformed input (a 0x00, a code running past the end, or
// output too small). out needs in.size() bytes.
std::ptrdiff_t cobsDecode(std::span<const std::uint8_t> in, std::span<std::uint8_t> out);

// Serialises header + payload + CRC (no COBS). Returns the raw size (<= kMaxRawFrame).
std::size_t encodeRaw(const Message& m, std::uint16_t seq,
                      std::span<std::uint8_t, kMaxRawFrame> out);
// Full wire frame: COBS(raw) followed by the 0x00 delimiter. Returns bytes written.
std::size_t encodeFrame(const Message& m, std::uint16_t seq,
                        std::span<std::uint8_t, kMaxWireFrame> out);
std::vector<std::uint8_t> encodeFrame(const Message& m, std::uint16_t seq);

// Decoder counters. Every discarded frame counts once in exactly one error class; `resyncs` is
// their sum (the times the decoder threw data away and restarted at the next delimiter).
struct DecoderStats {
  std::uint64_t bytes = 0;         // bytes fed
  std::uint64_t frames = 0;        // valid frames emitted
  std::uint64_t crc_errors = 0;    // CRC mismatch
  std::uint64_t malformed = 0;     // bad COBS, shorter than header+CRC, wrong payload length
  std::uint64_t oversize = 0;      // more than kMaxEncodedFrame bytes without a delimiter
  std::uint64_t bad_version = 0;   // CRC fine, version byte not kProtocolVersion
  std::uint64_t unknown_type = 0;  // CRC fine, type not known to this version (ignored)
  std::uint64_t resyncs = 0;
  std::uint64_t bytes_skipped = 0;  // bytes of discarded frames (delimiters excluded)
  std::uint64_t errors() const {
    return crc_errors + malformed + oversize + bad_version + unknown_type;
  }
};

enum class DecodeStatus { Ok, CrcError, Malformed, BadVersion, UnknownType };

// Parses one raw (COBS-decoded) frame.
DecodeStatus decodeRaw(std::span<const std::uint8_t> raw, Frame& out);

// Streaming decoder: feed it any chunks of bytes; it calls on_frame(const Frame&) for each valid
// frame. A frame ends at 0x00; consecutive delimiters (empty frames) are ignored, so a sender may
// send 0x00 first to flush a partial frame at the receiver. The bytes go through the firmware
// core's vg_decoder (one 81-byte buffer); this class counts the outcomes and reads the messages.
class Decoder {
 public:
  template <class OnFrame>
  void feed(std::span<const std::uint8_t> chunk, OnFrame&& on_frame) {
    feed(chunk, on_frame, [](std::uint8_t) {});
  }
  // As above; on_foreign(version) is called for each frame with a good CRC and another version
  // byte (dropped and counted as bad_version all the same), so the receiver can say why.
  template <class OnFrame, class OnForeign>
  void feed(std::span<const std::uint8_t> chunk, OnFrame&& on_frame, OnForeign&& on_foreign) {
    stats_.bytes += chunk.size();
    for (std::uint8_t b : chunk) {
      const vg_frame_status status = vg_decoder_push(&decoder_, b);
      if (status == VG_FRAME_NONE) continue;
      if (finish(status))
        on_frame(static_cast<const Frame&>(frame_));
      else if (status == VG_FRAME_BAD_VERSION)
        on_foreign(decoder_.buf[0]);
    }
  }
  // Drops a partial frame without counting it (e.g. after reopening the port).
  void reset() { vg_decoder_reset(&decoder_); }
  const DecoderStats& stats() const { return stats_; }
  void clearStats() { stats_ = {}; }

 private:
  bool finish(vg_frame_status status);  // counts the frame; a good one is read into frame_

  vg_decoder decoder_{};
  Frame frame_;
  DecoderStats stats_;
};

// One line of text for a traffic monitor, e.g. "VEL #12 seq=40 v=0.100 w=-0.020 dth1=0 dth2=0".
std::string describe(const Frame& f);

}  // namespace visgrasp::robot
