/* Example board for an ATmega328P at 16 MHz (Arduino Uno class): the firmware core
 * (vg_robot.h) on Timer0 (the millisecond clock), USART0 with interrupt-driven receive and
 * transmit ring buffers, Timer1 and Timer2 PWM for the motors, pin-change interrupts for the
 * wheel encoders. Links as it is:
 *   firmware/cross-build OUT   (avr-gcc -mmcu=atmega328p -Os)
 *
 * ====================================================================================== ADAPT
 * Between the ADAPT markers: the wiring (which pin does what), the motor and sensor scaling, and
 * the joint angle sensors. The pins below are one Uno wiring; docs/firmware.md says what each
 * board function must do. Nothing outside the markers depends on the wiring.
 * ====================================================================================== ADAPT */
#include <avr/interrupt.h>
#include <avr/io.h>

#include "vg_robot.h"

/* ----------------------------------------------------------------------------------- ADAPT */
/* Motors: PWM on OC1A (D9) left wheel, OC1B (D10) right wheel, OC2A (D11) shoulder, OC2B (D3)
 * elbow; their direction pins on PORTD 4..7 (D4..D7). */
#define DIR_PORT PORTD
#define DIR_DDR DDRD
#define DIR_PIN(ch) (1u << (4 + (ch)))
#define MOTOR_MAX_RAD_S 20.0f /* speed at full PWM */
/* Gripper: motor on PB0 (D8, high = closing) and PB4 (D12, high = running); limit switches on
 * PC4 (A4, open end) and PC5 (A5, closed end), low at the end; its driver's stall flag on PD2
 * (D2, low = stalled). E-stop on PB5 (D13), low while pressed (a normally closed button to GND
 * with the pull-up: a broken wire reads as pressed). */
#define GRIP_CLOSE (1u << PB0)
#define GRIP_RUN (1u << PB4)
#define GRIP_OPEN_END (1u << PC4)
#define GRIP_CLOSED_END (1u << PC5)
#define GRIP_STALL (1u << PD2)
#define ESTOP_PIN (1u << PB5)
/* Wheel encoders, quadrature, A/B on PC0/PC1 (left) and PC2/PC3 (right), PCINT8..11. */
/* Joint angles: read your joint encoders or potentiometers here (rad). */
static void joint_angles(float* t1, float* t2) {
  *t1 = 0.0f;
  *t2 = 0.0f;
}
/* ----------------------------------------------------------------------------------- ADAPT */

static volatile uint32_t ms_now;
ISR(TIMER0_COMPA_vect) {
  ++ms_now;
}

#define RING 64u /* a power of two, < 256 */
static volatile uint8_t rx_buf[RING], tx_buf[RING];
static volatile uint8_t rx_head, rx_tail, tx_head, tx_tail;

ISR(USART_RX_vect) {
  const uint8_t b = UDR0;
  if ((uint8_t)(rx_head - rx_tail) < RING) rx_buf[rx_head++ % RING] = b; /* full: lost */
}
ISR(USART_UDRE_vect) {
  if (tx_tail == tx_head) {
    UCSR0B &= (uint8_t) ~(1u << UDRIE0);
    return;
  }
  UDR0 = tx_buf[tx_tail++ % RING];
}

static volatile int32_t ticks[2];
static uint8_t last_ab;
ISR(PCINT1_vect) { /* quadrature decoding of both wheels, x4 */
  static const __flash int8_t step[16] = {0, 1, -1, 0, -1, 0, 0, 1, 1, 0, 0, -1, 0, -1, 1, 0};
  const uint8_t ab = PINC & 0x0Fu;
  ticks[0] += step[((last_ab & 3u) << 2) | (ab & 3u)];
  ticks[1] += step[(last_ab & 12u) | (ab >> 2)];
  last_ab = ab;
}

static uint32_t b_millis(void* ctx) {
  uint32_t t;
  (void)ctx;
  cli();
  t = ms_now;
  sei();
  return t;
}
static int b_uart_read(void* ctx) {
  (void)ctx;
  return rx_tail == rx_head ? -1 : rx_buf[rx_tail++ % RING];
}
static void b_uart_write(void* ctx, const uint8_t* data, size_t n) {
  (void)ctx;
  while (n--) {
    while ((uint8_t)(tx_head - tx_tail) >= RING) {
    } /* full: the interrupt drains it (64 bytes: 5.6 ms at 115200) */
    tx_buf[tx_head++ % RING] = *data++;
    UCSR0B |= (1u << UDRIE0);
  }
}
static uint8_t duty(uint8_t ch, float rad_s) {
  const float mag = rad_s < 0 ? -rad_s : rad_s;
  if (rad_s < 0)
    DIR_PORT |= DIR_PIN(ch);
  else
    DIR_PORT &= (uint8_t)~DIR_PIN(ch);
  return mag >= MOTOR_MAX_RAD_S ? 255u : (uint8_t)(mag * (255.0f / MOTOR_MAX_RAD_S));
}
static void b_set_wheels(void* ctx, float left, float right) {
  (void)ctx;
  OCR1A = duty(0, left);
  OCR1B = duty(1, right);
}
static void b_set_joints(void* ctx, float d1, float d2) {
  (void)ctx;
  OCR2A = duty(2, d1);
  OCR2B = duty(3, d2);
}
static void b_set_gripper(void* ctx, uint8_t close) {
  (void)ctx;
  if (close)
    PORTB |= GRIP_CLOSE;
  else
    PORTB &= (uint8_t)~GRIP_CLOSE;
  PORTB |= GRIP_RUN;
}
static void b_read_encoders(void* ctx, int32_t* left, int32_t* right) {
  (void)ctx;
  cli();
  *left = ticks[0];
  *right = ticks[1];
  sei();
}
static void b_read_joints(void* ctx, float* t1, float* t2) {
  (void)ctx;
  joint_angles(t1, t2);
}
static uint8_t b_read_gripper(void* ctx) {
  (void)ctx;
  if (!(PINC & GRIP_OPEN_END)) return VG_SENSE_OPEN;
  if (!(PINC & GRIP_CLOSED_END)) return VG_SENSE_CLOSED;
  if (!(PIND & GRIP_STALL)) return VG_SENSE_STALLED;
  return VG_SENSE_MOVING;
}
static uint8_t b_estop(void* ctx) {
  (void)ctx;
  return (PINB & ESTOP_PIN) == 0;
}
static uint16_t b_faults(void* ctx) {
  (void)ctx;
  return 0;
}

static const vg_config config = {"uno-example", 1,     VG_CAP_ARM | VG_CAP_GRIPPER, 0,   250, 20,
                                 0.075f,        0.40f, {0.3f, 1.0f, 0.8f, 1.0f},    2000};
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
                               0 /* no range sensors */,
                               b_estop,
                               b_faults,
                               0};
static vg_robot robot;

int main(void) {
  /* USART0: 115200 8N1 (U2X, UBRR 16: 2.1 % off at 16 MHz), receive interrupt on. */
  UCSR0A = 1u << U2X0;
  UBRR0 = 16;
  UCSR0C = (1u << UCSZ01) | (1u << UCSZ00);
  UCSR0B = (1u << RXEN0) | (1u << TXEN0) | (1u << RXCIE0);
  /* Timer0: CTC at 1 kHz (16 MHz / 64 / 250). */
  TCCR0A = 1u << WGM01;
  OCR0A = 249;
  TCCR0B = (1u << CS01) | (1u << CS00);
  TIMSK0 = 1u << OCIE0A;
  /* Timer1: 8-bit fast PWM on OC1A/OC1B; Timer2: fast PWM on OC2A/OC2B; ~980 Hz each. */
  TCCR1A = (1u << COM1A1) | (1u << COM1B1) | (1u << WGM10);
  TCCR1B = (1u << WGM12) | (1u << CS11) | (1u << CS10);
  TCCR2A = (1u << COM2A1) | (1u << COM2B1) | (1u << WGM21) | (1u << WGM20);
  TCCR2B = 1u << CS22;
  DDRB |= (1u << PB1) | (1u << PB2) | (1u << PB3) | GRIP_CLOSE | GRIP_RUN;
  DDRD |= (1u << PD3);
  DIR_DDR |= DIR_PIN(0) | DIR_PIN(1) | DIR_PIN(2) | DIR_PIN(3);
  PORTB |= ESTOP_PIN; /* pull-ups on the inputs */
  PORTC |= GRIP_OPEN_END | GRIP_CLOSED_END;
  PORTD |= GRIP_STALL;
  /* Encoders: pin-change interrupts on PC0..PC3. */
  PCMSK1 = 0x0F;
  PCICR = 1u << PCIE1;
  sei();
  vg_robot_init(&robot, &config, &board);
  for (;;) vg_robot_poll(&robot);
}
