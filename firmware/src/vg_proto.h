/* visgrasp robot protocol v2 (docs/protocol.md): constants, CRC-32C, COBS, the frame check, the
 * streaming decoder and the frame encoder. Portable C11: no heap, no OS, no stdio. Shared by the
 * robot's firmware core (vg_robot.h) and the host (engine/robot/protocol.cpp): one framing. */
#ifndef VG_PROTO_H
#define VG_PROTO_H

#include <stddef.h>
#include <stdint.h>

#ifdef __cplusplus
extern "C" {
#endif

/* Constant data in program memory: on AVR a `const` table is copied to RAM unless it lives in
 * the __flash address space (GNU C); elsewhere const data stays in flash anyway. */
#if defined(__AVR__) && !defined(__cplusplus)
#define VG_FLASH __flash
#else
#define VG_FLASH
#endif

#define VG_PROTOCOL_VERSION 2u
#define VG_HEADER_SIZE 4u  /* version u8, type u8, seq u16 */
#define VG_CRC_SIZE 4u     /* CRC-32C, little-endian */
#define VG_MAX_PAYLOAD 72u /* bound on any payload (frozen framing) */
#define VG_MAX_RAW_FRAME (VG_HEADER_SIZE + VG_MAX_PAYLOAD + VG_CRC_SIZE) /* 80 */
#define VG_MAX_ENCODED_FRAME (VG_MAX_RAW_FRAME + 1u)  /* after COBS, without the delimiter */
#define VG_MAX_WIRE_FRAME (VG_MAX_ENCODED_FRAME + 1u) /* with the 0x00 delimiter */
#define VG_MAX_RANGE_SENSORS 8u
#define VG_MAX_ERROR_TEXT 64u
#define VG_FIRMWARE_NAME_SIZE 16u

/* Message types (byte 1 of every frame): host -> robot below 0x80, robot -> host above. */
enum {
  VG_MSG_HELLO = 0x01,
  VG_MSG_HEARTBEAT = 0x02,
  VG_MSG_VELOCITY = 0x03,
  VG_MSG_GRIPPER = 0x04,
  VG_MSG_STOP = 0x05,
  VG_MSG_HELLO_ACK = 0x81,
  VG_MSG_STATE = 0x82,
  VG_MSG_ERROR = 0x83
};

/* Payload sizes (section 4). State: 28 + 4 n; Error: 1 + text. */
enum {
  VG_HELLO_SIZE = 8,
  VG_VELOCITY_SIZE = 20,
  VG_GRIPPER_SIZE = 5,
  VG_STOP_SIZE = 4,
  VG_HELLO_ACK_SIZE = 15 + VG_FIRMWARE_NAME_SIZE,
  VG_STATE_FIXED_SIZE = 28
};

/* HelloAck capability bits. */
enum { VG_CAP_ARM = 1u << 0, VG_CAP_GRIPPER = 1u << 1 };

/* State fault bits. */
enum {
  VG_FAULT_COMMAND_TIMEOUT = 1u << 0,
  VG_FAULT_ESTOP = 1u << 1,
  VG_FAULT_MOTOR = 1u << 2,
  VG_FAULT_JOINT_LIMIT = 1u << 3,
  VG_FAULT_ENCODER = 1u << 4,
  VG_FAULT_GRIPPER = 1u << 5,
  VG_FAULT_LOW_BATTERY = 1u << 6,
  VG_FAULT_INVALID_COMMAND = 1u << 7
};

/* State gripper byte. */
enum {
  VG_GRIPPER_OPEN = 0,
  VG_GRIPPER_CLOSED = 1,
  VG_GRIPPER_MOVING = 2,
  VG_GRIPPER_UNKNOWN = 3,
  VG_GRIPPER_HOLDING = 4
};

/* Error codes. */
enum {
  VG_ERR_BAD_FRAME = 1,
  VG_ERR_UNSUPPORTED_VERSION = 2,
  VG_ERR_UNKNOWN_TYPE = 3,
  VG_ERR_INVALID_COMMAND = 4,
  VG_ERR_NOT_READY = 5,
  VG_ERR_COMMAND_TIMEOUT = 6,
  VG_ERR_HARDWARE_FAULT = 7
};

/* CRC-32C (Castagnoli: reflected polynomial 0x82F63B78, init and final xor 0xFFFFFFFF).
 * crc = 0 starts a CRC; pass a previous result to continue it over more bytes.
 * vg_crc32c(0, "123456789", 9) == 0xE3069283. */
uint32_t vg_crc32c(uint32_t crc, const uint8_t* data, size_t n);

/* COBS (Cheshire and Baker 1999). Encode: out needs n + n / 254 + 1 bytes and receives no 0x00;
 * returns the bytes written. Decode: returns the decoded size, or VG_COBS_ERROR on a malformed
 * input (a 0x00, a code running past the end, or more than cap bytes of output). out may be in
 * (decoding in place: the output never overtakes the input). */
#define VG_COBS_ERROR ((size_t)-1)
size_t vg_cobs_encode(const uint8_t* in, size_t n, uint8_t* out);
size_t vg_cobs_decode(const uint8_t* in, size_t n, uint8_t* out, size_t cap);

/* What became of one frame. */
typedef enum {
  VG_FRAME_OK = 0,
  VG_FRAME_CRC_ERROR, /* CRC mismatch */
  VG_FRAME_MALFORMED, /* bad COBS, shorter than header + CRC, longer than 80, bad payload length */
  VG_FRAME_BAD_VERSION,  /* CRC fine, version byte not 2 (raw[0] says which) */
  VG_FRAME_UNKNOWN_TYPE, /* CRC fine, a type this version does not know (ignored) */
  VG_FRAME_OVERSIZE,     /* more than VG_MAX_ENCODED_FRAME bytes without a delimiter */
  VG_FRAME_NONE          /* decoder only: no frame ended with this byte */
} vg_frame_status;

/* Checks one raw (COBS-decoded) frame: length, CRC, version, type, payload length for the type.
 * VG_FRAME_OK means every field of the payload can be read as section 4 lays it out. */
vg_frame_status vg_frame_check(const uint8_t* raw, size_t n);

/* Completes a raw frame whose payload the caller wrote at raw + VG_HEADER_SIZE: writes the
 * header and the CRC after the payload. Returns the raw size (header + payload + CRC). */
size_t vg_frame_seal(uint8_t raw[VG_MAX_RAW_FRAME], uint8_t type, uint16_t seq,
                     size_t payload_size);
/* vg_frame_seal, then COBS into wire and the 0x00 delimiter. Returns the wire size. */
size_t vg_frame_encode(uint8_t raw[VG_MAX_RAW_FRAME], uint8_t type, uint16_t seq,
                       size_t payload_size, uint8_t wire[VG_MAX_WIRE_FRAME]);

/* Streaming decoder: push every received byte. A frame ends at 0x00; empty frames (0x00 0x00)
 * are ignored, so a sender may send 0x00 first to flush a partial frame here. After a push that
 * returns anything but VG_FRAME_NONE, `frame_size` is the frame's length on the wire (without
 * the delimiter) and, for VG_FRAME_OK (and the version byte of VG_FRAME_BAD_VERSION), buf
 * holds the raw frame, raw_size bytes, until the next push. Memory: one 81-byte buffer. */
typedef struct {
  uint8_t buf[VG_MAX_ENCODED_FRAME];
  uint8_t overflow;
  uint8_t raw_size;
  uint32_t len;        /* bytes of the current frame so far (also past the buffer) */
  uint32_t frame_size; /* of the frame the last push ended */
} vg_decoder;

void vg_decoder_reset(vg_decoder* d); /* drops a partial frame */
vg_frame_status vg_decoder_push(vg_decoder* d, uint8_t byte);

/* Little-endian field access (every multi-byte field is little-endian). */
static inline void vg_put_u16(uint8_t* p, uint16_t v) {
  p[0] = (uint8_t)v;
  p[1] = (uint8_t)(v >> 8);
}
static inline void vg_put_u32(uint8_t* p, uint32_t v) {
  vg_put_u16(p, (uint16_t)v);
  vg_put_u16(p + 2, (uint16_t)(v >> 16));
}
static inline uint16_t vg_get_u16(const uint8_t* p) {
  return (uint16_t)(p[0] | ((uint16_t)p[1] << 8));
}
static inline uint32_t vg_get_u32(const uint8_t* p) {
  return (uint32_t)vg_get_u16(p) | ((uint32_t)vg_get_u16(p + 2) << 16);
}

#ifdef __cplusplus
}
#endif

#endif /* VG_PROTO_H */
