// The window's cost (issue 17): CPU of the GUI thread per second of the demo at real time, with
// every plot and overlay on, the window at 1600x1000 (offscreen platform: software rendering into
// the window's backing store, as under Xvfb). The engine ticks in its own thread and is not
// counted. Counters: core_share = GUI-thread CPU seconds per demo second (goal <= 0.15), rss_mb
// = resident memory after the iteration (flat: the charts keep a bounded history).
//   build/ci/bench/window_bench --benchmark_filter=PerDemoSecond --benchmark_repetitions=3
// BM_WindowMemoryOver30Minutes: the same window through 30 minutes of run time (54000 ticks, as
// fast as the machine ticks them; every tick taken and drawn by the window as at 30 Hz): one run
// of 30 minutes (arg 0: the charts fill to their bound), or the demo restarted at each outcome as
// a tuner does (arg 1: run list, reopened engine). Prints RSS every simulated minute; counters
// rss_mb_1min, rss_mb_5min, rss_mb_30min, growth_mb (30 min less 5 min).
//   nice -n 19 build/ci/bench/window_bench --benchmark_filter=Memory
#include <benchmark/benchmark.h>
#include <time.h>

#include <QApplication>
#include <QEventLoop>
#include <QFile>
#include <QTimer>

#include "app/main_window.h"
#include "app/plots_panel.h"
#include "app/source_dialog.h"
#include "plot/video_view.h"

namespace {

double threadCpuSeconds() {
  timespec ts{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
  return double(ts.tv_sec) + double(ts.tv_nsec) * 1e-9;
}

double rssMegabytes() {
  QFile f("/proc/self/statm");
  if (!f.open(QIODevice::ReadOnly)) return 0;
  const QList<QByteArray> v = f.readAll().split(' ');
  return v.size() > 1 ? v[1].toDouble() * 4096.0 / (1 << 20) : 0;
}

// Lets the GUI thread handle events (idle when there are none) for `ms`.
void runEventsFor(int ms) {
  QEventLoop loop;
  QTimer::singleShot(ms, &loop, &QEventLoop::quit);
  loop.exec();
}

void BM_WindowPerDemoSecond(benchmark::State& state) {
  visgrasp::app::WindowOptions o;
  o.source = "sim:" + visgrasp::app::demoScenario();
  o.robot = "sim";
  o.autostart = false;
  o.persist = false;
  o.pace = visgrasp::Pace::Fast;  // ticked here, at 30 Hz
  visgrasp::app::MainWindow w(o);
  w.resize(1600, 1000);
  w.show();
  while (!w.host().isOpen()) runEventsFor(20);
  auto* view = w.videoView();
  for (auto layer : {visgrasp::plot::VideoView::Candidates, visgrasp::plot::VideoView::FarFeatures,
                     visgrasp::plot::VideoView::NearFeatures,
                     visgrasp::plot::VideoView::DesiredFeatures,
                     visgrasp::plot::VideoView::ErrorVectors, visgrasp::plot::VideoView::InfoText,
                     visgrasp::plot::VideoView::CursorReadout})
    view->setLayerVisible(layer, true);
  runEventsFor(300);
  double cpu_total = 0, demo_seconds = 0;
  for (auto _ : state) {
    const double cpu0 = threadCpuSeconds();
    for (int i = 0; i < 30; ++i) {  // one second of the demo at its 30 Hz
      w.host().tickOnce();
      runEventsFor(33);
    }
    const double cpu = threadCpuSeconds() - cpu0;
    state.SetIterationTime(cpu);
    cpu_total += cpu;
    demo_seconds += 30 * 0.033;
  }
  state.counters["core_share"] = demo_seconds > 0 ? cpu_total / demo_seconds : 0;
  state.counters["rss_mb"] = rssMegabytes();
}
BENCHMARK(BM_WindowPerDemoSecond)->UseManualTime()->Iterations(10)->Unit(benchmark::kMillisecond);

void BM_WindowMemoryOver30Minutes(benchmark::State& state) {
  const bool restarts = state.range(0) != 0;
  visgrasp::app::WindowOptions o;
  o.source = "sim:" + visgrasp::app::demoScenario();
  o.robot = "sim";
  o.autostart = false;
  o.persist = false;
  o.pace = visgrasp::Pace::Fast;  // ticked here
  visgrasp::app::MainWindow w(o);
  w.resize(1600, 1000);
  w.show();
  while (!w.host().isOpen()) runEventsFor(20);
  for (auto layer : {visgrasp::plot::VideoView::Candidates, visgrasp::plot::VideoView::FarFeatures,
                     visgrasp::plot::VideoView::NearFeatures,
                     visgrasp::plot::VideoView::DesiredFeatures,
                     visgrasp::plot::VideoView::ErrorVectors, visgrasp::plot::VideoView::InfoText})
    w.videoView()->setLayerVisible(layer, true);
  w.plotsPanel()->setTimeWindow(0);  // the whole run: every point kept is drawn
  constexpr long kTicksPerMinute = 30 * 60;
  double rss1 = 0, rss5 = 0, rss30 = 0;
  long runs = 1;
  for (auto _ : state) {
    for (long minute = 1; minute <= 30; ++minute) {
      for (long i = 0; i < kTicksPerMinute; ++i) {
        if (restarts && w.runEnded()) {
          w.openSource(o.source, o.robot, false);  // Restart, paused: ticked here
          while (!w.host().isOpen()) QCoreApplication::processEvents(QEventLoop::WaitForMoreEvents, 5);
          ++runs;
        }
        w.host().tickOnce();
        w.host().sync();
        const auto s = w.engine()->latest();
        // The window takes every tick (as at 30 Hz), then its timers draw.
        while (s && (!w.shownSnapshot() || w.shownSnapshot()->tick < s->tick) &&
               s->run == w.host().currentRun())
          QCoreApplication::processEvents(QEventLoop::WaitForMoreEvents, 5);
        QCoreApplication::processEvents();
      }
      const double rss = rssMegabytes();
      std::fprintf(stderr, "%s minute %ld: rss %.1f MB, runs %ld\n",
                   restarts ? "restarts" : "one run", minute, rss, runs);
      if (minute == 1) rss1 = rss;
      if (minute == 5) rss5 = rss;
      if (minute == 30) rss30 = rss;
    }
  }
  state.counters["rss_mb_1min"] = rss1;
  state.counters["rss_mb_5min"] = rss5;
  state.counters["rss_mb_30min"] = rss30;
  state.counters["growth_mb"] = rss30 - rss5;
  state.counters["runs"] = double(runs);
}
BENCHMARK(BM_WindowMemoryOver30Minutes)
    ->Arg(0)
    ->Arg(1)
    ->Iterations(1)
    ->Unit(benchmark::kSecond);

}  // namespace

int main(int argc, char** argv) {
  if (qEnvironmentVariableIsEmpty("QT_QPA_PLATFORM")) qputenv("QT_QPA_PLATFORM", "offscreen");
  QApplication app(argc, argv);
  benchmark::Initialize(&argc, argv);
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
