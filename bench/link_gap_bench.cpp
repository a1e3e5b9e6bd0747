// The robot line's timing under load (issue 14): the engine grasps the demo's can again and
// again over a real pty against the simulator's firmware (in its own thread), while busy threads
// load every core; the host's gaps between frames sent (SerialLink's histogram) give p50, p99 and
// the largest, and the robot's watchdog stops count what a gap cost. One long run, not repeated:
//   build/release/bench/link_gap_bench --benchmark_filter='LinkGaps/600'   (10 minutes)
// The short variant (60 s) runs with `make bench`.
#include <benchmark/benchmark.h>

#include <QCoreApplication>
#include <QElapsedTimer>
#include <QThread>
#include <atomic>
#include <cstdio>
#include <thread>
#include <vector>

#include "robot/serial_link.h"
#include "runtime/engine.h"
#include "runtime/serial_robot.h"
#include "runtime/sim_firmware.h"
#include "sim/scenario.h"
#include "visgrasp_paths.h"

namespace visgrasp {
namespace {

QCoreApplication* app() {
  static int argc = 1;
  static char arg0[] = "link_gap_bench";
  static char* argv[] = {arg0, nullptr};
  static QCoreApplication* instance = new QCoreApplication(argc, argv);
  return instance;
}

double percentile(const std::vector<quint64>& histogram, double p) {
  quint64 total = 0;
  for (quint64 n : histogram) total += n;
  quint64 seen = 0;
  for (std::size_t ms = 0; ms < histogram.size(); ++ms) {
    seen += histogram[ms];
    if (double(seen) >= p * double(total)) return double(ms) + 1;  // upper edge of the bin
  }
  return double(histogram.size());
}

void BM_LinkGapsUnderLoad(benchmark::State& state) {
  app();
  const double seconds = double(state.range(0));
  const int busy = int(state.range(1));
  const std::string scenario = std::string(VISGRASP_RESOURCE_DIR) + "/scenarios/demo.yaml";
  std::vector<quint64> histogram(robot::SerialLink::kGapBins, 0);
  quint64 largest_us = 0, frames = 0;
  int runs = 0, grasped = 0;
  std::uint64_t watchdog_stops = 0;
  for (auto _ : state) {
    // The firmware is made in its thread, so its endpoint and physics timer live there too.
    QThread robot_thread;
    robot_thread.start();
    SimFirmware* firmware = nullptr;
    QString path;
    QObject in_robot_thread;
    in_robot_thread.moveToThread(&robot_thread);
    QMetaObject::invokeMethod(
        &in_robot_thread,
        [&] {
          firmware = new SimFirmware(loadScenario(scenario).world, robot::EndpointSettings{});
          firmware->endpoint().openPty(&path);
          firmware->start();
        },
        Qt::BlockingQueuedConnection);
    std::atomic<bool> loading{true};
    std::vector<std::thread> load;
    for (int i = 0; i < busy; ++i) {
      load.emplace_back([&] {
        volatile double x = 1;
        while (loading.load(std::memory_order_relaxed)) x = x * 1.0000001 + 1e-9;
      });
    }
    QElapsedTimer wall;
    wall.start();
    while (wall.elapsed() < seconds * 1000) {
      Engine engine;
      QString outcome;
      QObject::connect(&engine, &Engine::finished, [&](const QString& o) { outcome = o; });
      if (!engine.open(QString::fromStdString("sim:" + scenario), "serial:" + path)) {
        state.SkipWithError("cannot open the engine");
        break;
      }
      engine.runFor(std::min(40.0, seconds - wall.elapsed() * 1e-3 + 1));
      ++runs;
      grasped += outcome == "grasped";
      if (!outcome.isEmpty() && outcome != "grasped")
        std::fprintf(stderr, "run %d: %s\n", runs, qPrintable(outcome));
      const auto* serial = static_cast<const SerialRobot*>(engine.robot());
      const std::vector<quint64> h = serial->txGapHistogram();
      for (std::size_t i = 0; i < h.size(); ++i) histogram[i] += h[i], frames += h[i];
      largest_us = std::max<quint64>(largest_us, serial->linkStats().tx_gap_max_us);
      engine.close();
    }
    loading.store(false);
    for (auto& t : load) t.join();
    QMetaObject::invokeMethod(
        firmware,
        [&] {
          watchdog_stops = firmware->endpoint().stats().watchdog_stops;
          delete firmware;
        },
        Qt::BlockingQueuedConnection);
    robot_thread.quit();
    robot_thread.wait();
  }
  state.counters["gap_p50_ms"] = percentile(histogram, 0.50);
  state.counters["gap_p99_ms"] = percentile(histogram, 0.99);
  state.counters["gap_max_ms"] = double(largest_us) * 1e-3;
  state.counters["frames"] = double(frames);
  state.counters["runs"] = runs;
  state.counters["grasped"] = grasped;
  state.counters["robot_watchdog_stops"] = double(watchdog_stops);
}
// Args: seconds of runs, busy threads beside them (2: every core of the 2-core machine).
BENCHMARK(BM_LinkGapsUnderLoad)
    ->Name("LinkGaps")
    ->Args({60, 2})
    ->Args({600, 2})
    ->Iterations(1)
    ->Repetitions(1)
    ->Unit(benchmark::kSecond);

}  // namespace
}  // namespace visgrasp

int main(int argc, char** argv) {
  // Without a filter, only the short variant: the 10-minute one is asked for by name.
  bool filtered = false;
  for (int i = 1; i < argc; ++i)
    filtered |= std::string(argv[i]).rfind("--benchmark_filter", 0) == 0;
  benchmark::Initialize(&argc, argv);
  if (!filtered)
    benchmark::RunSpecifiedBenchmarks("LinkGaps/60/");
  else
    benchmark::RunSpecifiedBenchmarks();
  return 0;
}
