/* The robot's side of visgrasp protocol v2 (see vg_robot.h, docs/protocol.md section 3). */
#include "vg_robot.h"

typedef const VG_FLASH char flash_text[];
static flash_text txt_version = "this robot speaks protocol v2";
static flash_text txt_not_ready = "no session: send Hello first";
static flash_text txt_non_finite = "non-finite velocity: motors stopped";
static flash_text txt_action = "unknown gripper action: motors stopped";
static flash_text txt_timeout = "no command in time: motors stopped";

static uint32_t now_ms(const vg_robot* r) {
  return r->board->millis(r->board->ctx);
}

static float get_f32(const uint8_t* p) {
  union {
    uint32_t u;
    float f;
  } x;
  x.u = vg_get_u32(p);
  return x.f;
}

static void put_f32(uint8_t* p, float f) {
  union {
    uint32_t u;
    float f;
  } x;
  x.f = f;
  vg_put_u32(p, x.u);
}

int vg_velocity_finite(const float u[4]) {
  int i;
  for (i = 0; i < 4; ++i) {
    union {
      uint32_t u;
      float f;
    } x;
    x.f = u[i];
    if ((x.u & 0x7F800000u) == 0x7F800000u) return 0; /* exponent all ones: inf or NaN */
  }
  return 1;
}

void vg_saturate(float u[4], const float limits[4]) {
  float worst = 1.0f;
  int i;
  for (i = 0; i < 4; ++i) {
    if (limits[i] > 0.0f) {
      const float mag = u[i] < 0.0f ? -u[i] : u[i];
      const float ratio = mag / limits[i];
      if (ratio > worst) worst = ratio;
    }
  }
  if (worst > 1.0f) {
    for (i = 0; i < 4; ++i) u[i] /= worst;
  }
}

static void emit(vg_robot* r, vg_event* e) {
  if (r->board->event) r->board->event(r->board->ctx, e);
}

static void send(vg_robot* r, uint8_t type, size_t payload_size) {
  const size_t n = vg_frame_encode(r->tx_raw, type, r->tx_seq++, payload_size, r->tx_wire);
  ++r->counters.frames_sent;
  r->board->uart_write(r->board->ctx, r->tx_wire, n);
}

static void send_error(vg_robot* r, uint8_t code, const VG_FLASH char* text) {
  uint8_t* p = r->tx_raw + VG_HEADER_SIZE;
  size_t n = 0;
  p[0] = code;
  while (text[n] != 0 && n < VG_MAX_ERROR_TEXT) {
    p[1 + n] = (uint8_t)text[n];
    ++n;
  }
  send(r, VG_MSG_ERROR, 1 + n);
}

/* The motors get u, or zero while the E-stop is pressed. */
static void drive(vg_robot* r) {
  const vg_board* b = r->board;
  const float* u = r->u;
  float left = 0, right = 0, d1 = 0, d2 = 0;
  if (!r->estop) {
    const float turn = 0.5f * r->cfg->wheel_base * u[1];
    left = (u[0] + turn) / r->cfg->wheel_radius;
    right = (u[0] - turn) / r->cfg->wheel_radius;
    d1 = u[2];
    d2 = u[3];
  }
  b->set_wheels(b->ctx, left, right);
  b->set_joints(b->ctx, d1, d2);
}

/* Motors to zero; tells the board why when `always` or the robot was moving. */
static void stop_motors(vg_robot* r, uint8_t reason, int always) {
  const int was_moving = r->moving;
  int i;
  for (i = 0; i < 4; ++i) r->u[i] = 0.0f;
  r->moving = 0;
  drive(r);
  if (always || was_moving) {
    vg_event e = {0};
    e.kind = VG_EVENT_STOP;
    e.reason = reason;
    e.seq = r->last_command_seq;
    emit(r, &e);
  }
}

static void arm_watchdog(vg_robot* r) {
  r->command_ms = now_ms(r);
  r->watchdog_armed = 1;
}

/* Stop, INVALID_COMMAND, Error(InvalidCommand). */
static void reject(vg_robot* r, const VG_FLASH char* text) {
  r->invalid_fault = 1;
  stop_motors(r, VG_STOP_INVALID, 1);
  send_error(r, VG_ERR_INVALID_COMMAND, text);
}

static uint16_t clamp_u16(uint16_t v, uint16_t lo, uint16_t hi) {
  return v < lo ? lo : v > hi ? hi : v;
}

static void on_hello(vg_robot* r, const uint8_t* p) {
  const vg_config* c = r->cfg;
  const uint16_t timeout = vg_get_u16(p), period = vg_get_u16(p + 2);
  const uint32_t nonce = vg_get_u32(p + 4);
  uint8_t* a = r->tx_raw + VG_HEADER_SIZE;
  vg_event e = {0};
  size_t i;
  stop_motors(r, VG_STOP_NEW_SESSION, 0);
  r->timeout_ms = timeout ? clamp_u16(timeout, VG_MIN_TIMEOUT_MS, VG_MAX_TIMEOUT_MS)
                          : c->default_command_timeout_ms;
  r->period_ms =
      period ? clamp_u16(period, VG_MIN_PERIOD_MS, VG_MAX_PERIOD_MS) : c->default_state_period_ms;
  r->session = 1;
  r->timeout_fault = r->invalid_fault = 0;
  a[0] = VG_PROTOCOL_VERSION;
  a[1] = c->capabilities;
  a[2] = c->range_sensors < VG_MAX_RANGE_SENSORS ? c->range_sensors : VG_MAX_RANGE_SENSORS;
  vg_put_u16(a + 3, r->timeout_ms);
  vg_put_u16(a + 5, r->period_ms);
  for (i = 0; i < VG_FIRMWARE_NAME_SIZE; ++i) a[7 + i] = 0;
  for (i = 0; c->firmware && c->firmware[i] && i < VG_FIRMWARE_NAME_SIZE; ++i)
    a[7 + i] = (uint8_t)c->firmware[i];
  vg_put_u32(a + 23, nonce);
  vg_put_u32(a + 27, c->robot_id);
  send(r, VG_MSG_HELLO_ACK, VG_HELLO_ACK_SIZE);
  r->state_ms = now_ms(r); /* the first State one period after the HelloAck */
  arm_watchdog(r);
  e.kind = VG_EVENT_SESSION;
  e.timeout_ms = timeout;
  e.period_ms = period;
  e.nonce = nonce;
  emit(r, &e);
}

static void on_velocity(vg_robot* r, const uint8_t* p) {
  float u[4];
  vg_event e = {0};
  int i;
  for (i = 0; i < 4; ++i) u[i] = get_f32(p + 4 + 4 * i);
  arm_watchdog(r);
  if (!vg_velocity_finite(u)) {
    reject(r, txt_non_finite);
    return;
  }
  vg_saturate(u, r->cfg->limits);
  r->last_command_seq = vg_get_u32(p);
  r->timeout_fault = r->invalid_fault = 0;
  r->moving = 0;
  for (i = 0; i < 4; ++i) {
    r->u[i] = u[i];
    e.u[i] = u[i];
    if (u[i] != 0.0f) r->moving = 1;
  }
  drive(r);
  e.kind = VG_EVENT_VELOCITY;
  e.seq = r->last_command_seq;
  emit(r, &e);
}

static void on_gripper(vg_robot* r, const uint8_t* p) {
  const uint8_t action = p[4];
  vg_event e = {0};
  arm_watchdog(r);
  if (action > 1) {
    reject(r, txt_action);
    return;
  }
  r->last_command_seq = vg_get_u32(p);
  r->invalid_fault = 0;
  if (r->gripper_target != action) { /* idempotent: closing a closing gripper changes nothing */
    r->gripper_target = action;
    r->gripper_ms = now_ms(r);
    r->board->set_gripper(r->board->ctx, action);
  }
  e.kind = VG_EVENT_GRIPPER;
  e.action = action;
  e.seq = r->last_command_seq;
  emit(r, &e);
}

static void on_frame(vg_robot* r, vg_frame_status status) {
  const uint8_t* f = r->rx.buf;
  const uint8_t* p = f + VG_HEADER_SIZE;
  vg_counters* c = &r->counters;
  switch (status) {
    case VG_FRAME_OK:
      ++c->frames;
      break;
    case VG_FRAME_BAD_VERSION: /* say why this robot will not talk, session or not */
      ++c->bad_version;
      c->bytes_skipped += r->rx.frame_size;
      send_error(r, VG_ERR_UNSUPPORTED_VERSION, txt_version);
      return;
    default:
      if (status == VG_FRAME_CRC_ERROR) ++c->crc_errors;
      if (status == VG_FRAME_MALFORMED) ++c->malformed;
      if (status == VG_FRAME_OVERSIZE) ++c->oversize;
      if (status == VG_FRAME_UNKNOWN_TYPE) ++c->unknown_type;
      c->bytes_skipped += r->rx.frame_size;
      return;
  }
  switch (f[1]) {
    case VG_MSG_HELLO:
      on_hello(r, p);
      return;
    case VG_MSG_HEARTBEAT:
      if (r->session) arm_watchdog(r);
      return;
    case VG_MSG_STOP: /* obeyed with or without a session */
      if (r->session) arm_watchdog(r);
      r->last_command_seq = vg_get_u32(p);
      r->invalid_fault = 0;
      stop_motors(r, VG_STOP_COMMAND, 1);
      return;
    case VG_MSG_VELOCITY:
    case VG_MSG_GRIPPER:
      if (!r->session) {
        send_error(r, VG_ERR_NOT_READY, txt_not_ready);
      } else if (f[1] == VG_MSG_VELOCITY) {
        on_velocity(r, p);
      } else {
        on_gripper(r, p);
      }
      return;
    default: /* HelloAck, State, Error: robot -> host, ignored here */
      return;
  }
}

/* The gripper byte of State, and whether it failed to get where it was sent. */
static uint8_t gripper_state(vg_robot* r, uint8_t* fault) {
  static const VG_FLASH uint8_t as_sensed[5] = {VG_GRIPPER_UNKNOWN, VG_GRIPPER_OPEN,
                                                VG_GRIPPER_CLOSED, VG_GRIPPER_MOVING,
                                                VG_GRIPPER_HOLDING};
  const uint8_t sense = r->board->read_gripper(r->board->ctx);
  const uint8_t reported = sense < 5 ? as_sensed[sense] : VG_GRIPPER_UNKNOWN;
  int there;
  *fault = 0;
  if (r->gripper_target > 1 || sense == VG_SENSE_NONE) return reported;
  there = r->gripper_target == 0 ? sense == VG_SENSE_OPEN
                                 : (sense == VG_SENSE_CLOSED || sense == VG_SENSE_STALLED);
  if (there) return reported;
  if (r->cfg->gripper_timeout_ms > 0 &&
      (uint32_t)(now_ms(r) - r->gripper_ms) > r->cfg->gripper_timeout_ms) {
    *fault = 1;
    return VG_GRIPPER_UNKNOWN;
  }
  return VG_GRIPPER_MOVING;
}

static void send_state(vg_robot* r) {
  const vg_board* b = r->board;
  uint8_t* p = r->tx_raw + VG_HEADER_SIZE;
  const uint8_t n =
      r->cfg->range_sensors < VG_MAX_RANGE_SENSORS ? r->cfg->range_sensors : VG_MAX_RANGE_SENSORS;
  int32_t left = 0, right = 0;
  float th1 = 0, th2 = 0, ranges[VG_MAX_RANGE_SENSORS] = {0};
  uint16_t faults = (uint16_t)(b->faults(b->ctx) & 0x00FFu);
  uint8_t gripper_fault, i;
  b->read_encoders(b->ctx, &left, &right);
  b->read_joints(b->ctx, &th1, &th2);
  if (n) b->read_ranges(b->ctx, ranges, n);
  p[26] = gripper_state(r, &gripper_fault);
  if (gripper_fault) faults |= VG_FAULT_GRIPPER;
  if (r->estop) faults |= VG_FAULT_ESTOP;
  if (r->timeout_fault) faults |= VG_FAULT_COMMAND_TIMEOUT;
  if (r->invalid_fault) faults |= VG_FAULT_INVALID_COMMAND;
  vg_put_u32(p, (uint32_t)(vg_robot_uptime_ms(r) * 1000u)); /* wraps with the us clock */
  vg_put_u32(p + 4, r->last_command_seq);
  vg_put_u32(p + 8, (uint32_t)left);
  vg_put_u32(p + 12, (uint32_t)right);
  put_f32(p + 16, th1);
  put_f32(p + 20, th2);
  vg_put_u16(p + 24, faults);
  p[27] = n;
  for (i = 0; i < n; ++i) put_f32(p + VG_STATE_FIXED_SIZE + 4 * i, ranges[i]);
  send(r, VG_MSG_STATE, VG_STATE_FIXED_SIZE + 4u * n);
}

void vg_robot_init(vg_robot* r, const vg_config* cfg, const vg_board* board) {
  uint8_t* z = (uint8_t*)r;
  size_t i;
  for (i = 0; i < sizeof *r; ++i) z[i] = 0;
  r->cfg = cfg;
  r->board = board;
  r->timeout_ms = cfg->default_command_timeout_ms;
  r->period_ms = cfg->default_state_period_ms;
  r->gripper_target = 0xFF;
  r->epoch_ms = now_ms(r);
  drive(r);
}

void vg_robot_poll(vg_robot* r) {
  const vg_board* b = r->board;
  const uint8_t estop = b->estop(b->ctx) ? 1 : 0;
  int c;
  if (estop != r->estop) {
    r->estop = estop;
    /* Pressed: the motors stop now. Released: they stay stopped until the next command. */
    if (estop) drive(r);
  }
  while ((c = b->uart_read(b->ctx)) >= 0) {
    vg_frame_status status;
    ++r->counters.bytes;
    status = vg_decoder_push(&r->rx, (uint8_t)c);
    if (status != VG_FRAME_NONE) on_frame(r, status);
  }
  if (r->estop) {
    int i;
    for (i = 0; i < 4; ++i) r->u[i] = 0.0f; /* nothing resumes when it is released */
  }
  if (r->session && r->watchdog_armed && (uint32_t)(now_ms(r) - r->command_ms) > r->timeout_ms) {
    r->watchdog_armed = 0;
    r->timeout_fault = 1;
    if (r->moving) {
      ++r->counters.watchdog_stops;
      stop_motors(r, VG_STOP_WATCHDOG, 1);
      send_error(r, VG_ERR_COMMAND_TIMEOUT, txt_timeout);
    }
  }
  if (r->session && (uint32_t)(now_ms(r) - r->state_ms) >= r->period_ms) {
    r->state_ms += r->period_ms;
    if ((uint32_t)(now_ms(r) - r->state_ms) >= r->period_ms) r->state_ms = now_ms(r);
    send_state(r);
  }
}

uint32_t vg_robot_due_ms(const vg_robot* r) {
  const uint32_t now = now_ms(r);
  uint32_t due = UINT32_MAX, since;
  if (!r->session) return due;
  since = now - r->state_ms;
  due = since >= r->period_ms ? 0 : r->period_ms - since;
  if (r->watchdog_armed) {
    since = now - r->command_ms;
    if (since > r->timeout_ms) return 0;
    if (r->timeout_ms - since + 1u < due) due = r->timeout_ms - since + 1u;
  }
  return due;
}

void vg_robot_end_session(vg_robot* r) {
  stop_motors(r, VG_STOP_CLOSED, 0);
  r->session = 0;
  r->watchdog_armed = 0;
  vg_decoder_reset(&r->rx);
}

void vg_robot_restart(vg_robot* r) {
  r->epoch_ms = now_ms(r);
  r->last_command_seq = 0;
  r->gripper_target = 0xFF;
}

uint32_t vg_robot_uptime_ms(const vg_robot* r) {
  return now_ms(r) - r->epoch_ms;
}
