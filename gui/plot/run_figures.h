#pragma once
// PNG figures of a run, drawn by the same TickChart code as the window's live plots.
//
// Needs a QApplication (Qt Charts are widgets): visgrasp-cli creates one before calling, and runs
// headless with QT_QPA_PLATFORM=offscreen (no display needed). Call from the GUI thread.
#include <QChart>
#include <QPointF>
#include <QSize>
#include <QString>
#include <optional>
#include <vector>

#include "behavior/tick_record.h"

namespace visgrasp::plot {

// What the figures need beyond the ticks.
struct RunFigureInfo {
  QSize image_size{640, 480};        // camera image size, px (feature chart axes)
  std::optional<QPointF> target_xz;  // target on the floor plane: x lateral, z forward, m
  QString title;                     // scenario or run name, appended to each chart title
  QSize figure_size{960, 600};       // PNG size of the time charts, px
};

// Renders a chart offscreen (its own QGraphicsScene, white background) at `size` and writes a
// PNG. A chart shown in a view is rendered at the requested size and given its geometry back.
// Returns false (and sets *error when given) if the size is empty or the file cannot be written.
bool saveChartPng(QChart* chart, const QString& path, QSize size, QString* error = nullptr);

// Writes features.png, velocities.png, path.png, joints.png, depth.png and error.png into dir
// (created when missing). False with a message naming the file or the problem on failure.
bool writeRunFigures(const std::vector<TickRecord>& run, const RunFigureInfo& info,
                     const QString& dir, QString* error);

}  // namespace visgrasp::plot
