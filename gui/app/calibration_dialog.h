#pragma once
// Guided camera calibration and depth reference from one view (thesis 3.4, 3.5): the target at a
// known distance, capture, lx and ly from vision::calibrateFromView, the detected depth checked
// against the distance, then apply to the engine or save a camera YAML ("camera." keys).
// Board mode: the standard calibration (docs/calibration.md) from views of a chessboard or a
// ChArUco board collected from the live source (by hand or automatically when the board has moved),
// with the image's coverage and the running RMS reprojection error shown, then apply or save an
// OpenCV calibration file.
#include <QDialog>
#include <functional>

#include "runtime/engine.h"
#include "vision/board_calibration.h"

class QCheckBox;
class QComboBox;
class QDoubleSpinBox;
class QFormLayout;
class QLabel;
class QPushButton;
class QSpinBox;
class QTabWidget;
class QTimer;

namespace visgrasp::app {

class CoverageView;

class CalibrationDialog : public QDialog {
  Q_OBJECT

 public:
  // `latest` gives the newest snapshot, `params` the engine's parameters.
  CalibrationDialog(std::function<SnapshotPtr()> latest, std::function<ParamSet()> params,
                    QWidget* parent = nullptr);

  // Computes lx, ly from the newest snapshot; false with the reason shown.
  bool capture();
  double lx() const { return lx_; }
  double ly() const { return ly_; }
  // The parameters with the calibrated lx, ly.
  ParamSet calibrated() const;
  void setDistance(double metres);

  // Board mode. Adds the newest frame's board corners as a view (only_new: only when the board
  // has moved since every view so far, what automatic collection does); false with the reason
  // shown. Recalibrates once there are enough views covering the image.
  bool addView(bool only_new = false);
  void clearViews();
  void setBoard(const vision::BoardSpec& board);
  vision::BoardSpec board() const;
  int viewCount() const { return int(views_.size()); }
  vision::Coverage coverage() const;
  const vision::BoardCalibration& boardCalibration() const { return board_result_; }
  QString boardStatus() const;
  // The parameters with the board calibration's camera.* (lx ly cx cy width height k1 ... k3).
  ParamSet boardCalibrated() const;
  // Writes the OpenCV calibration file; false (and a message) when there is none or on error.
  bool saveBoardFile(const QString& path);
  void showBoardMode();

 signals:
  void apply(const visgrasp::ParamSet& params);

 private:
  std::function<SnapshotPtr()> latest_;
  std::function<ParamSet()> params_;
  QDoubleSpinBox* distance_ = nullptr;
  QLabel* result_ = nullptr;
  QPushButton* apply_ = nullptr;
  QPushButton* save_ = nullptr;
  double lx_ = 0, ly_ = 0;

  void recalibrate();
  void showBoardKind();
  QTabWidget* tabs_ = nullptr;
  QFormLayout* board_form_ = nullptr;
  QComboBox* kind_ = nullptr;
  QSpinBox* cols_ = nullptr;
  QSpinBox* rows_ = nullptr;
  QDoubleSpinBox* square_ = nullptr;
  QDoubleSpinBox* marker_ = nullptr;
  QComboBox* dictionary_ = nullptr;
  QCheckBox* auto_ = nullptr;
  QTimer* auto_timer_ = nullptr;
  CoverageView* coverage_ = nullptr;
  QLabel* board_status_ = nullptr;
  QPushButton* board_apply_ = nullptr;
  QPushButton* board_save_ = nullptr;
  std::vector<vision::BoardView> views_;
  cv::Size view_size_;
  vision::BoardCalibration board_result_;
};

}  // namespace visgrasp::app
