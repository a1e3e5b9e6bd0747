#pragma once
// Guided camera calibration and depth reference from one view (thesis 3.4, 3.5): the target at a
// known distance, capture, lx and ly from vision::calibrateFromView, the detected depth checked
// against the distance, then apply to the engine or save a camera YAML ("camera." keys).
#include <QDialog>
#include <functional>

#include "runtime/engine.h"

class QDoubleSpinBox;
class QLabel;
class QPushButton;

namespace visgrasp::app {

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
};

}  // namespace visgrasp::app
