#include "app/desired_panel.h"

#include <QGridLayout>
#include <QGroupBox>
#include <QLabel>
#include <QPushButton>
#include <QVBoxLayout>
#include <cmath>

namespace visgrasp::app {

DesiredPanel::DesiredPanel(plot::VideoView* view, QWidget* parent) : QWidget(parent), view_(view) {
  auto* layout = new QVBoxLayout(this);
  auto makeGroup = [&](const QString& title, FeatureSet which, QLabel** text, QPushButton** pick) {
    auto* box = new QGroupBox(title, this);
    auto* g = new QGridLayout(box);
    *text = new QLabel(box);
    (*text)->setTextInteractionFlags(Qt::TextSelectableByMouse);
    // Two plain lines that never wrap, and room for both even while not set: the dock is at
    // least as tall as they are (the tilt line is never cut off).
    (*text)->setTextFormat(Qt::PlainText);
    (*text)->setWordWrap(false);
    (*text)->setMinimumHeight(2 * (*text)->fontMetrics().lineSpacing() + 2);
    g->addWidget(*text, 0, 0, 1, 3);
    *pick = new QPushButton(tr("Pick on image"), box);
    (*pick)->setCheckable(true);
    (*pick)->setToolTip(
        tr("Click the top-left then the bottom-right corner on the video, or "
           "drag a rectangle"));
    auto* capture = new QPushButton(tr("Capture detection"), box);
    capture->setToolTip(
        tr("Use the features detected in the current frame, with the current "
           "camera tilt"));
    auto* clear = new QPushButton(tr("Clear"), box);
    g->addWidget(*pick, 1, 0);
    g->addWidget(capture, 1, 1);
    g->addWidget(clear, 1, 2);
    QPushButton* p = *pick;
    connect(p, &QPushButton::toggled, this, [this, which](bool on) {
      if (on)
        view_->beginPick(which);
      else if (view_->picking() == which)
        view_->cancelPick();
    });
    connect(capture, &QPushButton::clicked, this, [this, which] { this->capture(which); });
    connect(clear, &QPushButton::clicked, this, [this, which] {
      DesiredFeatures d = desired_;
      (which == FeatureSet::Far ? d.far : d.near).setConstant(NAN);
      set(d);
    });
    layout->addWidget(box);
    sets_ << box;
  };
  makeGroup(tr("Far (approach far)"), FeatureSet::Far, &far_text_, &pick_far_);
  makeGroup(tr("Near (approach near, grasp)"), FeatureSet::Near, &near_text_, &pick_near_);
  hint_ = new QLabel(
      tr("The target's top-left and bottom-right corners in the image when the robot is where "
         "it should stop; saved with the profile."),
      this);
  hint_->setWordWrap(true);
  hint_->setStyleSheet("color: palette(mid);");
  layout->addWidget(hint_);
  layout->addStretch(1);

  connect(view_, &plot::VideoView::desiredPicked, this, &DesiredPanel::picked);
  connect(view_, &plot::VideoView::pickingChanged, this, [this](bool active) {
    const auto which = view_->picking();
    QSignalBlocker a(pick_far_), b(pick_near_);
    pick_far_->setChecked(active && which == FeatureSet::Far);
    pick_near_->setChecked(active && which == FeatureSet::Near);
  });
  refresh();
}

double DesiredPanel::currentTilt() const {
  return snapshot_ ? snapshot_->record.arm.tilt() : 0.0;
}

void DesiredPanel::picked(QRectF rect, FeatureSet which) {
  DesiredFeatures d = desired_;
  Eigen::Vector4d f(rect.left(), rect.top(), rect.right(), rect.bottom());
  if (snapshot_ && !snapshot_->lens.none()) {
    // Picked on the frame's own pixels; the engine works in pinhole (undistorted) pixels.
    for (int i : {0, 2}) {
      const cv::Point2d p =
          vision::undistortPoint(snapshot_->camera, snapshot_->lens, {f[i], f[i + 1]});
      f[i] = p.x;
      f[i + 1] = p.y;
    }
  }
  if (which == FeatureSet::Far) {
    d.far = f;
    d.far_tilt = currentTilt();
  } else {
    d.near = f;
    d.near_tilt = currentTilt();
  }
  set(d);
}

bool DesiredPanel::capture(FeatureSet which) {
  const bool far = which == FeatureSet::Far;
  if (!snapshot_ || !(far ? snapshot_->record.far_found : snapshot_->record.near_found)) {
    emit message(far ? tr("Capture: no far features detected in the current frame")
                     : tr("Capture: no near features detected in the current frame"),
                 true);
    return false;
  }
  DesiredFeatures d = desired_;
  if (far) {
    d.far = snapshot_->record.far;
    d.far_tilt = currentTilt();
  } else {
    d.near = snapshot_->record.near;
    d.near_tilt = currentTilt();
  }
  set(d);
  return true;
}

void DesiredPanel::show(const DesiredFeatures& d) {
  desired_ = d;
  refresh();
}

void DesiredPanel::set(const DesiredFeatures& d) {
  desired_ = d;
  refresh();
  emit desiredEdited(desired_);
}

void DesiredPanel::resizeEvent(QResizeEvent* e) {
  QWidget::resizeEvent(e);
  // The hint only where the sets (their tilt line included) have their room and it fits whole.
  const QMargins m = layout()->contentsMargins();
  int needed = m.top() + m.bottom();
  for (QWidget* box : sets_) needed += box->minimumSizeHint().height() + layout()->spacing();
  needed += hint_->heightForWidth(width() - m.left() - m.right());
  hint_->setVisible(height() >= needed);
}

void DesiredPanel::refresh() {
  auto text = [](const Eigen::Vector4d& f, double tilt) {
    if (!f.allFinite()) return tr("not set");
    return tr("(%1, %2) – (%3, %4) px\ncamera tilt %5°")
        .arg(f[0], 0, 'f', 1)
        .arg(f[1], 0, 'f', 1)
        .arg(f[2], 0, 'f', 1)
        .arg(f[3], 0, 'f', 1)
        .arg(tilt * 180.0 / M_PI, 0, 'f', 1);
  };
  far_text_->setText(text(desired_.far, desired_.far_tilt));
  near_text_->setText(text(desired_.near, desired_.near_tilt));
}

}  // namespace visgrasp::app
