#include "plot/run_figures.h"

#include <QApplication>
#include <QCoreApplication>
#include <QDir>
#include <QGraphicsLayout>
#include <QGraphicsScene>
#include <QImage>
#include <QLegend>
#include <QPainter>
#include <memory>

#include "plot/tick_chart.h"

namespace visgrasp::plot {

namespace {

QString tr(const char* text) {
  return QCoreApplication::translate("visgrasp::plot", text);
}

void fail(QString* error, const QString& message) {
  if (error) *error = message;
}

// Lays the chart out at its new geometry: layout requests are posted events, and a refit of the
// axes (equal aspect) can change the label widths once more.
void settleLayout(QChart* chart) {
  for (int i = 0; i < 3; ++i) {
    if (chart->layout()) chart->layout()->activate();
    QCoreApplication::sendPostedEvents();
  }
}

}  // namespace

bool saveChartPng(QChart* chart, const QString& path, QSize size, QString* error) {
  if (!chart) return fail(error, tr("no chart to save to %1").arg(path)), false;
  if (size.width() <= 0 || size.height() <= 0 || size.width() > 20000 || size.height() > 20000)
    return fail(error,
                tr("bad figure size %1x%2 for %3").arg(size.width()).arg(size.height()).arg(path)),
           false;
  if (!qobject_cast<QApplication*>(QCoreApplication::instance()))
    return fail(error, tr("saving %1 needs a QApplication (use QT_QPA_PLATFORM=offscreen "
                          "when headless)")
                           .arg(path)),
           false;

  std::unique_ptr<QGraphicsScene> own_scene;
  QGraphicsScene* scene = chart->scene();
  const QRectF old_geometry = chart->geometry();
  if (!scene) {
    own_scene = std::make_unique<QGraphicsScene>();
    own_scene->addItem(chart);
    scene = own_scene.get();
  }
  // The window shows its legends below the plots; a figure has its own.
  const bool legend_shown = chart->legend()->isVisible();
  chart->legend()->setVisible(true);
  chart->setGeometry(QRectF(QPointF(0, 0), QSizeF(size)));
  settleLayout(chart);

  QImage image(size, QImage::Format_ARGB32_Premultiplied);
  image.fill(Qt::white);
  {
    QPainter painter(&image);
    painter.setRenderHint(QPainter::Antialiasing);
    painter.setRenderHint(QPainter::TextAntialiasing);
    scene->render(&painter, QRectF(QPointF(0, 0), QSizeF(size)), chart->sceneBoundingRect());
  }
  chart->legend()->setVisible(legend_shown);
  if (own_scene) {
    own_scene->removeItem(chart);  // the chart stays the caller's
  } else {
    chart->setGeometry(old_geometry);
  }
  if (!image.save(path, "PNG"))
    return fail(error, tr("cannot write %1").arg(QDir::toNativeSeparators(path))), false;
  return true;
}

bool writeRunFigures(const std::vector<TickRecord>& run, const RunFigureInfo& info,
                     const QString& dir, QString* error) {
  if (run.empty()) return fail(error, tr("no ticks in the run: no figures written")), false;
  if (!QDir().mkpath(dir))
    return fail(error, tr("cannot create the figure folder %1").arg(dir)), false;
  for (const ChartKind kind : kAllChartKinds) {
    TickChart chart(kind);
    chart.setImageSize(info.image_size);
    chart.setTarget(info.target_xz);
    if (!info.title.isEmpty())
      chart.setTitle(TickChart::defaultTitle(kind) + QStringLiteral(" — ") + info.title);
    chart.setRecords(run);
    QSize size = info.figure_size;
    if (kind == ChartKind::Features) {
      // Plot area close to the image's aspect ratio, plus room for title, axes and legend.
      const QSize im = info.image_size.isValid() ? info.image_size : QSize(640, 480);
      const int w = size.width();
      size = QSize(w, int((w - 90) * double(im.height()) / im.width()) + 170);
    } else if (kind == ChartKind::Path) {
      size = QSize(size.height() + 60, size.height() + 60);
    }
    const QString path = QDir(dir).filePath(QString::fromLatin1(chartKindName(kind)) + ".png");
    if (!saveChartPng(&chart, path, size, error)) return false;
  }
  return true;
}

}  // namespace visgrasp::plot
