#include "plot/video_view.h"

#include <QCoreApplication>
#include <QKeyEvent>
#include <QMouseEvent>
#include <QPainter>
#include <QPainterPath>
#include <algorithm>
#include <cmath>
#include <opencv2/core.hpp>

#include "plot/tick_chart.h"

namespace visgrasp::plot {

namespace {

constexpr double kDragThreshold = 4.0;  // widget px the pointer must travel to start a drag

// Overlay colours: bright enough on grey frames, matching the chart's corner colours in hue.
const QColor kFarTl(0, 170, 255), kFarBr(255, 70, 70), kNearTl(70, 230, 70), kNearBr(210, 110, 255),
    kCandidate(255, 220, 0), kErrorVector(255, 255, 255);

bool finite2(double a, double b) {
  return std::isfinite(a) && std::isfinite(b);
}

}  // namespace

QImage matToQImage(const cv::Mat& mat) {
  if (mat.empty() || mat.depth() != CV_8U || mat.dims != 2) return {};
  QImage::Format format;
  switch (mat.channels()) {
    case 1:
      format = QImage::Format_Grayscale8;
      break;
    case 3:
      format = QImage::Format_BGR888;
      break;
    case 4:
      format = QImage::Format_ARGB32;
      break;  // B G R A bytes on little-endian machines
    default:
      return {};
  }
  // A second header on the same buffer keeps the pixels alive as long as the QImage needs them.
  auto* keep = new cv::Mat(mat);
  return QImage(
      static_cast<const uchar*>(keep->data), keep->cols, keep->rows, qsizetype(keep->step[0]),
      format, [](void* m) { delete static_cast<cv::Mat*>(m); }, keep);
}

VideoOverlay VideoOverlay::fromTick(const TickRecord& r) {
  VideoOverlay o;
  if (r.far_found) o.far = r.far;
  if (r.near_found) o.near = r.near;
  const int set = featureSetUsed(r);
  if (set == 0) o.desired_far = r.desired;
  if (set == 1) o.desired_near = r.desired;
  if (r.depth_est.allFinite()) o.depth = r.depth_est.mean();
  o.behavior = QCoreApplication::translate("visgrasp::events", behaviorName(r.behavior));
  o.status = QCoreApplication::translate("visgrasp::status", statusText(r.status));
  return o;
}

VideoView::VideoView(QWidget* parent) : QWidget(parent) {
  setMouseTracking(true);
  setFocusPolicy(Qt::StrongFocus);
  setSizePolicy(QSizePolicy::Expanding, QSizePolicy::Expanding);
  setAttribute(Qt::WA_OpaquePaintEvent);
}

void VideoView::setFrame(const QImage& frame) {
  frame_ = frame;
  update();
}

void VideoView::setOverlay(const VideoOverlay& overlay) {
  overlay_ = overlay;
  update();
}

void VideoView::setLayers(Layers layers) {
  layers_ = layers;
  update();
}

void VideoView::setLayerVisible(Layer layer, bool visible) {
  layers_.setFlag(layer, visible);
  update();
}

void VideoView::beginPick(FeatureSet which) {
  picking_ = which;
  first_corner_.reset();
  press_.reset();
  drag_to_.reset();
  setFocus(Qt::OtherFocusReason);
  emit pickingChanged(true);
  update();
}

void VideoView::cancelPick() {
  const bool was = picking_.has_value();
  picking_.reset();
  first_corner_.reset();
  press_.reset();
  drag_to_.reset();
  if (was) emit pickingChanged(false);
  update();
}

QRectF VideoView::imageRect() const {
  if (frame_.isNull() || width() <= 0 || height() <= 0) return {};
  const double s = std::min(double(width()) / frame_.width(), double(height()) / frame_.height());
  const double w = frame_.width() * s, h = frame_.height() * s;
  return {(width() - w) / 2.0, (height() - h) / 2.0, w, h};
}

std::optional<QPointF> VideoView::widgetToImage(const QPointF& widget) const {
  const QRectF r = imageRect();
  if (r.isEmpty()) return std::nullopt;
  if (widget.x() < r.left() || widget.x() >= r.right() || widget.y() < r.top() ||
      widget.y() >= r.bottom())
    return std::nullopt;
  const double s = r.width() / frame_.width();
  return QPointF((widget.x() - r.left()) / s - 0.5, (widget.y() - r.top()) / s - 0.5);
}

QPointF VideoView::imageToWidget(const QPointF& image) const {
  const QRectF r = imageRect();
  if (r.isEmpty()) return {};
  const double s = r.width() / frame_.width();
  return {r.left() + (image.x() + 0.5) * s, r.top() + (image.y() + 0.5) * s};
}

QPointF VideoView::clampToImage(const QPointF& widget) const {
  const QRectF r = imageRect();
  const double s = r.width() / frame_.width();
  const double u = (widget.x() - r.left()) / s - 0.5, v = (widget.y() - r.top()) / s - 0.5;
  return {std::clamp(u, -0.5, frame_.width() - 0.5), std::clamp(v, -0.5, frame_.height() - 0.5)};
}

std::optional<int> VideoView::greyAt(QPoint pixel) const {
  if (frame_.isNull() || !frame_.rect().contains(pixel)) return std::nullopt;
  if (frame_.format() == QImage::Format_Grayscale8)
    return int(frame_.constScanLine(pixel.y())[pixel.x()]);
  return qGray(frame_.pixel(pixel));
}

void VideoView::updateCursor(const QPointF& widget) {
  const std::optional<QPointF> img = widgetToImage(widget);
  if (!img) {
    if (hover_) {
      hover_.reset();
      emit cursorLeftImage();
      update();
    }
    return;
  }
  hover_ = img;
  const QPoint px(int(std::lround(img->x())), int(std::lround(img->y())));
  const QPoint clamped(std::clamp(px.x(), 0, frame_.width() - 1),
                       std::clamp(px.y(), 0, frame_.height() - 1));
  emit cursorPixel(clamped, greyAt(clamped).value_or(-1));
  update();
}

void VideoView::mousePressEvent(QMouseEvent* e) {
  if (e->button() != Qt::LeftButton || !picking_) return QWidget::mousePressEvent(e);
  press_ = widgetToImage(e->position());  // nullopt in the letterbox bars: ignored
  press_widget_ = e->position();
  drag_to_.reset();
  e->accept();
}

void VideoView::mouseMoveEvent(QMouseEvent* e) {
  updateCursor(e->position());
  if (picking_ && press_ && (e->buttons() & Qt::LeftButton)) {
    const QPointF d = e->position() - press_widget_;
    if (drag_to_ || std::hypot(d.x(), d.y()) >= kDragThreshold) {
      drag_to_ = clampToImage(e->position());
      update();
    }
  }
}

void VideoView::mouseReleaseEvent(QMouseEvent* e) {
  if (e->button() != Qt::LeftButton || !picking_) return QWidget::mouseReleaseEvent(e);
  e->accept();
  if (!press_) return;  // pressed in a letterbox bar
  const QPointF pressed = *press_;
  press_.reset();
  const QPointF d = e->position() - press_widget_;
  if (drag_to_ || std::hypot(d.x(), d.y()) >= kDragThreshold) {  // a dragged rectangle
    drag_to_.reset();
    finishPick(pressed, clampToImage(e->position()));
    return;
  }
  if (!first_corner_) {  // a click: the first corner, then the second
    first_corner_ = pressed;
    update();
    return;
  }
  finishPick(*first_corner_, pressed);
}

void VideoView::finishPick(const QPointF& a, const QPointF& b) {
  const QRectF rect = QRectF(a, b).normalized();
  if (rect.width() <= 0.0 || rect.height() <= 0.0) {  // a line or a point: try again
    first_corner_.reset();
    update();
    return;
  }
  const FeatureSet which = *picking_;
  cancelPick();
  emit desiredPicked(rect, which);
}

void VideoView::leaveEvent(QEvent* e) {
  if (hover_) {
    hover_.reset();
    emit cursorLeftImage();
    update();
  }
  QWidget::leaveEvent(e);
}

void VideoView::keyPressEvent(QKeyEvent* e) {
  if (e->key() == Qt::Key_Escape && picking_) {
    cancelPick();
    e->accept();
    return;
  }
  QWidget::keyPressEvent(e);
}

void VideoView::drawFeatures(QPainter& p, const Eigen::Vector4d& f, const QColor& tl,
                             const QColor& br, bool square) const {
  for (int i = 0; i < 2; ++i) {
    if (!finite2(f[2 * i], f[2 * i + 1])) continue;
    const QPointF c = imageToWidget({f[2 * i], f[2 * i + 1]});
    p.setPen(QPen(i == 0 ? tl : br, 2.0));
    p.setBrush(Qt::NoBrush);
    if (square) {
      p.drawRect(QRectF(c - QPointF(7, 7), QSizeF(14, 14)));
    } else {
      p.drawEllipse(c, 5.0, 5.0);
      p.drawPoint(c);
    }
  }
  if (!square && f.allFinite()) {  // the target's outline between the corners
    p.setPen(QPen(QColor(255, 255, 255, 110), 1.0, Qt::DashLine));
    p.drawRect(QRectF(imageToWidget({f[0], f[1]}), imageToWidget({f[2], f[3]})));
  }
}

void VideoView::drawErrorVectors(QPainter& p, const Eigen::Vector4d& f,
                                 const Eigen::Vector4d& d) const {
  for (int i = 0; i < 2; ++i) {
    if (!finite2(f[2 * i], f[2 * i + 1]) || !finite2(d[2 * i], d[2 * i + 1])) continue;
    const QPointF a = imageToWidget({f[2 * i], f[2 * i + 1]});
    const QPointF b = imageToWidget({d[2 * i], d[2 * i + 1]});
    const QPointF ab = b - a;
    const double len = std::hypot(ab.x(), ab.y());
    p.setPen(QPen(kErrorVector, 1.5));
    p.drawLine(a, b);
    if (len < 6.0) continue;
    const QPointF u = ab / len, n(-u.y(), u.x());
    const double head = std::min(9.0, 0.4 * len);
    QPainterPath arrow;
    arrow.moveTo(b);
    arrow.lineTo(b - u * head + n * head * 0.45);
    arrow.lineTo(b - u * head - n * head * 0.45);
    arrow.closeSubpath();
    p.fillPath(arrow, kErrorVector);
  }
}

QRect VideoView::drawTextBox(QPainter& p, const QStringList& lines, Qt::Alignment corner,
                             const QRect& avoid) const {
  if (lines.isEmpty()) return {};
  const QFontMetrics fm(p.font());
  int w = 0;
  for (const QString& l : lines) w = std::max(w, fm.horizontalAdvance(l));
  const int pad = 6, h = fm.height() * int(lines.size()) + 2 * pad;
  const QRect area = rect().adjusted(8, 8, -8, -8);
  QRect box(0, 0, w + 2 * pad, h);
  box.moveLeft(corner & Qt::AlignRight ? area.right() - box.width() : area.left());
  if (corner & Qt::AlignHCenter) box.moveLeft(area.center().x() - box.width() / 2);
  box.moveTop(corner & Qt::AlignBottom ? area.bottom() - box.height() : area.top());
  if (box.intersects(avoid)) box.moveTop(avoid.bottom() + 6);  // below the box it would cover
  p.setPen(Qt::NoPen);
  p.setBrush(QColor(0, 0, 0, 170));
  p.drawRoundedRect(box, 4, 4);
  p.setPen(Qt::white);
  for (int i = 0; i < lines.size(); ++i)
    p.drawText(box.left() + pad, box.top() + pad + fm.ascent() + i * fm.height(), lines[i]);
  return box;
}

void VideoView::setPlaceholder(const QString& text) {
  if (text == placeholder_) return;
  placeholder_ = text;
  if (frame_.isNull()) update();
}

void VideoView::paintEvent(QPaintEvent*) {
  QPainter p(this);
  p.fillRect(rect(), QColor(32, 32, 32));  // letterbox bars
  QFont f = font();
  f.setPointSizeF(std::max(8.0, f.pointSizeF()));
  p.setFont(f);
  if (frame_.isNull()) {
    QFont big = f;
    big.setPointSizeF(f.pointSizeF() * 1.4);
    p.setFont(big);
    p.setPen(QColor(225, 225, 225));
    p.drawText(rect().adjusted(12, 12, -12, -12), Qt::AlignCenter | Qt::TextWordWrap,
               placeholder_.isEmpty() ? tr("No video") : placeholder_);
    return;
  }
  const QRectF target = imageRect();
  // Smooth when shrinking; nearest when enlarging a lot, so single pixels stay visible.
  p.setRenderHint(QPainter::SmoothPixmapTransform, target.width() < 3.0 * frame_.width());
  p.drawImage(target, frame_);
  p.setRenderHint(QPainter::Antialiasing);
  p.setClipRect(target);

  if (layers_ & Candidates) {
    p.setPen(QPen(kCandidate, 1.5));
    for (const QPointF& c : overlay_.candidates) {
      if (!finite2(c.x(), c.y())) continue;
      const QPointF w = imageToWidget(c);
      p.drawLine(w - QPointF(4, 0), w + QPointF(4, 0));
      p.drawLine(w - QPointF(0, 4), w + QPointF(0, 4));
    }
  }
  if (layers_ & ErrorVectors) {
    drawErrorVectors(p, overlay_.far, overlay_.desired_far);
    drawErrorVectors(p, overlay_.near, overlay_.desired_near);
  }
  if (layers_ & DesiredFeatures) {
    drawFeatures(p, overlay_.desired_far, kFarTl, kFarBr, true);
    drawFeatures(p, overlay_.desired_near, kNearTl, kNearBr, true);
  }
  if (layers_ & FarFeatures) drawFeatures(p, overlay_.far, kFarTl, kFarBr, false);
  if (layers_ & NearFeatures) drawFeatures(p, overlay_.near, kNearTl, kNearBr, false);

  // Picking: the first corner, and the rectangle being dragged or about to be clicked.
  if (picking_) {
    const QColor c = *picking_ == FeatureSet::Far ? kFarTl : kNearTl;
    p.setPen(QPen(c, 1.5, Qt::DashLine));
    p.setBrush(Qt::NoBrush);
    if (press_ && drag_to_)
      p.drawRect(QRectF(imageToWidget(*press_), imageToWidget(*drag_to_)).normalized());
    if (first_corner_) {
      const QPointF a = imageToWidget(*first_corner_);
      p.drawRect(QRectF(a - QPointF(6, 6), QSizeF(12, 12)));
      if (hover_) p.drawRect(QRectF(a, imageToWidget(*hover_)).normalized());
    }
  }
  p.setClipping(false);

  QRect info;
  if (layers_ & InfoText) {
    QStringList lines;
    if (overlay_.detected_id >= 0) lines << tr("target ID %1").arg(overlay_.detected_id);
    if (std::isfinite(overlay_.depth))
      lines << tr("depth %1 m (estimated)").arg(overlay_.depth, 0, 'f', 3);
    if (!overlay_.behavior.isEmpty()) lines << tr("behaviour: %1").arg(overlay_.behavior);
    if (!overlay_.status.isEmpty()) lines << tr("status: %1").arg(overlay_.status);
    info = drawTextBox(p, lines, Qt::AlignTop | Qt::AlignLeft);
  }
  if ((layers_ & CursorReadout) && hover_) {
    const QPoint px(std::clamp(int(std::lround(hover_->x())), 0, frame_.width() - 1),
                    std::clamp(int(std::lround(hover_->y())), 0, frame_.height() - 1));
    QString text = tr("u %1  v %2  grey %3").arg(px.x()).arg(px.y()).arg(greyAt(px).value_or(-1));
    if (!frame_.isGrayscale()) {
      const QColor c = frame_.pixelColor(px);
      text += tr("  RGB %1 %2 %3").arg(c.red()).arg(c.green()).arg(c.blue());
    }
    drawTextBox(p, {text}, Qt::AlignBottom | Qt::AlignLeft);
  }
  if (picking_) {
    const QString set = *picking_ == FeatureSet::Far ? tr("far") : tr("near");
    drawTextBox(p,
                {first_corner_ ? tr("Click the bottom-right corner of the %1 target").arg(set)
                               : tr("Click the top-left corner of the %1 target, or drag a "
                                    "rectangle (Esc cancels)")
                                     .arg(set)},
                Qt::AlignTop | Qt::AlignRight, info);
  }
}

}  // namespace visgrasp::plot
