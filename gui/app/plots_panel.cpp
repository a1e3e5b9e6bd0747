#include "app/plots_panel.h"

#include <QAbstractAxis>
#include <QDir>
#include <QDoubleSpinBox>
#include <QGridLayout>
#include <QHBoxLayout>
#include <QLabel>
#include <QLegend>
#include <QLegendMarker>
#include <QScatterSeries>
#include <QMenu>
#include <QPushButton>
#include <QPointer>
#include <QScrollArea>
#include <QScrollBar>
#include <QToolButton>
#include <QVBoxLayout>

#include "app/dialogs.h"
#include "plot/run_figures.h"

namespace visgrasp::app {

namespace {
constexpr QSize kExportSize{960, 600};

// A chart's legend as rich text that wraps between entries (Qt's legend cuts names short in a
// narrow chart): each entry is the series' line or marker in its colour, then its name.
QString legendHtml(const QChart* chart) {
  QStringList entries;
  for (QLegendMarker* m : chart->legend()->markers()) {
    // (A marker's own visibility follows the hidden legend: the series' is what counts.)
    if (!m->series()->isVisible()) continue;
    QString symbol = QStringLiteral("━");
    QColor colour = Qt::black;
    if (auto* sc = qobject_cast<QScatterSeries*>(m->series())) {
      colour = sc->borderColor();
      const bool hollow = sc->brush().style() == Qt::NoBrush;
      switch (sc->markerShape()) {
        case QScatterSeries::MarkerShapeRectangle:
          symbol = hollow ? QStringLiteral("□") : QStringLiteral("■");
          break;
        case QScatterSeries::MarkerShapeRotatedRectangle:
          symbol = hollow ? QStringLiteral("◇") : QStringLiteral("◆");
          break;
        case QScatterSeries::MarkerShapeStar:
          symbol = QStringLiteral("★");
          break;
        default:
          symbol = hollow ? QStringLiteral("○") : QStringLiteral("●");
          break;
      }
    } else if (auto* line = qobject_cast<QXYSeries*>(m->series())) {
      colour = line->pen().color();
      const Qt::PenStyle st = line->pen().style();
      symbol = st == Qt::DashLine ? QStringLiteral("╍╍") : st == Qt::DotLine ? QStringLiteral("┈┈")
                                                                           : QStringLiteral("━━");
    }
    QString name = m->label().toHtmlEscaped();
    name.replace(' ', QStringLiteral("&nbsp;"));
    const QString entry = QStringLiteral("<span style=\"color:%1\">%2</span>&nbsp;%3")
                              .arg(colour.name(), symbol, name);
    if (!entries.contains(entry)) entries << entry;  // a path's segments of one behaviour
  }
  return entries.join(QStringLiteral("&nbsp;&nbsp; "));
}
}  // namespace

PlotsPanel::PlotsPanel(QWidget* parent) : QWidget(parent) {
  auto* layout = new QVBoxLayout(this);
  layout->setContentsMargins(0, 0, 0, 0);
  layout->setSpacing(2);
  // The buttons in one row, or two when the panel is narrow (layoutBar): the bar never makes
  // the plots wider than their charts need.
  head_ = new QWidget(this);
  tail_ = new QWidget(this);
  auto* bar = new QHBoxLayout(head_);
  bar->setContentsMargins(4, 2, 4, 0);
  auto* bar2 = new QHBoxLayout(tail_);
  bar2->setContentsMargins(4, 2, 4, 0);
  pause_ = new QToolButton(this);
  pause_->setText(tr("Pause plots"));
  pause_->setCheckable(true);
  pause_->setToolTip(tr("Freeze the plots; data keep being collected"));
  auto* follow = new QToolButton(this);
  follow->setText(tr("Reset zoom"));
  follow->setToolTip(
      tr("Axes follow the data again (drag a rectangle on a plot to zoom, right "
         "click to follow)"));
  auto* clear = new QToolButton(this);
  clear->setText(tr("Clear"));
  auto* exp = new QToolButton(this);
  exp->setText(tr("Export PNG"));
  exp->setPopupMode(QToolButton::InstantPopup);
  auto* menu = new QMenu(exp);
  exp->setMenu(menu);
  window_ = new QDoubleSpinBox(this);
  window_->setRange(0, 3600);
  window_->setDecimals(0);
  window_->setSingleStep(5);
  window_->setSuffix(tr(" s"));
  window_->setSpecialValueText(tr("whole run"));
  window_->setToolTip(tr("Rolling window of run time shown (0: the whole run)"));
  window_->setKeyboardTracking(false);
  bar->addWidget(pause_);
  bar->addWidget(follow);
  bar->addWidget(clear);
  bar->addStretch(1);
  bar2->addWidget(new QLabel(tr("Window"), this));
  bar2->addWidget(window_);
  bar2->addStretch(1);
  bar2->addWidget(exp);
  bar_ = new QGridLayout;
  bar_->setContentsMargins(0, 0, 0, 0);
  bar_->setSpacing(0);
  layout->addLayout(bar_);
  layoutBar();
  // While runs are compared: which, and the way back to the live run.
  compare_bar_ = new QWidget(this);
  compare_bar_->setObjectName("compare_bar");
  compare_bar_->setAttribute(Qt::WA_StyledBackground);
  compare_bar_->setStyleSheet("QWidget#compare_bar { background: #fff4d6; }");
  auto* cb = new QHBoxLayout(compare_bar_);
  cb->setContentsMargins(6, 2, 4, 2);
  compare_text_ = new QLabel(compare_bar_);
  compare_text_->setWordWrap(true);
  live_ = new QPushButton(tr("Back to live"), compare_bar_);
  live_->setToolTip(tr("The plots show the live run again"));
  cb->addWidget(compare_text_, 1);
  cb->addWidget(live_);
  compare_bar_->setVisible(false);
  layout->addWidget(compare_bar_);
  connect(live_, &QPushButton::clicked, this, &PlotsPanel::liveRequested);

  // The charts scroll when the panel is shorter than their minimum (a 1024x700 window).
  auto* scroll = new QScrollArea(this);
  scroll->setWidgetResizable(true);
  scroll->setFrameShape(QFrame::NoFrame);
  scroll->setHorizontalScrollBarPolicy(Qt::ScrollBarAlwaysOff);
  auto* charts = new QWidget(scroll);
  scroll->setWidget(charts);
  auto* grid = new QGridLayout(charts);
  grid->setContentsMargins(0, 0, 0, 0);
  grid->setSpacing(0);
  // Features and path (image and floor plane) on top, the time series below.
  const plot::ChartKind order[] = {plot::ChartKind::Features, plot::ChartKind::Path,
                                   plot::ChartKind::Error,    plot::ChartKind::Depth,
                                   plot::ChartKind::Joints,   plot::ChartKind::Velocities};
  int i = 0;
  for (plot::ChartKind kind : order) {
    auto* chart = new plot::TickChart(kind);
    chart->setMargins(QMargins(2, 2, 2, 2));
    QFont f = chart->titleFont();
    f.setPointSizeF(9);
    f.setBold(true);
    chart->setTitleFont(f);
    // Compact fonts: six charts share the panel.
    QFont small = chart->legend()->font();
    small.setPointSizeF(7.5);
    chart->legend()->setFont(small);
    for (QAbstractAxis* axis : chart->axes()) {
      axis->setLabelsFont(small);
      QFont t = small;
      t.setPointSizeF(7.5);
      axis->setTitleFont(t);
    }
    auto* cell = new QWidget(charts);
    auto* cv = new QVBoxLayout(cell);
    cv->setContentsMargins(0, 0, 0, 0);
    cv->setSpacing(0);
    auto* view = new plot::TickChartView(chart, cell);
    view->setMinimumSize(180, 140);
    cv->addWidget(view, 1);
    // The legend below the plot, wrapping: every name whole at any width (the PNG export
    // draws the chart's own legend, which has room at the figure's size).
    chart->legend()->hide();
    auto* legend = new QLabel(cell);
    legend->setObjectName(QStringLiteral("legend_%1").arg(plot::chartKindName(kind)));
    legend->setWordWrap(true);
    legend->setTextFormat(Qt::RichText);
    legend->setFont(small);
    legend->setContentsMargins(6, 0, 6, 3);
    legend->setText(legendHtml(chart));
    connect(chart, &plot::TickChart::replotted, legend, [chart, legend] {
      const QString html = legendHtml(chart);
      if (html != legend->text()) legend->setText(html);
    });
    cv->addWidget(legend);
    grid->addWidget(cell, i / 2, i % 2);
    charts_.push_back(chart);
    menu->addAction(plot::TickChart::defaultTitle(kind) + QStringLiteral("…"), this,
                    [this, chart] { exportOne(chart); });
    ++i;
  }
  menu->addSeparator();
  menu->addAction(tr("All plots into a folder…"), this, &PlotsPanel::askExportAll);
  // As wide as the charts' minimum: they scroll up and down, never cut at the side.
  scroll->setMinimumWidth(charts->minimumSizeHint().width() +
                          scroll->verticalScrollBar()->sizeHint().width());
  layout->addWidget(scroll, 1);

  connect(pause_, &QToolButton::toggled, this, &PlotsPanel::setPaused);
  connect(follow, &QToolButton::clicked, this, [this] {
    for (auto* c : charts_) c->setFollow(true);
  });
  connect(clear, &QToolButton::clicked, this, &PlotsPanel::clear);
  connect(window_, &QDoubleSpinBox::valueChanged, this, &PlotsPanel::setTimeWindow);
  setTimeWindow(20.0);
  feed_.setSingleShot(true);
  feed_.setInterval(kFeedMs);
  connect(&feed_, &QTimer::timeout, this,
          &PlotsPanel::flush);  // s: a rolling window keeps each replot's cost bounded
}

void PlotsPanel::layoutBar() {
  const bool one_row =
      width() >= head_->minimumSizeHint().width() + tail_->minimumSizeHint().width();
  if (bar_->count() == 2 && one_row_ == one_row) return;
  one_row_ = one_row;
  bar_->removeWidget(head_);
  bar_->removeWidget(tail_);
  bar_->addWidget(head_, 0, 0);
  bar_->addWidget(tail_, one_row ? 0 : 1, one_row ? 1 : 0);
}

void PlotsPanel::resizeEvent(QResizeEvent* e) {
  QWidget::resizeEvent(e);
  layoutBar();
}

void PlotsPanel::append(const TickRecord& r) {
  pending_.push_back(r);
  if (!feed_.isActive()) feed_.start();
}

void PlotsPanel::flush() {
  feed_.stop();
  for (const TickRecord& r : pending_)
    for (auto* c : charts_) c->append(r);
  pending_.clear();
}

void PlotsPanel::clear() {
  feed_.stop();
  pending_.clear();
  for (auto* c : charts_) c->clear();
}

void PlotsPanel::setRecords(const std::vector<TickRecord>& ticks) {
  feed_.stop();
  pending_.clear();
  for (auto* c : charts_) c->setRecords(ticks);
}

void PlotsPanel::setPaused(bool paused) {
  for (auto* c : charts_) c->setPaused(paused);
  QSignalBlocker b(pause_);
  pause_->setChecked(paused);
}

bool PlotsPanel::paused() const {
  return pause_->isChecked();
}

void PlotsPanel::setTimeWindow(double seconds) {
  for (auto* c : charts_) {
    // The image-plane and floor-plane charts keep the whole run (a trajectory, not a series).
    if (c->kind() == plot::ChartKind::Features || c->kind() == plot::ChartKind::Path) continue;
    c->setTimeWindow(seconds);
  }
  QSignalBlocker b(window_);
  window_->setValue(seconds);
}

double PlotsPanel::timeWindow() const {
  return window_->value();
}

void PlotsPanel::setImageSize(QSize size) {
  chart(plot::ChartKind::Features)->setImageSize(size);
}

void PlotsPanel::setTarget(std::optional<QPointF> target_xz) {
  chart(plot::ChartKind::Path)->setTarget(target_xz);
}

void PlotsPanel::compare(const std::vector<plot::OverlayRun>& runs) {
  flush();
  QStringList names;
  for (const plot::OverlayRun& r : runs) names << r.label;
  const QString compared = names.join(QStringLiteral(", "));
  if (compared == compared_) return;
  compared_ = compared;
  for (auto* c : charts_) c->setOverlay(runs);
  compare_text_->setText(
      tr("Comparing %1 (time from each run's start; the image and path plots show the live run)")
          .arg(compared));
  compare_bar_->setVisible(!runs.empty());
}

plot::TickChart* PlotsPanel::chart(plot::ChartKind kind) const {
  for (auto* c : charts_)
    if (c->kind() == kind) return c;
  return nullptr;
}

void PlotsPanel::exportOne(plot::TickChart* chart) {
  flush();
  const QString name = QString::fromLatin1(plot::chartKindName(chart->kind())) + ".png";
  QPointer<plot::TickChart> target(chart);
  askPath(this, PathKind::SaveFile, tr("Export plot"), name, tr("PNG images (*.png)"),
          [this, target](const QString& path) {
            QString error;
            if (target && !plot::saveChartPng(target, path, kExportSize, &error))
              tell(this, QMessageBox::Warning, tr("Export plot"), error);
          });
}

void PlotsPanel::askExportAll() {
  // A new folder may be typed: it is created.
  askPath(this, PathKind::NewFolder, tr("Export plots"), QDir::home().filePath("visgrasp-plots"),
          {}, [this](const QString& dir) {
            QString error;
            if (exportAll(dir, &error))
              emit exported(tr("%1 plots written into %2").arg(charts_.size()).arg(dir), false);
            else
              emit exported(error, true);
          });
}

bool PlotsPanel::exportAll(const QString& dir, QString* error) {
  flush();
  if (!QDir().mkpath(dir)) {
    if (error) *error = tr("cannot create the folder %1").arg(dir);
    return false;
  }
  for (auto* c : charts_) {
    const QString path =
        QDir(dir).filePath(QString::fromLatin1(plot::chartKindName(c->kind())) + ".png");
    if (!plot::saveChartPng(c, path, kExportSize, error)) return false;
  }
  return true;
}

}  // namespace visgrasp::app
