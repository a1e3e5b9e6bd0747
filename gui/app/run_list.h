#pragma once
// The runs made since the window opened, for comparing them while tuning (issue 17): per run
// the gains that differ from the run before, the outcome, the time to the grasp, the largest
// overshoot of the camera tilt past its goal, the final feature error and the frames without
// the target. Exported as CSV; a run with a recording can be re-run with the current gains.
#include <QColor>
#include <QWidget>
#include <cmath>
#include <vector>

#include "behavior/tick_record.h"
#include "config/params.h"

class QPushButton;
class QTableWidget;

namespace visgrasp::app {

// One run's figures, accumulated tick by tick, and its ticks for overlaying its curves on other
// runs' (bounded: beyond kCurveTicks every second one goes, so a long run keeps its whole
// length at a lower resolution).
struct RunSummary {
  static constexpr size_t kCurveTicks = 1500;
  QString source;       // the engine URI
  QString recording;    // its recording folder, if it was recorded
  ParamSet params;      // the values it ran with
  QString gains;        // the tuning values that differ from the run before ("far.k_v 0.5 → 0.8")
  QString outcome;      // empty while running or when it ended without one
  double grasp_time = NAN;   // s of run time at the outcome "grasped"
  double overshoot = 0.0;    // degrees: largest excursion of the tilt past its goal once crossed
  double final_error = NAN;  // px, ‖f_d − f‖₁ of the last tick with one
  long lost_frames = 0;      // ticks without the target detected
  long ticks = 0;
  double last_time = 0.0;
  std::vector<TickRecord> curve;  // the ticks (bounded); emptied for runs long past
  void add(const TickRecord& r);  // one tick of the run
 private:
  int start_side_ = 0;  // sign of tilt − goal at the first tick with both
  bool crossed_ = false;
};

class RunList : public QWidget {
  Q_OBJECT

 public:
  explicit RunList(QWidget* parent = nullptr);

  // Adds a finished run (its gains column is filled against the run before). The last kCurveRuns
  // runs keep their curves for comparing; older ones keep their row only.
  void add(RunSummary run);
  static constexpr size_t kCurveRuns = 20;
  // A run's colour in the table and in the plots' comparison.
  static QColor colour(size_t index);
  // The selected runs with curves, in table order (the plots overlay them when two or more).
  std::vector<size_t> compared() const;
  void clearComparison();  // back to the live run (the selection goes)
  const std::vector<RunSummary>& runs() const { return runs_; }
  QTableWidget* table() const { return table_; }
  // The table as CSV (a header line, one line per run); false with a message.
  bool exportCsv(const QString& path, QString* error) const;

 signals:
  // "Re-run on this recording with the current gains": the recording's folder.
  void rerunRequested(const QString& recording);
  void message(const QString& text, bool error);
  // The selection of runs to compare changed (compared()).
  void comparisonChanged();

 private:
  void selectionChanged();

  std::vector<RunSummary> runs_;
  QTableWidget* table_ = nullptr;
  QPushButton* rerun_ = nullptr;
};

}  // namespace visgrasp::app
