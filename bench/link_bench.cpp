// Robot link: command latency over a real pty (SerialLink::sendVelocity in the main thread ->
// RobotEndpoint::velocityApplied in a robot thread; the port opened at 115200 baud, which a pty
// does not pace: add the wire time, 30 bytes x 86.8 us = 2.6 ms, for a real UART), and the
// codec's throughput.
#include <benchmark/benchmark.h>
#include <fcntl.h>
#include <termios.h>
#include <unistd.h>

#include <QCoreApplication>
#include <QDeadlineTimer>
#include <QThread>
#include <algorithm>
#include <atomic>
#include <cstdlib>
#include <vector>

#include "robot/protocol.h"
#include "robot/robot_endpoint.h"
#include "robot/serial_link.h"

namespace visgrasp::robot {
namespace {

QCoreApplication* app() {
  static int argc = 1;
  static char arg0[] = "link_bench";
  static char* argv[] = {arg0, nullptr};
  static QCoreApplication* instance = new QCoreApplication(argc, argv);
  return instance;
}

// Runs events until pred() or the deadline; false on timeout.
template <class Pred>
bool spinUntil(Pred pred, int timeout_ms) {
  QDeadlineTimer deadline(timeout_ms);
  while (!pred()) {
    if (deadline.hasExpired()) return false;
    QCoreApplication::processEvents(QEventLoop::WaitForMoreEvents, 5);
  }
  return true;
}

void BM_LinkCommandLatency(benchmark::State& state) {
  app();
  const int master = ::posix_openpt(O_RDWR | O_NOCTTY);
  if (master < 0 || ::grantpt(master) != 0 || ::unlockpt(master) != 0) {
    state.SkipWithError("no pty");
    return;
  }
  const QString slave = QString::fromLocal8Bit(::ptsname(master));
  const int keep = ::open(::ptsname(master), O_RDWR | O_NOCTTY | O_NONBLOCK);  // raw, held open
  termios t{};
  ::tcgetattr(keep, &t);
  ::cfmakeraw(&t);
  ::tcsetattr(keep, TCSANOW, &t);

  QThread robot_thread;
  auto* robot = new RobotEndpoint;
  robot->moveToThread(&robot_thread);
  QObject::connect(&robot_thread, &QThread::finished, robot, &QObject::deleteLater);
  robot_thread.start();
  std::atomic<std::uint32_t> applied_seq{0};
  std::atomic<qint64> applied_ns{0};
  QObject wake;  // a queued signal into the main thread ends its wait for events
  QObject::connect(
      robot, &RobotEndpoint::velocityApplied, robot,
      [&](const VelocityCommand& u) {
        applied_ns.store(SerialLink::nowNs());
        applied_seq.store(u.seq);
      },
      Qt::DirectConnection);
  QObject::connect(
      robot, &RobotEndpoint::velocityApplied, &wake, [] {}, Qt::QueuedConnection);
  QMetaObject::invokeMethod(
      robot, [&] { robot->attachFd(master, false); }, Qt::BlockingQueuedConnection);

  SerialLink host;
  LinkSettings s;
  s.port = slave;
  s.baud = 115200;
  host.open(s);
  if (!spinUntil([&] { return host.state() == LinkState::Streaming; }, 3000)) {
    state.SkipWithError("no handshake");
  }
  std::vector<double> samples;
  std::uint32_t seq = 0;
  for (auto _ : state) {
    ++seq;
    const qint64 t0 = SerialLink::nowNs();
    host.sendVelocity(Command(0.1, 0.0, 0.0, 0.0), seq);
    if (!spinUntil([&] { return applied_seq.load() == seq; }, 1000)) {
      state.SkipWithError("command not applied");
      break;
    }
    const double dt = double(applied_ns.load() - t0) * 1e-9;
    samples.push_back(dt);
    state.SetIterationTime(dt);
  }
  host.close();
  QMetaObject::invokeMethod(
      robot, [&] { robot->close(); }, Qt::BlockingQueuedConnection);
  robot_thread.quit();
  robot_thread.wait();
  ::close(keep);
  ::close(master);
  if (samples.empty()) return;
  std::sort(samples.begin(), samples.end());
  auto pct = [&](double p) { return samples[std::size_t(p * double(samples.size() - 1))] * 1e6; };
  state.counters["p50_us"] = pct(0.5);
  state.counters["p90_us"] = pct(0.9);
  state.counters["p95_us"] = pct(0.95);
  state.counters["p99_us"] = pct(0.99);
  state.counters["max_us"] = samples.back() * 1e6;
  state.counters["wire_us_115200"] = 30 * 10 / 115200.0 * 1e6;
}
BENCHMARK(BM_LinkCommandLatency)->UseManualTime()->Iterations(3000)->Unit(benchmark::kMicrosecond);

// Encode one State frame and decode it again through the streaming decoder.
void BM_CodecStateRoundTrip(benchmark::State& state) {
  RobotState s;
  s.range_count = 2;
  Decoder d;
  std::array<std::uint8_t, kMaxWireFrame> buf;
  std::uint16_t seq = 0;
  std::uint64_t frames = 0;
  for (auto _ : state) {
    s.time_us += 20000;
    const std::size_t n = encodeFrame(s, seq++, buf);
    d.feed(std::span(buf.data(), n), [&](const Frame&) { ++frames; });
  }
  benchmark::DoNotOptimize(frames);
  state.SetItemsProcessed(std::int64_t(frames));
  state.SetBytesProcessed(std::int64_t(d.stats().bytes));
}
BENCHMARK(BM_CodecStateRoundTrip);

// The decoder alone on a stream of random bytes (the worst case: every frame is bad).
void BM_DecoderGarbage(benchmark::State& state) {
  std::vector<std::uint8_t> noise(1 << 16);
  std::uint32_t x = 12345;
  for (auto& b : noise) b = std::uint8_t((x = x * 1664525u + 1013904223u) >> 24);
  Decoder d;
  for (auto _ : state) d.feed(noise, [](const Frame&) {});
  benchmark::DoNotOptimize(d.stats().resyncs);
  state.SetBytesProcessed(std::int64_t(state.iterations()) * std::int64_t(noise.size()));
}
BENCHMARK(BM_DecoderGarbage);

}  // namespace
}  // namespace visgrasp::robot

BENCHMARK_MAIN();
