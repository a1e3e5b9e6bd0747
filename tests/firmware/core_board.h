#pragma once
// A board for the firmware core on the host: its clock is a counter the test advances, its UART
// two byte queues, its motors, gripper and sensors plain fields. The core (firmware/src, C
// compiled as C) runs on it exactly as on a microcontroller's main loop, deterministically.
#include <cstdint>
#include <deque>
#include <vector>

#include "robot/protocol.h"
#include "vg_robot.h"

namespace visgrasp::test {

struct CoreBoard {
  // The hardware.
  std::uint32_t ms = 0;
  std::deque<std::uint8_t> rx;     // bytes the host sent, not yet read
  std::vector<std::uint8_t> tx;    // every byte the robot sent
  std::vector<robot::Frame> sent;  // ... decoded by the host's decoder
  float wheels[2] = {9, 9}, joints[2] = {9, 9};
  int drives = 0;
  std::uint8_t gripper = 0xFF;  // last set_gripper
  int gripper_drives = 0;
  std::uint8_t sense = VG_SENSE_OPEN;
  std::int32_t ticks[2] = {0, 0};
  float theta[2] = {0, 0};
  float ranges[VG_MAX_RANGE_SENSORS] = {};
  std::uint8_t estop = 0;
  std::uint16_t faults = 0;
  std::vector<vg_event> events;

  vg_config config{};
  vg_board board{};
  vg_robot robot{};
  robot::Decoder host_decoder;
  std::uint16_t host_seq = 0;

  explicit CoreBoard(std::uint32_t start_ms = 0) : ms(start_ms) {
    config.firmware = "core-test";
    config.robot_id = 7;
    config.capabilities = VG_CAP_ARM | VG_CAP_GRIPPER;
    config.range_sensors = 2;
    config.default_command_timeout_ms = 250;
    config.default_state_period_ms = 20;
    config.wheel_radius = 0.075f;
    config.wheel_base = 0.40f;
    board.ctx = this;
    board.millis = [](void* c) { return self(c).ms; };
    board.uart_read = [](void* c) {
      CoreBoard& b = self(c);
      if (b.rx.empty()) return -1;
      const int v = b.rx.front();
      b.rx.pop_front();
      return v;
    };
    board.uart_write = [](void* c, const std::uint8_t* d, std::size_t n) {
      CoreBoard& b = self(c);
      b.tx.insert(b.tx.end(), d, d + n);
      b.host_decoder.feed(std::span(d, n), [&](const robot::Frame& f) { b.sent.push_back(f); });
    };
    board.set_wheels = [](void* c, float l, float r) {
      self(c).wheels[0] = l;
      self(c).wheels[1] = r;
      ++self(c).drives;
    };
    board.set_joints = [](void* c, float a, float b) {
      self(c).joints[0] = a;
      self(c).joints[1] = b;
    };
    board.set_gripper = [](void* c, std::uint8_t close) {
      self(c).gripper = close;
      ++self(c).gripper_drives;
    };
    board.read_encoders = [](void* c, std::int32_t* l, std::int32_t* r) {
      *l = self(c).ticks[0];
      *r = self(c).ticks[1];
    };
    board.read_joints = [](void* c, float* a, float* b) {
      *a = self(c).theta[0];
      *b = self(c).theta[1];
    };
    board.read_gripper = [](void* c) { return self(c).sense; };
    board.read_ranges = [](void* c, float* out, std::uint8_t n) {
      for (std::uint8_t i = 0; i < n; ++i) out[i] = self(c).ranges[i];
    };
    board.estop = [](void* c) { return self(c).estop; };
    board.faults = [](void* c) { return self(c).faults; };
    board.event = [](void* c, const vg_event* e) { self(c).events.push_back(*e); };
  }
  CoreBoard(const CoreBoard&) = delete;
  CoreBoard& operator=(const CoreBoard&) = delete;

  void init() { vg_robot_init(&robot, &config, &board); }
  // The host sends m (its own frame counter), then the main loop runs once.
  void send(const robot::Message& m) {
    for (std::uint8_t b : robot::encodeFrame(m, host_seq++)) rx.push_back(b);
    poll();
  }
  void poll() { vg_robot_poll(&robot); }
  // The main loop for `n` ms, one poll per ms.
  void run(std::uint32_t n) {
    for (std::uint32_t i = 0; i < n; ++i) {
      ++ms;
      poll();
    }
  }
  // Frames of type T the robot sent from index `from` on.
  template <class T>
  std::vector<T> sentOf(std::size_t from = 0) const {
    std::vector<T> out;
    for (std::size_t i = from; i < sent.size(); ++i)
      if (const T* m = std::get_if<T>(&sent[i].message)) out.push_back(*m);
    return out;
  }
  template <class T>
  std::optional<T> lastOf() const {
    const auto all = sentOf<T>();
    if (all.empty()) return std::nullopt;
    return all.back();
  }
  std::vector<vg_event> eventsOf(std::uint8_t kind) const {
    std::vector<vg_event> out;
    for (const vg_event& e : events)
      if (e.kind == kind) out.push_back(e);
    return out;
  }

 private:
  static CoreBoard& self(void* c) { return *static_cast<CoreBoard*>(c); }
};

}  // namespace visgrasp::test
