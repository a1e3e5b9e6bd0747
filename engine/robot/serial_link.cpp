// Host end of the robot serial link (see serial_link.h, docs/protocol.md section 3).
#include "robot/serial_link.h"

#include <QLoggingCategory>
#include <QMetaMethod>
#include <chrono>
#include <cmath>

namespace visgrasp::robot {

Q_LOGGING_CATEGORY(lcLink, "visgrasp.link")

namespace {

constexpr int kStatsIntervalMs = 100;
// Hand frames to the port only while it holds less than this: the real queue is ours (bounded).
constexpr qint64 kPortHighWater = 2 * qint64(kMaxWireFrame);
// Hellos without answer (Handshaking or Lost) before the port is re-opened: the path may lead
// to another device by now.
constexpr int kHellosBeforeReopen = 3;

bool isVelocity(const Message& m) {
  return std::holds_alternative<VelocityCommand>(m);
}
bool isDroppable(const Message& m) {
  return isVelocity(m) || std::holds_alternative<Heartbeat>(m);
}

int ms(double seconds) {
  return int(std::lround(seconds * 1000.0));
}

Hello helloFor(const LinkSettings& s) {
  return Hello{std::uint16_t(std::clamp(s.robot_command_timeout_ms, 0, 65535)),
               std::uint16_t(std::clamp(s.state_period_ms, 0, 65535))};
}

}  // namespace

LinkSettings LinkSettings::fromParams(const ParamSet& p, const QString& port) {
  LinkSettings s;
  s.port = port;
  s.baud = p.getInt("link.baud");
  const std::string& parity = p.getChoice("link.parity");
  s.parity = parity == "even"  ? QSerialPort::EvenParity
             : parity == "odd" ? QSerialPort::OddParity
                               : QSerialPort::NoParity;
  s.stop_bits =
      p.getChoice("link.stop_bits") == "two" ? QSerialPort::TwoStop : QSerialPort::OneStop;
  const std::string& flow = p.getChoice("link.flow_control");
  s.flow_control = flow == "hardware"   ? QSerialPort::HardwareControl
                   : flow == "software" ? QSerialPort::SoftwareControl
                                        : QSerialPort::NoFlowControl;
  s.watchdog_timeout_ms = ms(p.get("link.watchdog_timeout"));
  s.reconnect_interval_ms = ms(p.get("link.reconnect_interval"));
  s.queue_length = p.getInt("link.queue_length");
  s.heartbeat_period_ms = ms(p.get("link.heartbeat_period"));
  s.robot_command_timeout_ms = ms(p.get("link.robot_command_timeout"));
  s.state_period_ms = ms(p.get("link.state_period"));
  return s;
}

SerialLink::SerialLink(QObject* parent) : QObject(parent) {
  qRegisterMetaType<RobotState>();
  qRegisterMetaType<HelloAck>();
  qRegisterMetaType<LinkStats>();
  qRegisterMetaType<LinkState>();
  watchdog_.setSingleShot(true);
  stats_timer_.setSingleShot(true);
  connect(&port_, &QSerialPort::errorOccurred, this, &SerialLink::onPortError);
  connect(&port_, &QSerialPort::readyRead, this, &SerialLink::onReadyRead);
  connect(&port_, &QSerialPort::bytesWritten, this, &SerialLink::pump);
  connect(&retry_timer_, &QTimer::timeout, this, &SerialLink::onRetryTimer);
  connect(&watchdog_, &QTimer::timeout, this, &SerialLink::onWatchdog);
  connect(&heartbeat_timer_, &QTimer::timeout, this, &SerialLink::onHeartbeatTimer);
  connect(&stats_timer_, &QTimer::timeout, this, &SerialLink::publishStats);
}

SerialLink::~SerialLink() {
  close();
}

QList<QSerialPortInfo> SerialLink::availablePorts() {
  return QSerialPortInfo::availablePorts();
}

QString SerialLink::stateName(LinkState s) {
  switch (s) {
    case LinkState::Closed:
      return tr("closed");
    case LinkState::Opening:
      return tr("opening");
    case LinkState::Handshaking:
      return tr("handshaking");
    case LinkState::Streaming:
      return tr("streaming");
    case LinkState::Lost:
      return tr("lost");
    case LinkState::Reconnecting:
      return tr("reconnecting");
  }
  return tr("unknown");
}

qint64 SerialLink::nowNs() {
  return std::chrono::duration_cast<std::chrono::nanoseconds>(
             std::chrono::steady_clock::now().time_since_epoch())
      .count();
}

void SerialLink::open(const LinkSettings& settings) {
  close();
  settings_ = settings;
  settings_.queue_length = std::max(1, settings_.queue_length);
  retry_timer_.setInterval(std::max(10, settings_.reconnect_interval_ms));
  heartbeat_timer_.setInterval(std::max(5, settings_.heartbeat_period_ms / 2));
  watchdog_.setInterval(std::max(10, settings_.watchdog_timeout_ms));
  was_streaming_ = false;
  {
    QMutexLocker lock(&snapshot_mutex_);
    snapshot_.hello.reset();
    snapshot_.robot.reset();
  }
  setState(LinkState::Opening);
  tryOpen();
}

void SerialLink::close() {
  retry_timer_.stop();
  watchdog_.stop();
  heartbeat_timer_.stop();
  if (port_.isOpen()) {
    // Best effort, without waiting: the robot's own watchdog stops it anyway.
    const auto stop = encodeFrame(StopCommand{last_command_seq_}, tx_seq_++);
    port_.write(reinterpret_cast<const char*>(stop.data()), qint64(stop.size()));
    port_.flush();
  }
  closePort();
  if (state_ != LinkState::Closed) setState(LinkState::Closed);
  publishStats();
}

void SerialLink::closePort() {
  queue_.clear();
  decoder_.reset();
  last_rx_seq_.reset();
  if (port_.isOpen()) port_.close();
}

void SerialLink::tryOpen() {
  port_.setPortName(settings_.port);
  port_.setBaudRate(settings_.baud);
  port_.setDataBits(QSerialPort::Data8);
  port_.setParity(settings_.parity);
  port_.setStopBits(settings_.stop_bits);
  port_.setFlowControl(settings_.flow_control);
  port_.clearError();
  if (!port_.open(QIODevice::ReadWrite)) return;  // onPortError has scheduled the retry
  port_.clear();                                  // stale bytes of an earlier session
  if (was_streaming_) ++stats_.reconnects;
  last_port_error_.clear();
  qCInfo(lcLink) << "opened" << settings_.port << settings_.baud << "baud";
  beginHandshake();
}

void SerialLink::onPortError(QSerialPort::SerialPortError error) {
  if (error == QSerialPort::NoError || error == QSerialPort::TimeoutError) return;
  const QString message = tr("%1: %2").arg(settings_.port, port_.errorString());
  if (message != last_port_error_) {  // once per kind of failure, not once per retry
    last_port_error_ = message;
    qCWarning(lcLink) << "port error" << error << message;
    emit portError(message);
  }
  if (state_ == LinkState::Closed) return;
  watchdog_.stop();
  heartbeat_timer_.stop();
  closePort();
  setState(LinkState::Reconnecting);
  retry_timer_.start();
}

void SerialLink::beginHandshake() {
  setState(LinkState::Handshaking);
  watchdog_.stop();
  heartbeat_timer_.stop();
  unanswered_hellos_ = 0;
  queue_.clear();
  const char flush = 0;  // ends any half-received frame at the robot
  port_.write(&flush, 1);
  ++stats_.bytes_sent;
  enqueue(helloFor(settings_));
  retry_timer_.start();
}

void SerialLink::enterStreaming() {
  retry_timer_.stop();
  unanswered_hellos_ = 0;
  was_streaming_ = true;
  idle_stop_sent_ = true;  // the robot is at rest after Hello
  since_velocity_.start();
  watchdog_.start();
  heartbeat_timer_.start();
  setState(LinkState::Streaming);
}

void SerialLink::onRetryTimer() {
  switch (state_) {
    case LinkState::Reconnecting:
      tryOpen();
      break;
    case LinkState::Lost:
    case LinkState::Handshaking:
      if (++unanswered_hellos_ >= kHellosBeforeReopen) {
        // The port looks open but nothing answers: the device behind the path may have been
        // replaced (a re-pointed symlink, a re-enumerated adapter). Re-open it.
        qCInfo(lcLink) << "no answer, re-opening" << settings_.port;
        closePort();
        setState(LinkState::Reconnecting);
        tryOpen();
      } else if (std::none_of(queue_.begin(), queue_.end(),
                              [](const Message& m) { return std::holds_alternative<Hello>(m); })) {
        enqueue(helloFor(settings_));
      }
      break;
    default:
      retry_timer_.stop();
  }
}

void SerialLink::onWatchdog() {
  if (state_ != LinkState::Streaming) return;
  qCWarning(lcLink) << "no robot state for" << settings_.watchdog_timeout_ms << "ms: lost";
  heartbeat_timer_.stop();
  sendStop(last_command_seq_);  // in case only the robot's transmit side failed
  unanswered_hellos_ = 0;
  setState(LinkState::Lost);
  retry_timer_.start();
}

void SerialLink::onHeartbeatTimer() {
  if (state_ != LinkState::Streaming) return;
  if (!idle_stop_sent_ && since_velocity_.elapsed() >= settings_.robot_command_timeout_ms) {
    // The engine stopped commanding: stop the robot rather than keep its last velocity alive.
    sendStop(last_command_seq_);
    return;
  }
  if (queue_.empty() && since_tx_.isValid() &&
      since_tx_.elapsed() >= settings_.heartbeat_period_ms) {
    enqueue(Heartbeat{});
  }
}

void SerialLink::onReadyRead() {
  const QByteArray data = port_.readAll();
  const std::uint64_t errors_before = decoder_.stats().errors();
  decoder_.feed(
      std::span(reinterpret_cast<const std::uint8_t*>(data.constData()), std::size_t(data.size())),
      [this](const Frame& f) { handleFrame(f); });
  const std::uint64_t bad = decoder_.stats().errors() - errors_before;
  if (bad > 0 && tracing()) emit trafficLine(tr("RX %n bad frame(s) skipped", "", int(bad)));
  scheduleStats();
}

void SerialLink::handleFrame(const Frame& f) {
  if (tracing()) emit trafficLine(QStringLiteral("RX ") + QString::fromStdString(describe(f)));
  const bool is_ack = std::holds_alternative<HelloAck>(f.message);
  if (last_rx_seq_ && !is_ack) {
    const std::uint16_t ahead = std::uint16_t(f.seq - *last_rx_seq_);
    if (ahead == 0 || ahead > 0x8000) {
      ++stats_.rx_out_of_order;  // late (delayed, reordered) or repeated: older than we have
      if (std::holds_alternative<RobotState>(f.message)) return;  // never go back in time
    } else {
      stats_.rx_seq_gaps += ahead - 1u;
      last_rx_seq_ = f.seq;
    }
  } else {
    last_rx_seq_ = f.seq;  // first frame, or a HelloAck (a rebooted robot restarts its count)
  }

  if (const auto* ack = std::get_if<HelloAck>(&f.message)) {
    if (ack->protocol_version != kProtocolVersion) {
      emit errorReceived(int(ErrorCode::UnsupportedVersion),
                         tr("robot speaks protocol v%1, this host v%2")
                             .arg(ack->protocol_version)
                             .arg(kProtocolVersion));
      return;
    }
    {
      QMutexLocker lock(&snapshot_mutex_);
      snapshot_.hello = *ack;
    }
    emit helloReceived(*ack);
    if (state_ == LinkState::Handshaking || state_ == LinkState::Lost) enterStreaming();
    return;
  }
  if (const auto* st = std::get_if<RobotState>(&f.message)) {
    if (state_ == LinkState::Lost) {
      enterStreaming();  // the robot is back and its session survived
    } else if (state_ != LinkState::Streaming) {
      return;  // a state of an earlier session, before our HelloAck
    }
    watchdog_.start();
    {
      QMutexLocker lock(&snapshot_mutex_);
      snapshot_.robot = *st;
      snapshot_.robot_state_received_ns = nowNs();
    }
    emit stateReceived(*st);
    return;
  }
  if (const auto* err = std::get_if<ErrorMessage>(&f.message)) {
    emit errorReceived(int(err->code),
                       QString::fromUtf8(err->text().data(), qsizetype(err->text().size())));
    if (err->code == ErrorCode::NotReady &&
        (state_ == LinkState::Streaming || state_ == LinkState::Lost)) {
      beginHandshake();  // the robot has lost our session (it rebooted)
    }
    return;
  }
  // Host -> robot messages coming back: an echoing line or a loopback. Ignored.
}

bool SerialLink::sendVelocity(const Command& u, std::uint32_t seq) {
  if (state_ != LinkState::Streaming) return false;
  if (!u.allFinite()) {
    sendStop(seq);
    return false;
  }
  last_command_seq_ = seq;
  since_velocity_.start();
  idle_stop_sent_ = false;
  enqueue(VelocityCommand{seq, float(u[0]), float(u[1]), float(u[2]), float(u[3])});
  return true;
}

bool SerialLink::sendGripper(GripperAction action, std::uint32_t seq) {
  if (state_ != LinkState::Streaming) return false;
  last_command_seq_ = seq;
  enqueue(GripperCommand{seq, action});
  return true;
}

bool SerialLink::sendStop(std::uint32_t seq) {
  if (!port_.isOpen()) return false;
  last_command_seq_ = seq;
  idle_stop_sent_ = true;
  // Queued velocities would restart the motion after the stop: they go.
  const auto before = queue_.size();
  std::erase_if(queue_, [](const Message& m) {
    return isVelocity(m) || std::holds_alternative<StopCommand>(m);
  });
  stats_.dropped += before - queue_.size();
  queue_.push_front(StopCommand{seq});
  pump();
  scheduleStats();
  return true;
}

void SerialLink::enqueue(const Message& m) {
  if (!port_.isOpen()) return;
  while (queue_.size() >= std::size_t(settings_.queue_length)) {
    // Oldest velocity first, then heartbeats, then anything but a Stop; Stop is never dropped.
    auto victim = std::find_if(queue_.begin(), queue_.end(), isVelocity);
    if (victim == queue_.end()) victim = std::find_if(queue_.begin(), queue_.end(), isDroppable);
    if (victim == queue_.end()) {
      victim = std::find_if(queue_.begin(), queue_.end(), [](const Message& q) {
        return !std::holds_alternative<StopCommand>(q);
      });
    }
    if (victim == queue_.end()) {
      ++stats_.dropped;  // the queue is all Stops (at most one): the new frame goes
      scheduleStats();
      return;
    }
    queue_.erase(victim);
    ++stats_.dropped;
  }
  queue_.push_back(m);
  pump();
  scheduleStats();
}

void SerialLink::pump() {
  std::array<std::uint8_t, kMaxWireFrame> buf;
  while (!queue_.empty() && port_.isOpen() && port_.bytesToWrite() < kPortHighWater) {
    const Message m = queue_.front();
    queue_.pop_front();
    const std::uint16_t seq = tx_seq_++;
    const std::size_t n = encodeFrame(m, seq, buf);
    if (port_.write(reinterpret_cast<const char*>(buf.data()), qint64(n)) != qint64(n)) {
      return;  // the port reported an error; onPortError handles it
    }
    ++stats_.frames_sent;
    stats_.bytes_sent += n;
    since_tx_.start();
    if (tracing()) {
      emit trafficLine(QStringLiteral("TX ") +
                       QString::fromStdString(describe(Frame{kProtocolVersion, seq, m})));
    }
  }
}

void SerialLink::setState(LinkState s) {
  if (s == state_) return;
  qCInfo(lcLink) << "link" << stateName(state_) << "->" << stateName(s);
  state_ = s;
  {
    QMutexLocker lock(&snapshot_mutex_);
    snapshot_.state = s;
  }
  emit linkStateChanged(s, stateName(s));
}

LinkStats SerialLink::stats() const {
  LinkStats s = stats_;
  const DecoderStats& d = decoder_.stats();
  s.frames_received = d.frames;
  s.bytes_received = d.bytes;
  s.crc_errors = d.crc_errors;
  s.malformed = d.malformed;
  s.oversize = d.oversize;
  s.unknown = d.unknown_type + d.bad_version;
  s.resyncs = d.resyncs;
  return s;
}

LinkSnapshot SerialLink::snapshot() const {
  QMutexLocker lock(&snapshot_mutex_);
  return snapshot_;
}

void SerialLink::scheduleStats() {
  if (!stats_timer_.isActive()) stats_timer_.start(kStatsIntervalMs);
}

void SerialLink::publishStats() {
  const LinkStats s = stats();
  {
    QMutexLocker lock(&snapshot_mutex_);
    if (snapshot_.stats == s) return;
    snapshot_.stats = s;
  }
  emit statsChanged(s);
}

bool SerialLink::tracing() const {
  static const QMetaMethod signal = QMetaMethod::fromSignal(&SerialLink::trafficLine);
  return isSignalConnected(signal);
}

}  // namespace visgrasp::robot
