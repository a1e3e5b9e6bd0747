/* visgrasp robot protocol v2: framing (see vg_proto.h and docs/protocol.md section 2). */
#include "vg_proto.h"

/* CRC-32C four bits at a time: a 16-entry table (64 bytes of flash), two look-ups per byte. */
static const VG_FLASH uint32_t crc_nibble[16] = {
    0x00000000u, 0x105EC76Fu, 0x20BD8EDEu, 0x30E349B1u, 0x417B1DBCu, 0x5125DAD3u,
    0x61C69362u, 0x7198540Du, 0x82F63B78u, 0x92A8FC17u, 0xA24BB5A6u, 0xB21572C9u,
    0xC38D26C4u, 0xD3D3E1ABu, 0xE330A81Au, 0xF36E6F75u};

uint32_t vg_crc32c(uint32_t crc, const uint8_t* data, size_t n) {
  uint32_t c = ~crc;
  while (n--) {
    c ^= *data++;
    c = (c >> 4) ^ crc_nibble[c & 15u];
    c = (c >> 4) ^ crc_nibble[c & 15u];
  }
  return ~c;
}

size_t vg_cobs_encode(const uint8_t* in, size_t n, uint8_t* out) {
  size_t code_at = 0, o = 1, i;
  uint8_t code = 1;
  for (i = 0; i < n; ++i) {
    if (in[i] == 0) {
      out[code_at] = code;
      code_at = o++;
      code = 1;
      continue;
    }
    out[o++] = in[i];
    if (++code == 0xFF) {
      out[code_at] = code;
      if (i + 1 == n) return o; /* a full block at the end needs no closing code */
      code_at = o++;
      code = 1;
    }
  }
  out[code_at] = code;
  return o;
}

size_t vg_cobs_decode(const uint8_t* in, size_t n, uint8_t* out, size_t cap) {
  size_t i = 0, o = 0, k;
  while (i < n) {
    const uint8_t code = in[i++];
    const size_t run = (size_t)code - 1u;
    if (code == 0 || run > n - i || run > cap - o) return VG_COBS_ERROR;
    for (k = 0; k < run; ++k) {
      const uint8_t b = in[i + k];
      if (b == 0) return VG_COBS_ERROR;
      out[o++] = b;
    }
    i += run;
    /* A code below 0xFF stands for a zero after its run, except at the very end. */
    if (code != 0xFF && i < n) {
      if (o >= cap) return VG_COBS_ERROR;
      out[o++] = 0;
    }
  }
  return o;
}

static int payload_fits(uint8_t type, const uint8_t* payload, size_t len) {
  switch (type) {
    case VG_MSG_HELLO:
      return len == VG_HELLO_SIZE;
    case VG_MSG_HEARTBEAT:
      return len == 0;
    case VG_MSG_VELOCITY:
      return len == VG_VELOCITY_SIZE;
    case VG_MSG_GRIPPER:
      return len == VG_GRIPPER_SIZE;
    case VG_MSG_STOP:
      return len == VG_STOP_SIZE;
    case VG_MSG_HELLO_ACK:
      return len == VG_HELLO_ACK_SIZE;
    case VG_MSG_STATE:
      return len >= VG_STATE_FIXED_SIZE && payload[27] <= VG_MAX_RANGE_SENSORS &&
             len == VG_STATE_FIXED_SIZE + 4u * payload[27];
    case VG_MSG_ERROR:
      return len >= 1 && len <= 1 + VG_MAX_ERROR_TEXT;
    default:
      return -1; /* not a type of this version */
  }
}

vg_frame_status vg_frame_check(const uint8_t* raw, size_t n) {
  size_t body;
  int fits;
  if (n < VG_HEADER_SIZE + VG_CRC_SIZE || n > VG_MAX_RAW_FRAME) return VG_FRAME_MALFORMED;
  body = n - VG_CRC_SIZE;
  if (vg_get_u32(raw + body) != vg_crc32c(0, raw, body)) return VG_FRAME_CRC_ERROR;
  if (raw[0] != VG_PROTOCOL_VERSION) return VG_FRAME_BAD_VERSION;
  fits = payload_fits(raw[1], raw + VG_HEADER_SIZE, body - VG_HEADER_SIZE);
  if (fits < 0) return VG_FRAME_UNKNOWN_TYPE;
  return fits ? VG_FRAME_OK : VG_FRAME_MALFORMED;
}

size_t vg_frame_seal(uint8_t raw[VG_MAX_RAW_FRAME], uint8_t type, uint16_t seq,
                     size_t payload_size) {
  const size_t body = VG_HEADER_SIZE + payload_size;
  raw[0] = VG_PROTOCOL_VERSION;
  raw[1] = type;
  vg_put_u16(raw + 2, seq);
  vg_put_u32(raw + body, vg_crc32c(0, raw, body));
  return body + VG_CRC_SIZE;
}

size_t vg_frame_encode(uint8_t raw[VG_MAX_RAW_FRAME], uint8_t type, uint16_t seq,
                       size_t payload_size, uint8_t wire[VG_MAX_WIRE_FRAME]) {
  const size_t n = vg_cobs_encode(raw, vg_frame_seal(raw, type, seq, payload_size), wire);
  wire[n] = 0;
  return n + 1;
}

void vg_decoder_reset(vg_decoder* d) {
  d->len = 0;
  d->overflow = 0;
}

vg_frame_status vg_decoder_push(vg_decoder* d, uint8_t byte) {
  vg_frame_status status = VG_FRAME_MALFORMED;
  if (byte != 0) {
    if (d->len < sizeof d->buf)
      d->buf[d->len] = byte;
    else
      d->overflow = 1;
    if (d->len < UINT32_MAX) ++d->len;
    return VG_FRAME_NONE;
  }
  if (d->len == 0) return VG_FRAME_NONE; /* an empty frame: a flush */
  if (d->overflow) {
    status = VG_FRAME_OVERSIZE;
  } else {
    const size_t n = vg_cobs_decode(d->buf, d->len, d->buf, sizeof d->buf);
    if (n != VG_COBS_ERROR) {
      d->raw_size = (uint8_t)n;
      status = vg_frame_check(d->buf, n);
    }
  }
  d->frame_size = d->len;
  vg_decoder_reset(d);
  return status;
}
