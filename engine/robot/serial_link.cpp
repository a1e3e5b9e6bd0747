// Host end of the robot serial link (see serial_link.h, docs/protocol.md section 3).
#include "robot/serial_link.h"

#include <QLoggingCategory>
#include <QMetaMethod>
#include <QRandomGenerator>
#include <chrono>
#include <cmath>
#include <numbers>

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

Hello helloFor(const LinkSettings& s, std::uint32_t nonce) {
  return Hello{std::uint16_t(std::clamp(s.robot_command_timeout_ms, 0, 65535)),
               std::uint16_t(std::clamp(s.state_period_ms, 0, 65535)), nonce};
}

QString num(double v) {
  return QString::number(v, 'g', 6);
}

// Where a (possibly garbage) identity is shown: printable ASCII only.
QString printable(std::string_view s) {
  QString out;
  for (char c : s) out += (c >= 0x20 && c < 0x7f) ? QChar(c) : QChar('?');
  return out;
}

}  // namespace

StateLimits StateLimits::fromParams(const ParamSet& p) {
  const double margin = p.get("link.joint_margin");
  StateLimits l;
  l.theta1_min = p.get("robot.theta1_min") - margin;
  l.theta1_max = p.get("robot.theta1_max") + margin;
  l.theta2_min = p.get("robot.theta2_min") - margin;
  l.theta2_max = p.get("robot.theta2_max") + margin;
  // A wheel's top speed is the base's top speed plus the turn's share; twice that is implausible.
  const double wheel_speed =
      p.get("robot.v_max") + p.get("robot.w_max") * p.get("robot.wheel_base") / 2;
  l.wheel_counts_per_s = 2 * wheel_speed / (2 * std::numbers::pi * p.get("robot.wheel_radius")) *
                         p.get("robot.wheel_encoder_cpr");
  return l;
}

namespace {}  // namespace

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
  s.limits = StateLimits::fromParams(p);
  return s;
}

SerialLink::SerialLink(QObject* parent) : QObject(parent) {
  qRegisterMetaType<RobotState>();
  qRegisterMetaType<HelloAck>();
  qRegisterMetaType<LinkStats>();
  qRegisterMetaType<LinkState>();
  watchdog_.setSingleShot(true);
  heartbeat_timer_.setSingleShot(true);
  idle_timer_.setSingleShot(true);
  stats_timer_.setSingleShot(true);
  // The line's timing must not drift by the 5 % a coarse timer may: the robot's watchdog is
  // 250 ms and ours 500 ms.
  watchdog_.setTimerType(Qt::PreciseTimer);
  heartbeat_timer_.setTimerType(Qt::PreciseTimer);
  idle_timer_.setTimerType(Qt::PreciseTimer);
  connect(&port_, &QSerialPort::errorOccurred, this, &SerialLink::onPortError);
  connect(&port_, &QSerialPort::readyRead, this, &SerialLink::onReadyRead);
  connect(&port_, &QSerialPort::bytesWritten, this, &SerialLink::pump);
  connect(&retry_timer_, &QTimer::timeout, this, &SerialLink::onRetryTimer);
  connect(&watchdog_, &QTimer::timeout, this, &SerialLink::onWatchdog);
  connect(&heartbeat_timer_, &QTimer::timeout, this, &SerialLink::onHeartbeatTimer);
  connect(&idle_timer_, &QTimer::timeout, this, &SerialLink::onIdleTimer);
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
    case LinkState::Refused:
      return tr("refused");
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
  heartbeat_timer_.setInterval(std::max(5, settings_.heartbeat_period_ms));
  idle_timer_.setInterval(std::max(5, settings_.robot_command_timeout_ms));
  watchdog_.setInterval(std::max(10, settings_.watchdog_timeout_ms));
  was_streaming_ = false;
  nonce_ = 0;
  while (nonce_ == 0) nonce_ = QRandomGenerator::system()->generate();
  identity_.reset();
  foreign_reported_ = false;
  last_state_.reset();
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
  idle_timer_.stop();
  if (port_.isOpen()) {
    // The last frame the robot gets from us is a Stop, on the wire before the port closes
    // (bounded wait: a line that cannot take 14 bytes in 100 ms is gone anyway, and the robot's
    // own watchdog stops it then).
    const auto stop = encodeFrame(StopCommand{last_command_seq_}, tx_seq_++);
    port_.write(reinterpret_cast<const char*>(stop.data()), qint64(stop.size()));
    ++stats_.frames_sent;
    stats_.bytes_sent += stop.size();
    port_.flush();
    while (port_.bytesToWrite() > 0 && port_.waitForBytesWritten(100)) {
    }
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

QString SerialLink::portErrorText(QSerialPort::SerialPortError error) {
  switch (error) {
    case QSerialPort::NoError:
      return {};
    case QSerialPort::DeviceNotFoundError:
      return tr("no such device");
    case QSerialPort::PermissionError:
      return tr(
          "permission denied (another program has it open, or you are not in the "
          "dialout group)");
    case QSerialPort::OpenError:
      return tr("already open");
    case QSerialPort::ResourceError:
      return tr("the device went away (unplugged, or the robot closed the line)");
    case QSerialPort::WriteError:
      return tr("cannot write to the device");
    case QSerialPort::ReadError:
      return tr("cannot read from the device");
    case QSerialPort::UnsupportedOperationError:
      return tr("the device does not support these settings");
    case QSerialPort::TimeoutError:
      return tr("timed out");
    case QSerialPort::NotOpenError:
      return tr("not open");
    case QSerialPort::UnknownError:
      break;
  }
  return tr("unknown error");
}

void SerialLink::onPortError(QSerialPort::SerialPortError error) {
  if (error == QSerialPort::NoError || error == QSerialPort::TimeoutError) return;
  const QString message =
      tr("%1: %2 (%3)").arg(settings_.port, portErrorText(error), port_.errorString());
  if (message != last_port_error_) {  // once per kind of failure, not once per retry
    last_port_error_ = message;
    qCWarning(lcLink) << "port error" << error << message;
    emit portError(message);
  }
  if (state_ == LinkState::Closed || state_ == LinkState::Refused) return;
  watchdog_.stop();
  heartbeat_timer_.stop();
  idle_timer_.stop();
  closePort();
  setState(LinkState::Reconnecting);
  retry_timer_.start();
}

void SerialLink::beginHandshake() {
  setState(LinkState::Handshaking);
  watchdog_.stop();
  heartbeat_timer_.stop();
  idle_timer_.stop();
  unanswered_hellos_ = 0;
  queue_.clear();
  last_state_.reset();  // nothing of an earlier session is believed in the next
  {
    QMutexLocker lock(&snapshot_mutex_);
    snapshot_.robot.reset();
  }
  const char flush = 0;  // ends any half-received frame at the robot
  port_.write(&flush, 1);
  ++stats_.bytes_sent;
  enqueue(helloFor(settings_, nonce_));
  retry_timer_.start();
}

void SerialLink::enterStreaming() {
  retry_timer_.stop();
  unanswered_hellos_ = 0;
  was_streaming_ = true;
  idle_stop_sent_ = true;  // the robot is at rest after Hello
  idle_timer_.stop();
  watchdog_.start();
  heartbeat_timer_.start();
  setState(LinkState::Streaming);
}

void SerialLink::refuse(const QString& reason) {
  qCWarning(lcLink) << "refused:" << reason;
  retry_timer_.stop();
  watchdog_.stop();
  heartbeat_timer_.stop();
  idle_timer_.stop();
  sendStop(last_command_seq_);
  setState(LinkState::Refused);
  emit sessionRefused(reason);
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
        enqueue(helloFor(settings_, nonce_));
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
  idle_timer_.stop();
  sendStop(last_command_seq_);  // in case only the robot's transmit side failed
  unanswered_hellos_ = 0;
  setState(LinkState::Lost);
  retry_timer_.start();
}

void SerialLink::onHeartbeatTimer() {
  // Nothing was sent for a heartbeat period (the timer restarts with every frame sent).
  if (state_ == LinkState::Streaming && queue_.empty()) enqueue(Heartbeat{});
}

void SerialLink::onIdleTimer() {
  // The engine stopped commanding: stop the robot rather than keep its last velocity alive.
  if (state_ == LinkState::Streaming && !idle_stop_sent_) sendStop(last_command_seq_);
}

void SerialLink::onReadyRead() {
  const QByteArray data = port_.readAll();
  const std::uint64_t errors_before = decoder_.stats().errors();
  decoder_.feed(
      std::span(reinterpret_cast<const std::uint8_t*>(data.constData()), std::size_t(data.size())),
      [this](const Frame& f) { handleFrame(f); },
      [this](std::uint8_t version) {
        if (foreign_reported_) return;  // once per open(): a robot of another version says so every frame
        foreign_reported_ = true;
        emit errorReceived(int(ErrorCode::UnsupportedVersion),
                           tr("the robot speaks protocol v%1, this host v%2: update the robot's "
                              "firmware (docs/protocol.md)")
                               .arg(version)
                               .arg(kProtocolVersion));
      });
  const std::uint64_t bad = decoder_.stats().errors() - errors_before;
  if (bad > 0 && tracing()) emit trafficLine(tr("RX %n bad frame(s) skipped", "", int(bad)));
  scheduleStats();
}

void SerialLink::handleFrame(const Frame& f) {
  if (tracing()) emit trafficLine(QStringLiteral("RX ") + QString::fromStdString(describe(f)));
  const bool is_ack = std::holds_alternative<HelloAck>(f.message);
  if (last_rx_seq_ && !is_ack) {
    const std::uint16_t ahead = std::uint16_t(f.seq - *last_rx_seq_);
    if (ahead == 0 || ahead >= 0x8000) {
      ++stats_.rx_out_of_order;  // late (delayed, reordered) or repeated: older than we have
      if (std::holds_alternative<RobotState>(f.message)) return;  // never go back in time
    } else {
      stats_.rx_seq_gaps += ahead - 1u;
      last_rx_seq_ = f.seq;
    }
  } else {
    last_rx_seq_ = f.seq;  // first frame, or a HelloAck (a rebooted robot restarts its count)
  }

  if (state_ == LinkState::Refused) return;  // until the operator opens the link again
  if (const auto* ack = std::get_if<HelloAck>(&f.message)) {
    acceptHello(*ack);
    return;
  }
  if (const auto* st = std::get_if<RobotState>(&f.message)) {
    acceptState(*st);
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

void SerialLink::acceptHello(const HelloAck& ack) {
  if (state_ != LinkState::Handshaking && state_ != LinkState::Lost) return;  // a repeated answer
  if (ack.nonce != nonce_) {
    // Not an answer to our Hello: a session of another host, or a stale answer on a reused
    // device. Not believed.
    ++stats_.refused_acks;
    scheduleStats();
    return;
  }
  const std::pair<std::string, std::uint32_t> identity{std::string(ack.firmwareName()),
                                                       ack.robot_id};
  if (identity_ && *identity_ != identity) {
    refuse(tr("another robot answered on %1: \"%2\" #%3, where \"%4\" #%5 was driven; "
              "connect again to accept it")
               .arg(settings_.port, printable(identity.first))
               .arg(identity.second)
               .arg(printable(identity_->first))
               .arg(identity_->second));
    return;
  }
  if (3 * int(ack.state_period_ms) > settings_.watchdog_timeout_ms) {
    refuse(tr("the robot sends its state every %1 ms; this host needs one at least every %2 ms "
              "(a third of link.watchdog_timeout, %3 ms) to watch the robot")
               .arg(ack.state_period_ms)
               .arg(settings_.watchdog_timeout_ms / 3)
               .arg(settings_.watchdog_timeout_ms));
    return;
  }
  const bool first = !identity_;
  identity_ = identity;
  ranges_ = ack.range_sensors;
  last_state_.reset();
  {
    QMutexLocker lock(&snapshot_mutex_);
    snapshot_.hello = ack;
    snapshot_.robot.reset();
  }
  emit helloReceived(ack, first);
  enterStreaming();
}

void SerialLink::acceptState(const RobotState& st) {
  // A State counts only within a session we opened (after our HelloAck); one of an earlier
  // session, before the HelloAck, is ignored. While Lost the session may have survived.
  if (state_ != LinkState::Streaming && state_ != LinkState::Lost) return;
  const qint64 now = nowNs();
  const double host_dt = last_state_ ? double(now - last_state_ns_) * 1e-9 : 0.0;
  const QString wrong =
      implausible(st, last_state_ ? &*last_state_ : nullptr, host_dt, settings_.limits, ranges_);
  if (!wrong.isEmpty()) {
    // Never believed, and the robot is stopped: what it says of itself is not to be trusted.
    ++stats_.refused_states;
    scheduleStats();
    sendStop(last_command_seq_);
    emit stateRefused(wrong);
    return;
  }
  if (state_ == LinkState::Lost) enterStreaming();  // the robot is back and its session survived
  watchdog_.start();
  last_state_ = st;
  last_state_ns_ = now;
  {
    QMutexLocker lock(&snapshot_mutex_);
    snapshot_.robot = st;
    snapshot_.robot_state_received_ns = now;
  }
  emit stateReceived(st);
}

QString SerialLink::implausible(const RobotState& s, const RobotState* previous, double host_dt,
                                const StateLimits& limits, int ranges) {
  auto outside = [](const char* field, double v, double lo, double hi) {
    return tr("%1 = %2 rad, outside %3..%4").arg(QLatin1String(field), num(v), num(lo), num(hi));
  };
  if (!std::isfinite(s.theta1) || s.theta1 < limits.theta1_min || s.theta1 > limits.theta1_max)
    return outside("theta1", s.theta1, limits.theta1_min, limits.theta1_max);
  if (!std::isfinite(s.theta2) || s.theta2 < limits.theta2_min || s.theta2 > limits.theta2_max)
    return outside("theta2", s.theta2, limits.theta2_min, limits.theta2_max);
  if (int(s.range_count) != ranges)
    return tr("%1 range readings where HelloAck announced %2").arg(s.range_count).arg(ranges);
  for (std::size_t i = 0; i < s.range_count; ++i) {
    if (!std::isfinite(s.ranges[i]) || s.ranges[i] < 0)
      return tr("range[%1] = %2 m").arg(i).arg(num(s.ranges[i]));
  }
  if (!previous) return {};  // the first State of a session is the baseline of the next ones
  const std::uint32_t dt_us = s.time_us - previous->time_us;  // modulo 2^32: the clock wraps
  if (dt_us >= 0x80000000u)
    return tr("time_us = %1 went back from %2").arg(s.time_us).arg(previous->time_us);
  // The robot's clock says how long the wheels had, but no longer than we waited (plus the
  // line's jitter): a clock that jumps ahead does not excuse a jump of the counts. 50 ms more
  // for a robot that reads its encoders and its clock at slightly different moments.
  const double dt = std::min(double(dt_us) * 1e-6, host_dt + 0.25) + 0.05;
  const double allowed = limits.wheel_counts_per_s * dt + 2;
  const std::int32_t left[2] = {s.left_ticks, s.right_ticks};
  const std::int32_t before[2] = {previous->left_ticks, previous->right_ticks};
  for (int w = 0; w < 2; ++w) {
    const auto jump = std::int32_t(std::uint32_t(left[w]) - std::uint32_t(before[w]));  // wraps
    if (std::abs(double(jump)) > allowed) {
      return tr("%1 jumped by %2 counts in %3 ms (at most %4 are plausible)")
          .arg(QLatin1String(w == 0 ? "left_ticks" : "right_ticks"))
          .arg(jump)
          .arg(num(dt * 1000))
          .arg(num(std::floor(allowed)));
    }
  }
  return {};
}

bool SerialLink::sendVelocity(const Command& u, std::uint32_t seq) {
  if (state_ != LinkState::Streaming) return false;
  if (!u.allFinite()) {
    sendStop(seq);
    return false;
  }
  // No motion on stale or missing state: a velocity needs a plausible State of this session
  // younger than the link watchdog.
  if (!last_state_ || nowNs() - last_state_ns_ > qint64(settings_.watchdog_timeout_ms) * 1000000) {
    ++stats_.held_commands;
    if (!idle_stop_sent_) sendStop(seq);
    scheduleStats();
    return false;
  }
  last_command_seq_ = seq;
  idle_timer_.start();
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
  idle_timer_.stop();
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
    heartbeat_timer_.start();  // the next heartbeat is due a period after this frame
    noteTx();
    if (tracing()) {
      emit trafficLine(QStringLiteral("TX ") +
                       QString::fromStdString(describe(Frame{kProtocolVersion, seq, m})));
    }
  }
}

void SerialLink::noteTx() {
  const qint64 now = nowNs();
  if (state_ == LinkState::Streaming && last_tx_ns_ > 0) {
    const qint64 gap_us = (now - last_tx_ns_) / 1000;
    stats_.tx_gap_max_us = std::max<quint64>(stats_.tx_gap_max_us, quint64(gap_us));
    QMutexLocker lock(&snapshot_mutex_);
    if (gap_histogram_.empty()) gap_histogram_.assign(kGapBins, 0);
    ++gap_histogram_[std::size_t(std::min<qint64>(gap_us / 1000, kGapBins - 1))];
  }
  last_tx_ns_ = state_ == LinkState::Streaming ? now : 0;
}

std::vector<quint64> SerialLink::txGapHistogram() const {
  QMutexLocker lock(&snapshot_mutex_);
  return gap_histogram_.empty() ? std::vector<quint64>(kGapBins, 0) : gap_histogram_;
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
