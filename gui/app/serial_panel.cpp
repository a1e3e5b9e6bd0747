#include "app/serial_panel.h"

#include <QCheckBox>
#include <QComboBox>
#include <QFormLayout>
#include <QGridLayout>
#include <QHBoxLayout>
#include <QLabel>
#include <QPlainTextEdit>
#include <QPushButton>
#include <QSettings>
#include <QToolButton>
#include <QVBoxLayout>

namespace visgrasp::app {

QString linkStateColour(robot::LinkState s) {
  switch (s) {
    case robot::LinkState::Streaming:
      return "#2e9d41";
    case robot::LinkState::Opening:
    case robot::LinkState::Handshaking:
    case robot::LinkState::Reconnecting:
      return "#c98a00";
    case robot::LinkState::Lost:
    case robot::LinkState::Refused:
      return "#d0342c";
    case robot::LinkState::Closed:
      break;
  }
  return "#707070";
}

std::optional<robot::LinkState> linkStateFromName(const QString& name) {
  using S = robot::LinkState;
  for (S s :
       {S::Closed, S::Opening, S::Handshaking, S::Streaming, S::Lost, S::Reconnecting, S::Refused})
    if (robot::SerialLink::stateName(s) == name) return s;
  return std::nullopt;
}

SerialPanel::SerialPanel(QWidget* parent) : QWidget(parent) {
  auto* layout = new QHBoxLayout(this);
  auto* left = new QVBoxLayout;
  auto* form = new QFormLayout;
  form->setFieldGrowthPolicy(QFormLayout::ExpandingFieldsGrow);

  auto* port_row = new QHBoxLayout;
  port_ = new QComboBox(this);
  port_->setEditable(true);
  port_->setMinimumContentsLength(16);
  port_->setToolTip(tr("Serial device: pick one or type a path (e.g. /dev/ttyUSB0, a pty)"));
  auto* refresh = new QToolButton(this);
  refresh->setText(tr("Refresh"));
  refresh->setToolTip(tr("List the serial ports again"));
  // Connect beside the port, at the top: on screen however short the dock.
  connect_ = new QPushButton(tr("Connect"), this);
  connect_->setCheckable(true);
  port_row->addWidget(port_, 1);
  port_row->addWidget(refresh);
  port_row->addWidget(connect_);
  form->addRow(tr("Port"), port_row);

  baud_ = new QComboBox(this);
  baud_->setEditable(true);
  for (int b : {9600, 19200, 38400, 57600, 115200, 230400, 460800, 921600, 1000000})
    baud_->addItem(QString::number(b), b);
  baud_->setCurrentText("115200");
  form->addRow(tr("Baud"), baud_);
  parity_ = new QComboBox(this);
  parity_->addItem(tr("none"), int(QSerialPort::NoParity));
  parity_->addItem(tr("even"), int(QSerialPort::EvenParity));
  parity_->addItem(tr("odd"), int(QSerialPort::OddParity));
  form->addRow(tr("Parity"), parity_);
  stop_bits_ = new QComboBox(this);
  stop_bits_->addItem("1", int(QSerialPort::OneStop));
  stop_bits_->addItem("2", int(QSerialPort::TwoStop));
  form->addRow(tr("Stop bits"), stop_bits_);
  flow_ = new QComboBox(this);
  flow_->addItem(tr("none"), int(QSerialPort::NoFlowControl));
  flow_->addItem(tr("hardware (RTS/CTS)"), int(QSerialPort::HardwareControl));
  flow_->addItem(tr("software (XON/XOFF)"), int(QSerialPort::SoftwareControl));
  form->addRow(tr("Flow control"), flow_);
  left->addLayout(form);

  state_ = new QLabel(this);
  error_ = new QLabel(this);
  error_->setWordWrap(true);
  error_->setStyleSheet("color: #d0342c;");
  error_->setVisible(false);
  robot_ = new QLabel(this);
  robot_->setWordWrap(true);
  stats_ = new QLabel(this);
  stats_->setTextFormat(Qt::RichText);
  left->addWidget(state_);
  left->addWidget(error_);
  left->addWidget(robot_);
  left->addWidget(stats_);
  left->addStretch(1);
  layout->addLayout(left, 0);

  auto* right = new QVBoxLayout;
  auto* traffic_row = new QHBoxLayout;
  traffic_row->addWidget(new QLabel(tr("Traffic (decoded frames)"), this), 1);
  monitor_ = new QCheckBox(tr("Monitor"), this);
  monitor_->setChecked(true);
  auto* clear = new QToolButton(this);
  clear->setText(tr("Clear"));
  traffic_row->addWidget(monitor_);
  traffic_row->addWidget(clear);
  right->addLayout(traffic_row);
  traffic_ = new QPlainTextEdit(this);
  traffic_->setReadOnly(true);
  traffic_->setMaximumBlockCount(1000);
  traffic_->setLineWrapMode(QPlainTextEdit::NoWrap);
  QFont mono("Monospace");
  mono.setStyleHint(QFont::TypeWriter);
  mono.setPointSizeF(mono.pointSizeF() * 0.9);
  traffic_->setFont(mono);
  right->addWidget(traffic_, 1);
  layout->addLayout(right, 1);

  connect(refresh, &QToolButton::clicked, this, &SerialPanel::refreshPorts);
  connect(clear, &QToolButton::clicked, traffic_, &QPlainTextEdit::clear);
  connect(connect_, &QPushButton::clicked, this, [this](bool on) {
    if (on)
      connectLink();
    else
      disconnectLink();
  });
  connect(&link_, &robot::SerialLink::linkStateChanged, this,
          [this](robot::LinkState s, const QString& name) {
            if (s == robot::LinkState::Streaming) error_->setVisible(false);
            showState();
            emit linkStateChanged(name, s);
          });
  connect(&link_, &robot::SerialLink::statsChanged, this, &SerialPanel::showStats);
  connect(&link_, &robot::SerialLink::helloReceived, this, [this](const robot::HelloAck& h) {
    robot_->setText(
        tr("Robot: %1, protocol v%2, %3 range sensors, state every %4 ms")
            .arg(QString::fromLatin1(h.firmwareName().data(), qsizetype(h.firmwareName().size())))
            .arg(h.protocol_version)
            .arg(h.range_sensors)
            .arg(h.state_period_ms));
  });
  // The link says what happened in the operator's words (SerialLink::portErrorText), Qt's text
  // after it.
  connect(&link_, &robot::SerialLink::portError, this, [this](const QString& m) {
    const QString text = tr("port error: %1").arg(m);
    error_->setText(text);
    error_->setVisible(true);
    traffic_->appendPlainText(text);
  });
  connect(&link_, &robot::SerialLink::errorReceived, this, [this](int code, const QString& t) {
    traffic_->appendPlainText(tr("robot error %1: %2").arg(code).arg(t));
  });
  connect(&link_, &robot::SerialLink::trafficLine, this, [this](const QString& line) {
    if (monitor_->isChecked()) traffic_->appendPlainText(line);
  });
  refreshPorts();
  showState();
  showStats({});
}

SerialPanel::~SerialPanel() {
  link_.close();
}

QString SerialPanel::port() const {
  const int i = port_->currentIndex();
  if (i >= 0 && port_->itemText(i) == port_->currentText() && !port_->itemData(i).isNull())
    return port_->itemData(i).toString();
  return port_->currentText().trimmed();
}

void SerialPanel::setPort(const QString& port) {
  port_->setCurrentText(port);
}

qint32 SerialPanel::baud() const {
  return baud_->currentText().toInt();
}

void SerialPanel::refreshPorts() {
  const QString keep = port_->currentText();
  port_->clear();
  for (const QSerialPortInfo& info : robot::SerialLink::availablePorts()) {
    const QString label = info.description().isEmpty()
                              ? info.systemLocation()
                              : QStringLiteral("%1").arg(info.systemLocation());
    port_->addItem(label, info.systemLocation());
    port_->setItemData(port_->count() - 1,
                       QStringLiteral("%1 %2").arg(info.description(), info.manufacturer()),
                       Qt::ToolTipRole);
  }
  port_->setCurrentText(keep);
}

robot::LinkSettings SerialPanel::settings(const ParamSet& params) const {
  robot::LinkSettings s = robot::LinkSettings::fromParams(params, port());
  s.baud = baud();
  s.parity = QSerialPort::Parity(parity_->currentData().toInt());
  s.stop_bits = QSerialPort::StopBits(stop_bits_->currentData().toInt());
  s.flow_control = QSerialPort::FlowControl(flow_->currentData().toInt());
  return s;
}

void SerialPanel::connectLink() {
  error_->setVisible(false);
  if (port().isEmpty() || baud() <= 0) {
    traffic_->appendPlainText(tr("Connect: choose a port and a baud rate first"));
    QSignalBlocker b(connect_);
    connect_->setChecked(false);
    return;
  }
  link_.open(settings(params_));
  QSignalBlocker b(connect_);
  connect_->setChecked(true);
  connect_->setText(tr("Disconnect"));
  saveSettings();
}

void SerialPanel::disconnectLink() {
  link_.close();
  QSignalBlocker b(connect_);
  connect_->setChecked(false);
  connect_->setText(tr("Connect"));
}

int SerialPanel::trafficLines() const {
  return traffic_->document()->blockCount();
}

void SerialPanel::setRunLink(const QString& port, robot::LinkState state) {
  if (port == run_port_ && state == run_state_) return;
  run_port_ = port;
  run_state_ = state;
  showState();
}

robot::LinkState SerialPanel::shownState() const {
  return link_.state() == robot::LinkState::Closed && !run_port_.isEmpty() ? run_state_
                                                                           : link_.state();
}

void SerialPanel::showState() {
  const robot::LinkState s = shownState();
  const QString name = robot::SerialLink::stateName(s);
  const bool run = link_.state() == robot::LinkState::Closed && !run_port_.isEmpty();
  state_->setText(run ? tr("Link (the run's robot on %1): <b style=\"color:%2\">%3</b>")
                            .arg(run_port_.toHtmlEscaped(), linkStateColour(s), name)
                      : tr("Link: <b style=\"color:%1\">%2</b>").arg(linkStateColour(s), name));
}

QString SerialPanel::stateText() const {
  return state_->text();
}

QString SerialPanel::errorText() const {
  return error_->isHidden() ? QString() : error_->text();
}

void SerialPanel::showStats(const robot::LinkStats& s) {
  stats_->setText(
      tr("<table>"
         "<tr><td>sent</td><td align=right>%1 frames</td><td align=right>%2 B</td></tr>"
         "<tr><td>received</td><td align=right>%3 frames</td><td align=right>%4 B</td></tr>"
         "<tr><td>CRC errors</td><td align=right>%5</td></tr>"
         "<tr><td>resyncs</td><td align=right>%6</td></tr>"
         "<tr><td>dropped</td><td align=right>%7</td></tr>"
         "<tr><td>sequence gaps</td><td align=right>%8</td></tr>"
         "<tr><td>reconnects</td><td align=right>%9</td></tr></table>")
          .arg(s.frames_sent)
          .arg(s.bytes_sent)
          .arg(s.frames_received)
          .arg(s.bytes_received)
          .arg(s.crc_errors)
          .arg(s.resyncs)
          .arg(s.dropped)
          .arg(s.rx_seq_gaps)
          .arg(s.reconnects));
}

void SerialPanel::saveSettings() const {
  QSettings st;
  st.setValue("serial/port", port_->currentText());
  st.setValue("serial/baud", baud());
  st.setValue("serial/parity", parity_->currentIndex());
  st.setValue("serial/stop_bits", stop_bits_->currentIndex());
  st.setValue("serial/flow_control", flow_->currentIndex());
}

void SerialPanel::loadSettings() {
  QSettings st;
  if (st.contains("serial/port")) port_->setCurrentText(st.value("serial/port").toString());
  baud_->setCurrentText(QString::number(st.value("serial/baud", 115200).toInt()));
  parity_->setCurrentIndex(st.value("serial/parity", 0).toInt());
  stop_bits_->setCurrentIndex(st.value("serial/stop_bits", 0).toInt());
  flow_->setCurrentIndex(st.value("serial/flow_control", 0).toInt());
}

}  // namespace visgrasp::app
