#pragma once
// The desired features of both behaviours: pick them on the image (two clicks or a dragged
// rectangle), capture the current detection, or clear them; the camera tilt at capture is kept
// with each set. Every change is emitted for Engine::setDesired.
#include <QWidget>

#include "behavior/arbiter.h"
#include "plot/video_view.h"
#include "runtime/engine.h"

class QLabel;
class QPushButton;

namespace visgrasp::app {

class DesiredPanel : public QWidget {
  Q_OBJECT

 public:
  using FeatureSet = plot::VideoView::FeatureSet;
  explicit DesiredPanel(plot::VideoView* view, QWidget* parent = nullptr);

  const DesiredFeatures& desired() const { return desired_; }
  // Shows `d` without emitting (the engine's desired features at open).
  void show(const DesiredFeatures& d);
  // Sets and emits.
  void set(const DesiredFeatures& d);
  // The newest snapshot, for captures and the tilt stored with a pick.
  void setSnapshot(SnapshotPtr s) { snapshot_ = std::move(s); }
  // Captures the current detection of a set; false (and a message) when it was not detected.
  bool capture(FeatureSet which);

 signals:
  void desiredEdited(const visgrasp::DesiredFeatures& desired);
  void message(const QString& text, bool error);

 protected:
  void resizeEvent(QResizeEvent* e) override;  // the hint shows only where there is room

 private:
  void picked(QRectF rect, FeatureSet which);
  void refresh();
  double currentTilt() const;

  plot::VideoView* view_;
  DesiredFeatures desired_;
  SnapshotPtr snapshot_;
  QLabel* far_text_ = nullptr;
  QLabel* near_text_ = nullptr;
  QLabel* hint_ = nullptr;
  QList<QWidget*> sets_;  // the far and near group boxes
  QPushButton* pick_far_ = nullptr;
  QPushButton* pick_near_ = nullptr;
};

}  // namespace visgrasp::app
