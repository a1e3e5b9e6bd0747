// The window's cost (issue 17): CPU of the GUI thread per second of the demo at real time, with
// every plot and overlay on, the window at 1600x1000 (offscreen platform: software rendering into
// the window's backing store, as under Xvfb). The engine ticks in its own thread and is not
// counted. Counters: core_share = GUI-thread CPU seconds per demo second (goal <= 0.15), rss_mb
// = resident memory after the iteration (flat: the charts keep a bounded history).
//   build/ci/bench/window_bench --benchmark_repetitions=3
#include <benchmark/benchmark.h>
#include <time.h>

#include <QApplication>
#include <QEventLoop>
#include <QFile>
#include <QTimer>

#include "app/main_window.h"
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

}  // namespace

int main(int argc, char** argv) {
  if (qEnvironmentVariableIsEmpty("QT_QPA_PLATFORM")) qputenv("QT_QPA_PLATFORM", "offscreen");
  QApplication app(argc, argv);
  benchmark::Initialize(&argc, argv);
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
