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
  // Item data: the link.* parameter's choice.
  parity_->addItem(tr("none"), "none");
  parity_->addItem(tr("even"), "even");
  parity_->addItem(tr("odd"), "odd");
  form->addRow(tr("Parity"), parity_);
  stop_bits_ = new QComboBox(this);
  stop_bits_->addItem("1", "one");
  stop_bits_->addItem("2", "two");
  form->addRow(tr("Stop bits"), stop_bits_);
  flow_ = new QComboBox(this);
  flow_->addItem(tr("none"), "none");
  flow_->addItem(tr("hardware (RTS/CTS)"), "hardware");
  flow_->addItem(tr("software (XON/XOFF)"), "software");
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
  refreshPorts();
  showState();
  showStats({});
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

ParamSet SerialPanel::withLineSettings(ParamSet params) const {
  params.set("link.baud", double(baud()));
  for (const auto& [name, box] : {std::pair<const char*, QComboBox*>{"link.parity", parity_},
                                  {"link.stop_bits", stop_bits_},
                                  {"link.flow_control", flow_}})
    params.setFromText(name, box->currentData().toString().toStdString(), "serial panel");
  return params;
}

void SerialPanel::connectLink() {
  error_->setVisible(false);
  if (port().isEmpty() || baud() <= 0) {
    traffic_->appendPlainText(tr("Connect: choose a port and a baud rate first"));
    showState();
    return;
  }
  saveSettings();
  traffic_->clear();
  robot_->clear();
  emit connectRequested();
}

void SerialPanel::disconnectLink() {
  emit disconnectRequested();
}

int SerialPanel::trafficLines() const {
  return traffic_->document()->blockCount();
}

void SerialPanel::setRunLink(const QString& port, robot::LinkState state) {
  if (port == run_port_ && state == run_state_) return;
  if (state == robot::LinkState::Streaming) error_->setVisible(false);
  run_port_ = port;
  run_state_ = state;
  showState();
}

void SerialPanel::addTraffic(const QString& line) {
  if (monitor_->isChecked()) traffic_->appendPlainText(line);
}

void SerialPanel::showHello(const robot::HelloAck& h) {
  robot_->setText(
      tr("Robot: %1, protocol v%2, %3 range sensors, state every %4 ms")
          .arg(QString::fromLatin1(h.firmwareName().data(), qsizetype(h.firmwareName().size())))
          .arg(h.protocol_version)
          .arg(h.range_sensors)
          .arg(h.state_period_ms));
}

void SerialPanel::showPortError(const QString& m) {
  // The link says what happened in the operator's words (SerialLink::portErrorText), Qt's text
  // after it.
  const QString text = tr("port error: %1").arg(m);
  error_->setText(text);
  error_->setVisible(true);
  traffic_->appendPlainText(text);
}

void SerialPanel::showState() {
  const robot::LinkState s = state();
  const QString name = robot::SerialLink::stateName(s);
  state_->setText(run_port_.isEmpty()
                      ? tr("Link: <b style=\"color:%1\">%2</b>").arg(linkStateColour(s), name)
                      : tr("Link (the run's robot on %1): <b style=\"color:%2\">%3</b>")
                            .arg(run_port_.toHtmlEscaped(), linkStateColour(s), name));
  // Connect while the run has no robot on a line; Disconnect lets the run's robot go.
  const bool on = !run_port_.isEmpty();
  QSignalBlocker b(connect_);
  connect_->setChecked(on);
  connect_->setText(on ? tr("Disconnect") : tr("Connect"));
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
