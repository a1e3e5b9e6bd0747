#include "app/run_list.h"

#include <QFile>
#include <QFileInfo>
#include <QHBoxLayout>
#include <QHeaderView>
#include <QIcon>
#include <QLabel>
#include <QPixmap>
#include <QPushButton>
#include <QTableWidget>
#include <QTextStream>
#include <QVBoxLayout>
#include <algorithm>
#include <iterator>

#include "app/dialogs.h"
#include "app/profile.h"

namespace visgrasp::app {

namespace {
constexpr double kRadToDeg = 180.0 / M_PI;

QString number(double v, int decimals) {
  return std::isfinite(v) ? QString::number(v, 'f', decimals) : QStringLiteral("–");
}

bool tuned(const std::string& name) {
  for (const std::string& p : profilePrefixes())
    if (name.compare(0, p.size(), p) == 0) return true;
  return false;
}
}  // namespace

void RunSummary::add(const TickRecord& r) {
  curve.push_back(r);
  if (curve.size() > kCurveTicks) {
    std::vector<TickRecord> kept;
    kept.reserve(kCurveTicks / 2 + 1);
    for (size_t i = 0; i < curve.size(); ++i)
      if (i % 2 == 0 || i + 1 == curve.size()) kept.push_back(curve[i]);
    curve.swap(kept);
  }
  ++ticks;
  last_time = r.time;
  if (std::isfinite(r.error_norm1)) final_error = r.error_norm1;
  if (!r.far_found && !r.near_found) ++lost_frames;
  const double d = r.arm.tilt() - r.tilt_desired;
  if (!std::isfinite(d)) return;
  const int side = d > 0 ? 1 : d < 0 ? -1 : 0;
  if (start_side_ == 0) start_side_ = side;
  if (start_side_ != 0 && side == -start_side_) crossed_ = true;
  if (crossed_ && side == -start_side_) overshoot = std::max(overshoot, std::abs(d) * kRadToDeg);
}

RunList::RunList(QWidget* parent) : QWidget(parent) {
  auto* v = new QVBoxLayout(this);
  v->setContentsMargins(2, 2, 2, 2);
  table_ = new QTableWidget(0, 8, this);
  table_->setHorizontalHeaderLabels({tr("Run"), tr("Source"), tr("Gains changed"), tr("Outcome"),
                                     tr("Time to grasp (s)"), tr("Tilt overshoot (°)"),
                                     tr("Final error (px)"), tr("Frames without target")});
  table_->setSelectionBehavior(QAbstractItemView::SelectRows);
  table_->setSelectionMode(QAbstractItemView::ExtendedSelection);
  table_->setEditTriggers(QAbstractItemView::NoEditTriggers);
  table_->horizontalHeader()->setStretchLastSection(true);
  table_->verticalHeader()->setVisible(false);
  v->addWidget(table_, 1);
  auto* h = new QHBoxLayout;
  rerun_ = new QPushButton(tr("Re-run on this recording with the current gains"), this);
  rerun_->setEnabled(false);
  auto* csv = new QPushButton(tr("Export CSV…"), this);
  h->addWidget(rerun_);
  auto* hint = new QLabel(tr("Select two or more runs (Ctrl+click) to compare their curves in "
                             "the plots."),
                          this);
  hint->setWordWrap(true);
  hint->setStyleSheet("color: #555;");
  h->addWidget(hint, 1);
  h->addWidget(csv);
  v->addLayout(h);
  connect(table_, &QTableWidget::itemSelectionChanged, this, &RunList::selectionChanged);
  connect(rerun_, &QPushButton::clicked, this, [this] {
    const int row = table_->currentRow();
    if (row >= 0 && row < int(runs_.size())) emit rerunRequested(runs_[size_t(row)].recording);
  });
  connect(csv, &QPushButton::clicked, this, [this] {
    askPath(this, PathKind::SaveFile, tr("Export the run list"), QStringLiteral("runs.csv"),
            tr("CSV files (*.csv)"), [this](const QString& path) {
              QString error;
              if (exportCsv(path, &error))
                emit message(tr("run list written to %1").arg(path), false);
              else
                emit message(error, true);
            });
  });
}

void RunList::add(RunSummary run) {
  QStringList changes;
  if (!runs_.empty()) {
    const ParamSet& before = runs_.back().params;
    for (const ParamDef& d : paramTable()) {
      if (!tuned(d.name) || before.get(d.name) == run.params.get(d.name)) continue;
      changes << QStringLiteral("%1 %2 → %3")
                     .arg(QString::fromStdString(d.name))
                     .arg(before.get(d.name), 0, 'g', 4)
                     .arg(run.params.get(d.name), 0, 'g', 4);
    }
  }
  run.gains = changes.join(QStringLiteral(", "));
  const int row = table_->rowCount();
  table_->insertRow(row);
  const QString source = run.source.startsWith("sim:") || run.source.startsWith("run:")
                             ? run.source.left(4) + QFileInfo(run.source.mid(4)).fileName()
                             : run.source;
  const QStringList cells = {QString::number(row + 1),
                             source,
                             run.gains.isEmpty() ? (row == 0 ? tr("(first)") : tr("none"))
                                                 : run.gains,
                             run.outcome.isEmpty() ? tr("ended") : run.outcome,
                             number(run.grasp_time, 2),
                             number(run.overshoot, 1),
                             number(run.final_error, 1),
                             QString::number(run.lost_frames)};
  for (int c = 0; c < cells.size(); ++c) table_->setItem(row, c, new QTableWidgetItem(cells[c]));
  // The run's colour, as its curves have it when compared.
  QPixmap swatch(12, 12);
  swatch.fill(colour(size_t(row)));
  table_->item(row, 0)->setIcon(QIcon(swatch));
  runs_.push_back(std::move(run));
  if (runs_.size() > kCurveRuns) {
    std::vector<TickRecord>& old = runs_[runs_.size() - kCurveRuns - 1].curve;
    old.clear();
    old.shrink_to_fit();
  }
}

QColor RunList::colour(size_t index) {
  // Tableau's ten: distinct on white, in the order the plots use them.
  static const QColor kColours[] = {{31, 119, 180}, {255, 127, 14}, {44, 160, 44}, {214, 39, 40},
                                    {148, 103, 189}, {140, 86, 75}, {227, 119, 194},
                                    {127, 127, 127}, {188, 189, 34}, {23, 190, 207}};
  return kColours[index % std::size(kColours)];
}

std::vector<size_t> RunList::compared() const {
  std::vector<size_t> rows;
  for (const QModelIndex& i : table_->selectionModel()->selectedRows())
    if (size_t(i.row()) < runs_.size() && !runs_[size_t(i.row())].curve.empty())
      rows.push_back(size_t(i.row()));
  std::sort(rows.begin(), rows.end());
  return rows;
}

void RunList::clearComparison() {
  table_->clearSelection();
}

void RunList::selectionChanged() {
  const int row = table_->currentRow();
  rerun_->setEnabled(row >= 0 && row < int(runs_.size()) &&
                     !runs_[size_t(row)].recording.isEmpty());
  emit comparisonChanged();
}

bool RunList::exportCsv(const QString& path, QString* error) const {
  QFile f(path);
  if (!f.open(QIODevice::WriteOnly | QIODevice::Text)) {
    *error = tr("cannot write %1 (%2)").arg(path, f.errorString());
    return false;
  }
  QTextStream out(&f);
  auto quote = [](QString s) { return '"' + s.replace('"', "\"\"") + '"'; };
  out << "run,source,recording,gains_changed,outcome,time_to_grasp_s,tilt_overshoot_deg,"
         "final_error_px,frames_without_target,ticks\n";
  for (size_t i = 0; i < runs_.size(); ++i) {
    const RunSummary& r = runs_[i];
    out << (i + 1) << ',' << quote(r.source) << ',' << quote(r.recording) << ',' << quote(r.gains)
        << ',' << quote(r.outcome) << ',' << (std::isfinite(r.grasp_time) ? QString::number(r.grasp_time) : QString())
        << ',' << r.overshoot << ',' << (std::isfinite(r.final_error) ? QString::number(r.final_error) : QString())
        << ',' << r.lost_frames << ',' << r.ticks << '\n';
  }
  out.flush();
  if (f.error() != QFile::NoError) {
    *error = tr("cannot write %1 (%2)").arg(path, f.errorString());
    return false;
  }
  return true;
}

}  // namespace visgrasp::app
