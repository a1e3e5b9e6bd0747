#pragma once
// The status bar's read-outs, all from the tick snapshots: camera frame rate, engine tick rate,
// latency (median and 95th percentile over the last ticks), robot link state, recording,
// condition number, behaviour and e-stop.
#include <QElapsedTimer>
#include <QObject>
#include <QTimer>
#include <deque>

#include "runtime/engine.h"

class QLabel;
class QStatusBar;

namespace visgrasp::app {

// Median and 95th percentile of a window of samples (nearest rank).
struct LatencyStats {
  double median = 0, p95 = 0;
  int count = 0;
};
LatencyStats latencyStats(const std::deque<double>& samples);

class StatusPanel : public QObject {
  Q_OBJECT

 public:
  static constexpr int kLatencyWindow = 300;  // ticks (10 s at 30 Hz)

  explicit StatusPanel(QStatusBar* bar);

  // Every snapshot (for the latency window and the rates); cheap.
  void addSample(const EngineSnapshot& s);
  // Redraws the labels from the newest snapshot.
  void show(const EngineSnapshot& s);
  // The robot link as the window decides it (MainWindow::showLink), in its colour.
  void setLink(const QString& text, const QString& colour);
  enum class Recording { Off, Armed, On };
  void setRecording(Recording state, const QString& dir);
  QString recordingText() const;
  // "paused", "ended" beside the behaviour; empty: running.
  void setRunState(const QString& state);
  // No run to show (a source failed): `what` instead of the behaviour, no rates.
  void clearRun(const QString& what);
  QString behaviorText() const;
  // A run's outcome (Engine::finished): red when it failed, green otherwise; empty: none.
  void setOutcome(const QString& text, bool failed);
  const std::deque<double>& latencies() const { return latency_; }
  QString linkText() const;
  QLabel* outcomeLabel() const { return outcome_; }
  // Ticks per second and source frames per second (ticks + dropped frames) over the last two
  // seconds of wall time, measured here (0 until two snapshots were seen).
  double tickRate() const;
  double frameRate() const;
  QString rateText() const;

 private:
  QLabel* make(const QString& tip);
  void showRates();  // also every half second: rates fall to 0 when no tick comes

  QStatusBar* bar_;
  QLabel *behavior_, *outcome_, *fps_, *tick_, *latency_label_, *cond_, *link_, *rec_, *estop_;
  std::deque<double> latency_;
  QTimer rate_timer_;
  // (wall time s, tick, frames dropped) of the snapshots of the last two seconds: the rates.
  struct Seen {
    double wall;
    long tick, dropped;
  };
  std::deque<Seen> seen_;
  QElapsedTimer wall_;
  QString run_state_;
  QString behavior_text_;
  QString nothing_;  // shown instead of the behaviour when no run is (clearRun)
  long frames_dropped_ = 0;
};

}  // namespace visgrasp::app
