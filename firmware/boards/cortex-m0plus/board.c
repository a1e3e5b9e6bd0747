/* Example board for a Cortex-M0+ robot controller: the firmware core (vg_robot.h) on SysTick
 * (the millisecond clock), a UART with receive and transmit ring buffers, PWM for the motors,
 * and a minimal start-up (vector table, .data and .bss set up) so that it links as it is:
 *   firmware/cross-build OUT   (arm-none-eabi-gcc -mcpu=cortex-m0plus -mthumb -Os, newlib-nano)
 *
 * ====================================================================================== ADAPT
 * Everything between the ADAPT markers is the part to adapt to your microcontroller and wiring:
 * the register addresses below are placeholders (they are not any real part's), and the
 * read/drive helpers are where your vendor's UART, timer, ADC and GPIO code goes. Nothing outside
 * the markers depends on the part. docs/firmware.md says what each board function must do.
 * ====================================================================================== ADAPT */
#include <stdint.h>

#include "vg_robot.h"

/* ----------------------------------------------------------------------------------- ADAPT */
#define F_CPU_HZ 48000000u /* core clock after your clock set-up */
#define REG(addr) (*(volatile uint32_t*)(addr))
/* UART (8N1, 115200): status bits, data register, and its interrupt number. */
#define UART_STATUS REG(0x40004000u)
#define UART_DATA REG(0x40004004u)
#define UART_RX_READY (1u << 0)
#define UART_TX_EMPTY (1u << 1)
#define UART_IRQ 12
/* PWM compare registers of one timer, 0..PWM_TOP, and a GPIO port for the directions/inputs. */
#define PWM_TOP 1000u
#define PWM_DUTY(ch) REG(0x40008000u + 4u * (ch))
#define GPIO_OUT REG(0x4000C000u)
#define GPIO_IN REG(0x4000C004u)
#define PIN_DIR(ch) (1u << (ch)) /* direction of motor ch (0 left, 1 right, 2, 3 joints) */
#define PIN_GRIPPER_CLOSE (1u << 4)
#define PIN_GRIPPER_RUN (1u << 5)
#define PIN_GRIPPER_OPEN_END (1u << 8) /* limit switches, high at the end */
#define PIN_GRIPPER_CLOSED_END (1u << 9)
#define PIN_GRIPPER_STALL (1u << 10) /* the driver's current limit, high = stalled */
#define PIN_ESTOP (1u << 11)         /* low while the button is pressed (fail-safe) */
#define PIN_DRIVER_FAULT (1u << 12)  /* low on a motor driver fault */
/* Quadrature counters of the wheels and the joint angle sensors. */
#define ENCODER_LEFT REG(0x40010000u)
#define ENCODER_RIGHT REG(0x40010004u)
#define JOINT_COUNTS(j) REG(0x40010008u + 4u * (j))
#define JOINT_RAD_PER_COUNT (6.2831853f / 4096.0f)
#define MOTOR_MAX_RAD_S 20.0f /* wheel or joint speed at full PWM */

static void hardware_init(void) {
  /* Clocks, pin functions, UART at 115200 8N1 with its receive interrupt, the PWM timer at
   * PWM_TOP, the quadrature counters: your vendor's set-up code. */
}
static float range_reading(uint8_t i) {
  (void)i;
  return 0.0f; /* m, 0 = no echo: read your ultrasonic or ToF sensor here */
}
/* ----------------------------------------------------------------------------------- ADAPT */

/* SysTick, the same on every Cortex-M0+. */
#define SYST_CSR REG(0xE000E010u)
#define SYST_RVR REG(0xE000E014u)
#define SYST_CVR REG(0xE000E018u)
#define NVIC_ISER REG(0xE000E100u)

static volatile uint32_t ms_now;
void SysTick_Handler(void) {
  ++ms_now;
}

/* Ring buffers: the receive interrupt fills rx, the main loop empties tx into the UART. */
#define RING 128u /* a power of two */
static volatile uint8_t rx_buf[RING], tx_buf[RING];
static volatile uint32_t rx_head, rx_tail, tx_head, tx_tail;

void UART_IRQHandler(void) {
  while (UART_STATUS & UART_RX_READY) {
    const uint8_t b = (uint8_t)UART_DATA;
    if (rx_head - rx_tail < RING) rx_buf[rx_head++ % RING] = b; /* full: the byte is lost */
  }
}

static void tx_pump(void) {
  while (tx_tail != tx_head && (UART_STATUS & UART_TX_EMPTY)) UART_DATA = tx_buf[tx_tail++ % RING];
}

static uint32_t b_millis(void* ctx) {
  (void)ctx;
  return ms_now;
}
static int b_uart_read(void* ctx) {
  (void)ctx;
  return rx_tail == rx_head ? -1 : rx_buf[rx_tail++ % RING];
}
static void b_uart_write(void* ctx, const uint8_t* data, size_t n) {
  (void)ctx;
  while (n--) {
    while (tx_head - tx_tail >= RING) tx_pump(); /* full: wait for the line (a frame < 1 ms) */
    tx_buf[tx_head++ % RING] = *data++;
  }
  tx_pump();
}
static void motor(uint8_t ch, float rad_s) {
  const float mag = rad_s < 0 ? -rad_s : rad_s;
  const float duty = mag >= MOTOR_MAX_RAD_S ? 1.0f : mag / MOTOR_MAX_RAD_S;
  if (rad_s < 0)
    GPIO_OUT |= PIN_DIR(ch);
  else
    GPIO_OUT &= ~PIN_DIR(ch);
  PWM_DUTY(ch) = (uint32_t)(duty * (float)PWM_TOP);
}
static void b_set_wheels(void* ctx, float left, float right) {
  (void)ctx;
  motor(0, left);
  motor(1, right);
}
static void b_set_joints(void* ctx, float d1, float d2) {
  (void)ctx;
  motor(2, d1);
  motor(3, d2);
}
static void b_set_gripper(void* ctx, uint8_t close) {
  (void)ctx;
  if (close)
    GPIO_OUT |= PIN_GRIPPER_CLOSE;
  else
    GPIO_OUT &= ~PIN_GRIPPER_CLOSE;
  GPIO_OUT |= PIN_GRIPPER_RUN;
}
static void b_read_encoders(void* ctx, int32_t* left, int32_t* right) {
  (void)ctx;
  *left = (int32_t)ENCODER_LEFT;
  *right = (int32_t)ENCODER_RIGHT;
}
static void b_read_joints(void* ctx, float* t1, float* t2) {
  (void)ctx;
  *t1 = (float)(int32_t)JOINT_COUNTS(0) * JOINT_RAD_PER_COUNT;
  *t2 = (float)(int32_t)JOINT_COUNTS(1) * JOINT_RAD_PER_COUNT;
}
static uint8_t b_read_gripper(void* ctx) {
  const uint32_t in = GPIO_IN;
  (void)ctx;
  if (in & PIN_GRIPPER_OPEN_END) return VG_SENSE_OPEN;
  if (in & PIN_GRIPPER_CLOSED_END) return VG_SENSE_CLOSED;
  if (in & PIN_GRIPPER_STALL) return VG_SENSE_STALLED;
  return VG_SENSE_MOVING;
}
static void b_read_ranges(void* ctx, float* out, uint8_t n) {
  uint8_t i;
  (void)ctx;
  for (i = 0; i < n; ++i) out[i] = range_reading(i);
}
static uint8_t b_estop(void* ctx) {
  (void)ctx;
  return (GPIO_IN & PIN_ESTOP) == 0;
}
static uint16_t b_faults(void* ctx) {
  (void)ctx;
  return (GPIO_IN & PIN_DRIVER_FAULT) ? 0 : VG_FAULT_MOTOR;
}

static const vg_config config = {"m0plus-example", 1,     VG_CAP_ARM | VG_CAP_GRIPPER, 2,   250, 20,
                                 0.075f,           0.40f, {0.3f, 1.0f, 0.8f, 1.0f},    2000};
static const vg_board board = {0,
                               b_millis,
                               b_uart_read,
                               b_uart_write,
                               b_set_wheels,
                               b_set_joints,
                               b_set_gripper,
                               b_read_encoders,
                               b_read_joints,
                               b_read_gripper,
                               b_read_ranges,
                               b_estop,
                               b_faults,
                               0};
static vg_robot robot;

int main(void) {
  hardware_init();
  SYST_RVR = F_CPU_HZ / 1000u - 1u;
  SYST_CVR = 0;
  SYST_CSR = 7u; /* processor clock, interrupt, enable */
  NVIC_ISER = 1u << UART_IRQ;
  vg_robot_init(&robot, &config, &board);
  for (;;) {
    vg_robot_poll(&robot);
    tx_pump();
  }
}

/* Start-up: the vector table and the reset handler (no assembly, no C library start files). */
extern uint32_t _sidata, _sdata, _edata, _sbss, _ebss, _estack;
void Reset_Handler(void) {
  uint32_t *src = &_sidata, *dst = &_sdata;
  while (dst < &_edata) *dst++ = *src++;
  for (dst = &_sbss; dst < &_ebss;) *dst++ = 0;
  main();
  for (;;) {
  }
}
static void Default_Handler(void) {
  for (;;) {
  }
}
typedef void (*vector)(void);
struct vector_table {
  uint32_t* stack;         /* the initial stack pointer */
  vector handler[15 + 32]; /* exceptions 1..15, then the interrupts */
};
__attribute__((section(".isr_vector"), used)) static const struct vector_table vectors = {
    &_estack,
    {[0] = Reset_Handler,
     [1] = Default_Handler,
     [2] = Default_Handler, /* NMI, HardFault */
     [10] = Default_Handler,
     [13] = Default_Handler, /* SVC, PendSV */
     [14] = SysTick_Handler,
     [15 + UART_IRQ] = UART_IRQHandler}};
