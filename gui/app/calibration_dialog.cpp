#include "app/calibration_dialog.h"

#include <QDialogButtonBox>
#include <QDoubleSpinBox>
#include <QFormLayout>
#include <QLabel>
#include <QMessageBox>
#include <QPushButton>
#include <QVBoxLayout>
#include <cmath>

#include "app/dialogs.h"
#include "vision/detector.h"

namespace visgrasp::app {

CalibrationDialog::CalibrationDialog(std::function<SnapshotPtr()> latest,
                                     std::function<ParamSet()> params, QWidget* parent)
    : QDialog(parent), latest_(std::move(latest)), params_(std::move(params)) {
  setWindowTitle(tr("Camera calibration and depth reference"));
  auto* layout = new QVBoxLayout(this);
  auto* steps = new QLabel(
      tr("<ol>"
         "<li>Stand the target upright in front of the camera, facing it, the camera level.</li>"
         "<li>Measure the distance from the camera's lens to the target's axis (the can's "
         "centre line) and enter it below.</li>"
         "<li>Check on the video that the far features (both corners) are detected.</li>"
         "<li>Press <b>Capture</b>: lx and ly follow from the corners' image size (3.4, 3.5); "
         "the detected depth is compared with the distance.</li>"
         "<li>Apply to the engine, or save a camera file.</li></ol>"),
      this);
  steps->setWordWrap(true);
  layout->addWidget(steps);
  auto* form = new QFormLayout;
  distance_ = new QDoubleSpinBox(this);
  distance_->setRange(5.0, 500.0);
  distance_->setDecimals(1);
  distance_->setSuffix(tr(" cm"));
  distance_->setValue(50.0);
  form->addRow(tr("Camera to target axis"), distance_);
  layout->addLayout(form);
  auto* capture = new QPushButton(tr("Capture"), this);
  layout->addWidget(capture);
  result_ = new QLabel(this);
  result_->setTextFormat(Qt::RichText);
  result_->setTextInteractionFlags(Qt::TextSelectableByMouse);
  result_->setMinimumHeight(80);
  layout->addWidget(result_);
  auto* buttons = new QDialogButtonBox(QDialogButtonBox::Close, this);
  apply_ = buttons->addButton(tr("Apply to engine"), QDialogButtonBox::ActionRole);
  save_ = buttons->addButton(tr("Save camera file…"), QDialogButtonBox::ActionRole);
  apply_->setEnabled(false);
  save_->setEnabled(false);
  layout->addWidget(buttons);

  connect(capture, &QPushButton::clicked, this, &CalibrationDialog::capture);
  connect(buttons, &QDialogButtonBox::rejected, this, &QDialog::reject);
  connect(apply_, &QPushButton::clicked, this, [this] { emit apply(calibrated()); });
  connect(save_, &QPushButton::clicked, this, [this] {
    askPath(this, PathKind::SaveFile, tr("Save camera file"), "camera.yaml",
            tr("YAML (*.yaml *.yml)"), [this](const QString& path) {
              try {
                calibrated().saveFile(path.toStdString(), {"camera."});
              } catch (const std::exception& e) {
                tell(this, QMessageBox::Warning, windowTitle(), QString::fromStdString(e.what()));
              }
            });
  });
}

void CalibrationDialog::setDistance(double metres) {
  distance_->setValue(metres * 100.0);
}

bool CalibrationDialog::capture() {
  const SnapshotPtr s = latest_();
  auto fail = [&](const QString& why) {
    result_->setText(QStringLiteral("<span style=\"color:#d0342c\">%1</span>").arg(why));
    apply_->setEnabled(false);
    save_->setEnabled(false);
    return false;
  };
  if (!s) return fail(tr("No frame yet: start the source first."));
  const vision::Detection& d = s->detection;
  if (!d.far.found) return fail(tr("The far features are not detected in the current frame."));
  const vision::DetectorConfig cfg = vision::DetectorConfig::fromParams(params_());
  const TargetSpec* spec = cfg.family.find(d.far.id);
  if (!spec && !cfg.family.targets.empty()) spec = &cfg.family.targets.front();
  if (!spec) return fail(tr("No target specification is configured."));
  const double z = distance_->value() / 100.0;
  if (!vision::calibrateFromView(d.far, *spec, z, &lx_, &ly_))
    return fail(tr("This view cannot be used (corners too close, or the target too near)."));
  const ParamSet p = params_();
  const double depth = d.far.depth;
  result_->setText(tr("<table>"
                      "<tr><td>lx</td><td align=right><b>%1</b> px</td><td>(now %2)</td></tr>"
                      "<tr><td>ly</td><td align=right><b>%3</b> px</td><td>(now %4)</td></tr>"
                      "<tr><td>detected depth</td><td align=right>%5 cm</td>"
                      "<td>(axis at %6 cm, target %7)</td></tr></table>")
                       .arg(lx_, 0, 'f', 2)
                       .arg(p.get("camera.lx"), 0, 'f', 2)
                       .arg(ly_, 0, 'f', 2)
                       .arg(p.get("camera.ly"), 0, 'f', 2)
                       .arg(depth * 100.0, 0, 'f', 1)
                       .arg(z * 100.0, 0, 'f', 1)
                       .arg(QString::fromStdString(spec->name)));
  apply_->setEnabled(true);
  save_->setEnabled(true);
  return true;
}

ParamSet CalibrationDialog::calibrated() const {
  ParamSet p = params_();
  if (lx_ > 0 && ly_ > 0) {
    p.set("camera.lx", lx_, "calibration");
    p.set("camera.ly", ly_, "calibration");
  }
  return p;
}

}  // namespace visgrasp::app
