#include "app/source_dialog.h"

#include <QComboBox>
#include <QDialogButtonBox>
#include <QDir>
#include <QFileInfo>
#include <QFormLayout>
#include <QHBoxLayout>
#include <QLabel>
#include <QLineEdit>
#include <QPushButton>
#include <QSpinBox>
#include <QStackedWidget>
#include <QVBoxLayout>

#include "app/dialogs.h"
#include "robot/serial_link.h"
#include "visgrasp_paths.h"

namespace visgrasp::app {

namespace {
enum Kind { Sim, Camera, Video, Images, Gst, Run };
const char* const kSchemes[] = {"sim:", "camera:", "file:", "images:", "gst:", "run:"};

QString resourceDir() {
  const QByteArray env = qgetenv("VISGRASP_RESOURCE_DIR");
  return env.isEmpty() ? QStringLiteral(VISGRASP_RESOURCE_DIR) : QString::fromLocal8Bit(env);
}
}  // namespace

QStringList shippedScenarios() {
  QStringList out;
  const QDir d(resourceDir() + "/scenarios");
  for (const QString& n : d.entryList({"*.yaml"}, QDir::Files, QDir::Name)) out << d.filePath(n);
  return out;
}

QString demoScenario() {
  return resourceDir() + "/scenarios/demo.yaml";
}

SourceDialog::SourceDialog(QWidget* parent) : QDialog(parent) {
  setWindowTitle(tr("Source and robot"));
  auto* layout = new QVBoxLayout(this);
  auto* form = new QFormLayout;
  kind_ = new QComboBox(this);
  kind_->addItems({tr("Simulator scenario"), tr("Camera"), tr("Video file"), tr("Image folder"),
                   tr("GStreamer pipeline"), tr("Recorded run (replay)")});
  form->addRow(tr("Frames from"), kind_);

  pages_ = new QStackedWidget(this);
  scenario_ = new QComboBox(this);
  scenario_->setEditable(true);
  for (const QString& s : shippedScenarios()) scenario_->addItem(QFileInfo(s).baseName(), s);
  auto* sim_page = new QWidget;
  auto* sim_row = new QHBoxLayout(sim_page);
  sim_row->setContentsMargins(0, 0, 0, 0);
  sim_row->addWidget(scenario_, 1);
  auto* browse = new QPushButton(tr("Browse…"));
  sim_row->addWidget(browse);
  connect(browse, &QPushButton::clicked, this, [this] {
    askPath(this, PathKind::OpenFile, tr("Scenario"), resourceDir() + "/scenarios",
            tr("Scenarios (*.yaml *.yml)"),
            [this](const QString& f) { scenario_->setCurrentText(f); });
  });
  pages_->addWidget(sim_page);
  camera_ = new QSpinBox(this);
  camera_->setRange(0, 63);
  camera_->setPrefix("/dev/video");
  pages_->addWidget(camera_);
  pages_->addWidget(
      pathRow(&video_, false, tr("Videos (*.avi *.mp4 *.mkv *.mov *.webm);;All files (*)")));
  pages_->addWidget(pathRow(&images_, true, {}));
  gst_ = new QLineEdit(this);
  gst_->setPlaceholderText("v4l2src ! videoconvert ! appsink");
  pages_->addWidget(gst_);
  pages_->addWidget(pathRow(&run_, true, {}));
  form->addRow(QString(), pages_);

  robot_ = new QComboBox(this);
  robot_->addItems({tr("Simulated robot"),
                    tr("No robot (watch only; replays use the recorded "
                       "joints)"),
                    tr("Serial port")});
  form->addRow(tr("Robot"), robot_);
  port_ = new QComboBox(this);
  port_->setEditable(true);
  for (const auto& info : robot::SerialLink::availablePorts())
    port_->addItem(info.systemLocation());
  form->addRow(tr("Serial port"), port_);
  layout->addLayout(form);

  problem_ = new QLabel(this);
  problem_->setStyleSheet("color: #d0342c;");
  problem_->setWordWrap(true);
  layout->addWidget(problem_);
  auto* buttons = new QDialogButtonBox(QDialogButtonBox::Ok | QDialogButtonBox::Cancel, this);
  connect(buttons, &QDialogButtonBox::accepted, this, &QDialog::accept);
  connect(buttons, &QDialogButtonBox::rejected, this, &QDialog::reject);
  layout->addWidget(buttons);

  connect(kind_, &QComboBox::currentIndexChanged, this, &SourceDialog::kindChanged);
  connect(robot_, &QComboBox::currentIndexChanged, this, &SourceDialog::kindChanged);
  kindChanged();
  resize(560, sizeHint().height());
}

QWidget* SourceDialog::pathRow(QLineEdit** edit, bool folder, const QString& filter) {
  auto* w = new QWidget;
  auto* h = new QHBoxLayout(w);
  h->setContentsMargins(0, 0, 0, 0);
  *edit = new QLineEdit(w);
  auto* browse = new QPushButton(tr("Browse…"), w);
  h->addWidget(*edit, 1);
  h->addWidget(browse);
  QLineEdit* e = *edit;
  connect(browse, &QPushButton::clicked, this, [this, e, folder, filter] {
    askPath(this, folder ? PathKind::Folder : PathKind::OpenFile,
            folder ? tr("Folder") : tr("File"), e->text(), filter,
            [e](const QString& f) { e->setText(f); });
  });
  return w;
}

void SourceDialog::kindChanged() {
  pages_->setCurrentIndex(kind_->currentIndex());
  // The simulated robot drives the simulator's world; other sources need a real robot or none.
  port_->setEnabled(robot_->currentIndex() == 2);
  problem_->clear();
}

QString SourceDialog::sourceUri() const {
  const int k = kind_->currentIndex();
  QString arg;
  switch (k) {
    case Sim: {
      const int i = scenario_->findText(scenario_->currentText());
      arg = i >= 0 ? scenario_->itemData(i).toString() : scenario_->currentText().trimmed();
      break;
    }
    case Camera:
      arg = QString::number(camera_->value());
      break;
    case Video:
      arg = video_->text().trimmed();
      break;
    case Images:
      arg = images_->text().trimmed();
      break;
    case Gst:
      arg = gst_->text().trimmed();
      break;
    case Run:
      arg = run_->text().trimmed();
      break;
  }
  return QString::fromLatin1(kSchemes[k]) + arg;
}

QString SourceDialog::robotUri() const {
  switch (robot_->currentIndex()) {
    case 0:
      return QStringLiteral("sim");
    case 1:
      return QStringLiteral("none");
    default:
      return QStringLiteral("serial:") + port_->currentText().trimmed();
  }
}

void SourceDialog::setSourceUri(const QString& uri) {
  for (int k = 0; k < 6; ++k) {
    const QString scheme = QString::fromLatin1(kSchemes[k]);
    if (!uri.startsWith(scheme)) continue;
    const QString arg = uri.mid(scheme.size());
    kind_->setCurrentIndex(k);
    switch (k) {
      case Sim: {
        const int i = scenario_->findData(arg);
        if (i >= 0)
          scenario_->setCurrentIndex(i);
        else
          scenario_->setCurrentText(arg);
        break;
      }
      case Camera:
        camera_->setValue(arg.toInt());
        break;
      case Video:
        video_->setText(arg);
        break;
      case Images:
        images_->setText(arg);
        break;
      case Gst:
        gst_->setText(arg);
        break;
      case Run:
        run_->setText(arg);
        break;
    }
    return;
  }
}

void SourceDialog::setRobotUri(const QString& uri) {
  if (uri.startsWith("serial:")) {
    robot_->setCurrentIndex(2);
    port_->setCurrentText(uri.mid(7));
  } else {
    robot_->setCurrentIndex(uri == QStringLiteral("none") ? 1 : 0);
  }
}

void SourceDialog::setSerialPort(const QString& port) {
  if (!port.isEmpty()) port_->setCurrentText(port);
}

QString SourceDialog::serialPort() const {
  return port_->currentText().trimmed();
}

QString SourceDialog::problem() const {
  const QString uri = sourceUri();
  const QString arg = uri.mid(uri.indexOf(':') + 1);
  switch (kind_->currentIndex()) {
    case Sim:
      if (!QFileInfo(arg).isFile()) return tr("Scenario file not found: %1").arg(arg);
      break;
    case Video:
      if (!QFileInfo(arg).isFile()) return tr("Video file not found: %1").arg(arg);
      break;
    case Images:
      if (!QFileInfo(arg).isDir()) return tr("Image folder not found: %1").arg(arg);
      break;
    case Run:
      if (!QFileInfo(arg + "/telemetry.csv").isFile())
        return tr("Not a run folder (no telemetry.csv): %1").arg(arg);
      break;
    case Gst:
      if (arg.isEmpty()) return tr("Enter a GStreamer pipeline ending in appsink");
      break;
    default:
      break;
  }
  if (kind_->currentIndex() != Sim && robot_->currentIndex() == 0)
    return tr("The simulated robot drives the simulator only: choose no robot or a serial port");
  if (robot_->currentIndex() == 2 && port_->currentText().trimmed().isEmpty())
    return tr("Choose the robot's serial port");
  return {};
}

void SourceDialog::accept() {
  const QString p = problem();
  if (!p.isEmpty()) {
    problem_->setText(p);
    return;
  }
  QDialog::accept();
}

}  // namespace visgrasp::app
