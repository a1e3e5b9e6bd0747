#pragma once
// Chooses the frame source (simulator scenario, camera, video file, image folder, GStreamer
// pipeline, recorded run) and the robot (simulated, or a serial port), as engine URIs.
#include <QDialog>

class QButtonGroup;
class QComboBox;
class QLineEdit;
class QSpinBox;
class QStackedWidget;
class QLabel;

namespace visgrasp::app {

// The scenarios shipped in resources/scenarios (file paths, name order).
QStringList shippedScenarios();
// The demo scenario's path (resources/scenarios/demo.yaml).
QString demoScenario();

class SourceDialog : public QDialog {
  Q_OBJECT

 public:
  explicit SourceDialog(QWidget* parent = nullptr);

  // Engine URIs: "sim:FILE", "camera:N", "file:VIDEO", "images:DIR", "gst:PIPELINE", "run:DIR";
  // robot "sim" or "serial:DEVICE".
  QString sourceUri() const;
  QString robotUri() const;
  void setSourceUri(const QString& uri);
  void setRobotUri(const QString& uri);
  // The port the serial robot choice proposes (the serial panel's), when the robot is not one.
  void setSerialPort(const QString& port);
  QString serialPort() const;

  // Checks the choice (files exist, index valid...): empty when fine, else what is wrong.
  QString problem() const;

 protected:
  void accept() override;

 private:
  QWidget* pathRow(QLineEdit** edit, bool folder, const QString& filter);
  void kindChanged();

  QComboBox* kind_ = nullptr;
  QStackedWidget* pages_ = nullptr;
  QComboBox* scenario_ = nullptr;
  QSpinBox* camera_ = nullptr;
  QLineEdit* video_ = nullptr;
  QLineEdit* images_ = nullptr;
  QLineEdit* gst_ = nullptr;
  QLineEdit* run_ = nullptr;
  QComboBox* robot_ = nullptr;
  QComboBox* port_ = nullptr;
  QLabel* problem_ = nullptr;
};

}  // namespace visgrasp::app
