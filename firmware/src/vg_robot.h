/* The robot's side of visgrasp protocol v2 (docs/protocol.md section 3), as a portable C11
 * library: the session (Hello / HelloAck, nonce and identity), State at the requested period,
 * the command watchdog, the fault bits and when they clear, speed saturation by the worst ratio,
 * the gripper state machine and the E-stop hold. No heap, no OS, no stdio: the hardware is
 * reached only through vg_board, which the integrator fills in (docs/firmware.md). One vg_robot
 * per serial line; call every function from one context (the main loop), never from an ISR. */
#ifndef VG_ROBOT_H
#define VG_ROBOT_H

#include "vg_proto.h"

#ifdef __cplusplus
extern "C" {
#endif

/* What read_gripper senses. */
enum {
  VG_SENSE_NONE = 0,   /* no gripper, or no way to tell */
  VG_SENSE_OPEN = 1,   /* at its open end */
  VG_SENSE_CLOSED = 2, /* closed fully (nothing between the jaws) */
  VG_SENSE_MOVING = 3, /* between the ends, still moving */
  VG_SENSE_STALLED = 4 /* stopped between the ends: closed on an object */
};

struct vg_event; /* below */

/* The board: every function gets ctx back. Called only from vg_robot_init / vg_robot_poll /
 * vg_robot_end_session (docs/firmware.md says what each must do and how fast). */
typedef struct {
  void* ctx;
  /* Free-running millisecond clock; wraps after 2^32 ms (intervals are taken modulo 2^32). */
  uint32_t (*millis)(void* ctx);
  /* The next received byte (0..255), or -1 when none is waiting. Fed by the UART's receive
   * interrupt through a ring buffer: bytes must not be lost between two polls. */
  int (*uart_read)(void* ctx);
  /* Queues n bytes (one whole frame, at most VG_MAX_WIRE_FRAME) for sending. */
  void (*uart_write)(void* ctx, const uint8_t* data, size_t n);
  /* Wheel speeds in rad/s (+ = forward) and joint rates in rad/s, held until the next call. */
  void (*set_wheels)(void* ctx, float left, float right);
  void (*set_joints)(void* ctx, float dtheta1, float dtheta2);
  /* Drives the gripper: 0 open, 1 close; held until the next call. */
  void (*set_gripper)(void* ctx, uint8_t close);
  /* Cumulative wheel encoder counts, + = forward, wrapping. */
  void (*read_encoders)(void* ctx, int32_t* left, int32_t* right);
  /* Joint angles, rad. */
  void (*read_joints)(void* ctx, float* theta1, float* theta2);
  /* The gripper's sensed position, VG_SENSE_*. */
  uint8_t (*read_gripper)(void* ctx);
  /* n (= vg_config.range_sensors) range readings in m, 0 = no echo. NULL when n is 0. */
  void (*read_ranges)(void* ctx, float* out, uint8_t n);
  /* Non-zero while the robot's own E-stop button is pressed. */
  uint8_t (*estop)(void* ctx);
  /* Level fault bits of the hardware now: VG_FAULT_MOTOR, _JOINT_LIMIT, _ENCODER, _GRIPPER,
   * _LOW_BATTERY (the core adds COMMAND_TIMEOUT, ESTOP, INVALID_COMMAND and its own GRIPPER). */
  uint16_t (*faults)(void* ctx);
  /* Optional (may be NULL): told of each event below, after the core has acted on it. */
  void (*event)(void* ctx, const struct vg_event* e);
} vg_board;

/* Why the motors were stopped (vg_event.reason). */
enum {
  VG_STOP_COMMAND = 0, /* a Stop frame */
  VG_STOP_WATCHDOG,    /* no command within command_timeout_ms while moving */
  VG_STOP_INVALID,     /* a rejected command */
  VG_STOP_NEW_SESSION, /* a Hello while moving */
  VG_STOP_CLOSED       /* vg_robot_end_session while moving */
};

enum {
  VG_EVENT_SESSION = 0, /* a Hello opened a session: timeout_ms, period_ms (requested), nonce */
  VG_EVENT_VELOCITY,    /* a Velocity was applied: seq, u (after saturation) */
  VG_EVENT_STOP,        /* the motors were stopped: reason, seq (last_command_seq) */
  VG_EVENT_GRIPPER      /* a Gripper command was applied: seq, action */
};

typedef struct vg_event {
  uint8_t kind;   /* VG_EVENT_* */
  uint8_t reason; /* VG_STOP_* */
  uint8_t action; /* 0 open, 1 close */
  uint16_t timeout_ms, period_ms;
  uint32_t nonce;
  uint32_t seq;
  float u[4]; /* v_B m/s, w_B rad/s, dtheta1, dtheta2 rad/s */
} vg_event;

/* The robot's fixed description (kept by pointer: must outlive the vg_robot). */
typedef struct {
  const char* firmware;                /* name in HelloAck, at most 16 bytes are sent */
  uint32_t robot_id;                   /* serial number in HelloAck, 0 = none */
  uint8_t capabilities;                /* VG_CAP_* */
  uint8_t range_sensors;               /* readings in every State, 0..8 */
  uint16_t default_command_timeout_ms; /* when Hello asks for 0 (250) */
  uint16_t default_state_period_ms;    /* when Hello asks for 0 (20) */
  float wheel_radius, wheel_base;      /* m: (v_B, w_B) to wheel speeds (section 4, Wheels) */
  float limits[4]; /* |v_B|, |w_B|, |dtheta1|, |dtheta2| at most; 0 = no limit on that axis */
  uint16_t gripper_timeout_ms; /* GRIPPER fault when not there this long after a command; 0 off */
} vg_config;

/* The clamps of Hello's requests (section 3, rule 2). */
#define VG_MIN_TIMEOUT_MS 50u
#define VG_MAX_TIMEOUT_MS 2000u
#define VG_MIN_PERIOD_MS 5u
#define VG_MAX_PERIOD_MS 1000u

/* Counters (wrap at 2^32). Every frame the decoder discards counts in exactly one class. */
typedef struct {
  uint32_t bytes, frames, crc_errors, malformed, oversize, bad_version, unknown_type;
  uint32_t bytes_skipped; /* bytes of discarded frames (delimiters excluded) */
  uint32_t frames_sent, watchdog_stops;
} vg_counters;

typedef struct {
  const vg_config* cfg;
  const vg_board* board;
  vg_decoder rx;
  uint8_t tx_raw[VG_MAX_RAW_FRAME];
  uint8_t tx_wire[VG_MAX_WIRE_FRAME];
  vg_counters counters;
  uint32_t epoch_ms;   /* board clock at time_us 0 */
  uint32_t command_ms; /* when the watchdog was last re-armed */
  uint32_t state_ms;   /* when the last State was due */
  uint32_t gripper_ms; /* when the gripper was last commanded to a new position */
  uint32_t last_command_seq;
  float u[4]; /* the velocity in effect (zero after any stop) */
  uint16_t timeout_ms, period_ms, tx_seq;
  uint8_t session, watchdog_armed, moving, timeout_fault, invalid_fault, estop;
  uint8_t gripper_target; /* 0 open, 1 close, 0xFF never commanded */
} vg_robot;

/* Sets up r (no session, motors at zero: set_wheels and set_joints are called once). cfg:
 * wheel_radius > 0; range_sensors 0..8. */
void vg_robot_init(vg_robot* r, const vg_config* cfg, const vg_board* board);
/* The main loop's call: takes every waiting byte and acts on each frame, holds the motors at
 * zero while the E-stop is pressed, runs the watchdog and sends State when it is due. Call it
 * at least every millisecond or two (docs/firmware.md, timing). */
void vg_robot_poll(vg_robot* r);
/* Milliseconds until vg_robot_poll has timed work (a State, the watchdog); 0 = now. A loop
 * that sleeps may sleep this long or until a byte arrives. */
uint32_t vg_robot_due_ms(const vg_robot* r);
/* The line is gone (e.g. USB unplugged): stops the motors, no States until the next Hello. */
void vg_robot_end_session(vg_robot* r);
/* As a robot switched on again, keeping the session: the clock (time_us) restarts at 0, no
 * command was applied yet (last_command_seq 0), the gripper was never commanded. */
void vg_robot_restart(vg_robot* r);
/* The robot clock: ms since init or vg_robot_restart. */
uint32_t vg_robot_uptime_ms(const vg_robot* r);

/* Helpers, also used by the tests. Non-zero when all four floats are finite. */
int vg_velocity_finite(const float u[4]);
/* Scales u by r = max(1, max_i |u_i| / limit_i) over the limited axes (direction kept). */
void vg_saturate(float u[4], const float limits[4]);

#ifdef __cplusplus
}
#endif

#endif /* VG_ROBOT_H */
