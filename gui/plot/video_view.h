#pragma once
// The operator window's video: a frame scaled to the widget with its aspect ratio kept
// (letterboxed), switchable overlays of the tick, the pixel under the cursor, and picking the
// desired features by two clicks or a dragged rectangle, always in IMAGE pixels.
//
// Pixel coordinates follow the engine's convention: (0, 0) is the centre of the top-left pixel,
// so pixel i covers [i - 0.5, i + 0.5) and the image spans [-0.5, width - 0.5).
#include <QImage>
#include <QPointF>
#include <QRectF>
#include <QWidget>
#include <optional>
#include <vector>

#include "behavior/tick_record.h"

namespace cv {
class Mat;
}

namespace visgrasp::plot {

// Wraps an 8-bit cv::Mat (CV_8UC1 grey, CV_8UC3 BGR, CV_8UC4 BGRA) in a QImage WITHOUT copying
// the pixels: the QImage holds a reference to the Mat's buffer (released with the last QImage
// copy) and is read-only (writing to it detaches a copy). Other types give a null QImage.
QImage matToQImage(const cv::Mat& mat);

// What the overlays show; NaN / empty / -1 means "not shown".
struct VideoOverlay {
  std::vector<QPointF> candidates;                       // corner candidates, px
  Eigen::Vector4d far = Eigen::Vector4d::Constant(NAN);  // [u1 v1 u2 v2] top-left, bottom-right
  Eigen::Vector4d near = Eigen::Vector4d::Constant(NAN);
  Eigen::Vector4d desired_far = Eigen::Vector4d::Constant(NAN);
  Eigen::Vector4d desired_near = Eigen::Vector4d::Constant(NAN);
  int detected_id = -1;  // target ID decoded from the run code
  double depth = NAN;    // depth estimate, m
  QString behavior;      // active behaviour
  QString status;        // control status text

  // Features, the desired ones of the set in use, depth, behaviour and status of a tick.
  static VideoOverlay fromTick(const TickRecord& r);
};

// Lives in the GUI thread.
class VideoView : public QWidget {
  Q_OBJECT

 public:
  enum class FeatureSet { Far, Near };
  Q_ENUM(FeatureSet)
  enum Layer {
    Candidates = 0x01,
    FarFeatures = 0x02,
    NearFeatures = 0x04,
    DesiredFeatures = 0x08,
    ErrorVectors = 0x10,
    InfoText = 0x20,  // detected ID, depth, behaviour, status
    CursorReadout = 0x40,
    AllLayers = 0x7f,
  };
  Q_DECLARE_FLAGS(Layers, Layer)
  Q_FLAG(Layers)

  explicit VideoView(QWidget* parent = nullptr);

  void setFrame(const QImage& frame);
  const QImage& frame() const { return frame_; }
  // What the view says while it has no frame ("Starting the simulator…", "Nothing open…");
  // default "No video".
  void setPlaceholder(const QString& text);
  const QString& placeholder() const { return placeholder_; }
  void setOverlay(const VideoOverlay& overlay);
  const VideoOverlay& overlay() const { return overlay_; }
  void setLayers(Layers layers);
  void setLayerVisible(Layer layer, bool visible);
  Layers layers() const { return layers_; }

  // Starts picking the desired features of a set: click top-left then bottom-right, or drag a
  // rectangle. Esc or cancelPick() stops. Clicks outside the frame (letterbox) are ignored.
  void beginPick(FeatureSet which);
  void cancelPick();
  std::optional<FeatureSet> picking() const { return picking_; }

  // Where the frame is drawn, widget coordinates (empty without a frame).
  QRectF imageRect() const;
  // Widget point -> image pixel coordinates; nullopt outside the frame or without one.
  std::optional<QPointF> widgetToImage(const QPointF& widget) const;
  // Image pixel coordinates -> widget point.
  QPointF imageToWidget(const QPointF& image) const;
  // Grey value of a pixel (luminance for colour frames); nullopt outside the frame.
  std::optional<int> greyAt(QPoint pixel) const;

  QSize sizeHint() const override { return {640, 480}; }
  QSize minimumSizeHint() const override { return {160, 120}; }

 signals:
  // Desired features picked: rect.topLeft() and rect.bottomRight() in image pixels.
  void desiredPicked(QRectF rect, visgrasp::plot::VideoView::FeatureSet which);
  // The pixel under the cursor and its grey value (mouse tracking is on).
  void cursorPixel(QPoint pixel, int grey);
  void cursorLeftImage();
  void pickingChanged(bool active);

 protected:
  void paintEvent(QPaintEvent* e) override;
  void mousePressEvent(QMouseEvent* e) override;
  void mouseMoveEvent(QMouseEvent* e) override;
  void mouseReleaseEvent(QMouseEvent* e) override;
  void leaveEvent(QEvent* e) override;
  void keyPressEvent(QKeyEvent* e) override;

 private:
  QPointF clampToImage(const QPointF& widget) const;
  void finishPick(const QPointF& a, const QPointF& b);
  void updateCursor(const QPointF& widget);
  void drawFeatures(QPainter& p, const Eigen::Vector4d& f, const QColor& tl, const QColor& br,
                    bool square) const;
  void drawErrorVectors(QPainter& p, const Eigen::Vector4d& f, const Eigen::Vector4d& d) const;
  // Draws a text box in a corner, moved below `avoid` if it would cover it; returns where.
  QRect drawTextBox(QPainter& p, const QStringList& lines, Qt::Alignment corner,
                    const QRect& avoid = {}) const;

  QImage frame_;
  QString placeholder_;
  VideoOverlay overlay_;
  Layers layers_ = AllLayers;
  std::optional<FeatureSet> picking_;
  std::optional<QPointF> first_corner_;  // image px, after the first click
  std::optional<QPointF> press_;         // image px of the press inside the frame
  QPointF press_widget_;
  std::optional<QPointF> drag_to_;  // image px while dragging a rectangle
  std::optional<QPointF> hover_;    // image px under the cursor
};

Q_DECLARE_OPERATORS_FOR_FLAGS(VideoView::Layers)

}  // namespace visgrasp::plot
