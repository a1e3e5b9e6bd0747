// Robot end of protocol v2 (see robot_endpoint.h, docs/protocol.md section 3).
#include "robot/robot_endpoint.h"

#include <fcntl.h>
#include <stdlib.h>
#include <termios.h>
#include <unistd.h>

#include <QLoggingCategory>
#include <cerrno>
#include <cmath>
#include <cstring>
#include <string>

namespace visgrasp::robot {

Q_LOGGING_CATEGORY(lcEndpoint, "visgrasp.endpoint")

namespace {
constexpr int kFdRetryMs = 20;
constexpr qsizetype kMaxFdPending = 64 * 1024;  // a UART with no reader loses bytes too
constexpr std::uint16_t kMinTimeoutMs = 50, kMaxTimeoutMs = 2000;
constexpr std::uint16_t kMinPeriodMs = 5, kMaxPeriodMs = 1000;
}  // namespace

RobotEndpoint::RobotEndpoint(EndpointSettings settings, QObject* parent)
    : QObject(parent), settings_(std::move(settings)), rng_(settings_.faults.seed) {
  qRegisterMetaType<VelocityCommand>();
  qRegisterMetaType<Hello>();
  qRegisterMetaType<StopReason>();
  qRegisterMetaType<GripperAction>();
  clock_.start();
  command_timeout_ms_ = settings_.default_command_timeout_ms;
  state_period_ms_ = settings_.default_state_period_ms;
  watchdog_.setSingleShot(true);
  close_timer_.setSingleShot(true);
  fd_retry_timer_.setSingleShot(true);
  connect(&port_, &QSerialPort::readyRead, this, [this] {
    const QByteArray data = port_.readAll();
    onBytes({reinterpret_cast<const std::uint8_t*>(data.constData()), std::size_t(data.size())});
  });
  connect(&port_, &QSerialPort::errorOccurred, this, [this](QSerialPort::SerialPortError e) {
    if (e == QSerialPort::NoError || e == QSerialPort::TimeoutError || !port_.isOpen()) return;
    qCWarning(lcEndpoint) << "port error" << port_.errorString();
    close();
  });
  connect(&state_timer_, &QTimer::timeout, this, &RobotEndpoint::sendState);
  connect(&watchdog_, &QTimer::timeout, this, &RobotEndpoint::onWatchdog);
  connect(&close_timer_, &QTimer::timeout, this, &RobotEndpoint::close);
  connect(&fd_retry_timer_, &QTimer::timeout, this, [this] {
    if (read_notifier_) read_notifier_->setEnabled(true);
  });
}

RobotEndpoint::~RobotEndpoint() {
  close();
}

bool RobotEndpoint::openSerial(const QString& port, qint32 baud, QString* error) {
  close();
  port_.setPortName(port);
  port_.setBaudRate(baud);
  port_.setDataBits(QSerialPort::Data8);
  port_.setParity(QSerialPort::NoParity);
  port_.setStopBits(QSerialPort::OneStop);
  port_.setFlowControl(QSerialPort::NoFlowControl);
  if (!port_.open(QIODevice::ReadWrite)) {
    if (error) *error = tr("cannot open %1: %2").arg(port, port_.errorString());
    return false;
  }
  if (settings_.faults.close_after_s > 0) {
    close_timer_.start(int(std::lround(settings_.faults.close_after_s * 1000)));
  }
  return true;
}

bool RobotEndpoint::attachFd(int fd, bool take_ownership) {
  close();
  if (fd < 0) return false;
  const int flags = ::fcntl(fd, F_GETFL);
  if (flags < 0 || ::fcntl(fd, F_SETFL, flags | O_NONBLOCK) < 0) return false;
  fd_ = fd;
  own_fd_ = take_ownership;
  // Children, so that moveToThread() takes them along.
  read_notifier_ = std::make_unique<QSocketNotifier>(fd, QSocketNotifier::Read, this);
  write_notifier_ = std::make_unique<QSocketNotifier>(fd, QSocketNotifier::Write, this);
  write_notifier_->setEnabled(false);
  connect(read_notifier_.get(), &QSocketNotifier::activated, this, &RobotEndpoint::readFd);
  connect(write_notifier_.get(), &QSocketNotifier::activated, this, &RobotEndpoint::flushFd);
  if (settings_.faults.close_after_s > 0) {
    close_timer_.start(int(std::lround(settings_.faults.close_after_s * 1000)));
  }
  return true;
}

bool RobotEndpoint::openPty(QString* slave_path, QString* error) {
  const int fd = ::posix_openpt(O_RDWR | O_NOCTTY);
  char name[128] = {};
  if (fd < 0 || ::grantpt(fd) != 0 || ::unlockpt(fd) != 0 || ::ptsname_r(fd, name, sizeof name)) {
    if (error)
      *error =
          tr("cannot open a pseudo-terminal: %1").arg(QString::fromLocal8Bit(std::strerror(errno)));
    if (fd >= 0) ::close(fd);
    return false;
  }
  // Raw mode for whoever opens the slave next (no echo, no line discipline).
  if (const int slave = ::open(name, O_RDWR | O_NOCTTY); slave >= 0) {
    termios t{};
    if (::tcgetattr(slave, &t) == 0) {
      ::cfmakeraw(&t);
      ::tcsetattr(slave, TCSANOW, &t);
    }
    ::close(slave);
  }
  *slave_path = QString::fromLocal8Bit(name);
  return attachFd(fd, true);
}

bool RobotEndpoint::isOpen() const {
  return fd_ >= 0 || port_.isOpen();
}

void RobotEndpoint::close() {
  const bool was_open = isOpen();
  state_timer_.stop();
  watchdog_.stop();
  close_timer_.stop();
  fd_retry_timer_.stop();
  if (moving_) stopMotors(StopReason::Closed);
  session_ = false;
  read_notifier_.reset();
  write_notifier_.reset();
  fd_pending_.clear();
  rx_frame_.clear();
  if (fd_ >= 0 && own_fd_) ::close(fd_);
  fd_ = -1;
  if (port_.isOpen()) port_.close();
  decoder_.reset();
  if (was_open) emit transportClosed();
}

void RobotEndpoint::setFaults(const FaultInjection& f) {
  settings_.faults = f;
  rng_.seed(f.seed);
}

const EndpointStats& RobotEndpoint::stats() const {
  stats_.rx = decoder_.stats();
  return stats_;
}

bool RobotEndpoint::draw(double share) {
  return share > 0 && std::uniform_real_distribution<double>(0.0, 1.0)(rng_) < share;
}

void RobotEndpoint::readFd() {
  std::array<std::uint8_t, 512> buf;
  for (;;) {
    const ssize_t n = ::read(fd_, buf.data(), buf.size());
    if (n > 0) {
      host_present_ = true;
      onBytes({buf.data(), std::size_t(n)});
      if (fd_ < 0) return;  // closed while handling
      continue;
    }
    if (n < 0 && (errno == EAGAIN || errno == EINTR)) return;
    // EOF or EIO: nobody holds the other side of the pty right now (everything the host wrote
    // before it closed has been read). Poll again shortly instead of spinning on a permanently
    // readable fd.
    if (host_present_) {
      host_present_ = false;
      emit hostHungUp();
    }
    if (read_notifier_) read_notifier_->setEnabled(false);
    fd_retry_timer_.start(kFdRetryMs);
    return;
  }
}

void RobotEndpoint::flushFd() {
  while (fd_ >= 0 && !fd_pending_.isEmpty()) {
    const ssize_t n = ::write(fd_, fd_pending_.constData(), std::size_t(fd_pending_.size()));
    if (n > 0) {
      fd_pending_.remove(0, qsizetype(n));
      continue;
    }
    if (n < 0 && (errno == EAGAIN || errno == EINTR)) break;
    fd_pending_.clear();  // EIO: no reader; the bytes are lost as on an unplugged line
  }
  if (write_notifier_) write_notifier_->setEnabled(!fd_pending_.isEmpty());
}

void RobotEndpoint::writeBytes(const std::uint8_t* data, std::size_t n) {
  if (port_.isOpen()) {
    port_.write(reinterpret_cast<const char*>(data), qint64(n));
    return;
  }
  if (fd_ < 0) return;
  if (fd_pending_.size() + qsizetype(n) > kMaxFdPending) return;
  fd_pending_.append(reinterpret_cast<const char*>(data), qsizetype(n));
  flushFd();
}

void RobotEndpoint::send(const Message& m) {
  if (settings_.faults.silent || !isOpen()) return;
  std::array<std::uint8_t, kMaxWireFrame> buf;
  const std::size_t n = encodeFrame(m, tx_seq_++, buf);
  ++stats_.frames_sent;
  if (draw(settings_.faults.tx_drop)) {
    ++stats_.dropped;
    return;
  }
  if (draw(settings_.faults.tx_corrupt)) {
    ++stats_.corrupted;
    buf[rng_() % (n - 1)] ^= std::uint8_t(1u << (rng_() % 8));  // data bytes, not the delimiter
  }
  if (draw(settings_.faults.tx_delay)) {
    ++stats_.delayed;
    QByteArray late(reinterpret_cast<const char*>(buf.data()), qsizetype(n));
    QTimer::singleShot(settings_.faults.delay_ms, this, [this, late] {
      if (!settings_.faults.silent) {
        writeBytes(reinterpret_cast<const std::uint8_t*>(late.constData()),
                   std::size_t(late.size()));
      }
    });
    return;
  }
  writeBytes(buf.data(), n);
}

void RobotEndpoint::onBytes(std::span<const std::uint8_t> data) {
  auto deliver = [this](const Frame& f) {
    if (draw(settings_.faults.rx_drop)) {
      ++stats_.rx_dropped;
      return;
    }
    handleFrame(f);
  };
  // A good frame of another protocol version: say why this robot will not talk.
  auto foreign = [this](std::uint8_t) {
    sendError(ErrorCode::UnsupportedVersion,
              "this robot speaks protocol v" + std::to_string(kProtocolVersion));
  };
  if (settings_.faults.rx_corrupt <= 0) {
    decoder_.feed(data, deliver, foreign);
    return;
  }
  // A line that damages frames on the way in: whole frames, one bit each, then decoded.
  for (const std::uint8_t b : data) {
    rx_frame_.push_back(b);
    if (b != 0 && rx_frame_.size() < kMaxEncodedFrame + 1) continue;
    if (rx_frame_.size() > 1 && b == 0 && draw(settings_.faults.rx_corrupt)) {
      ++stats_.rx_corrupted;
      rx_frame_[rng_() % (rx_frame_.size() - 1)] ^= std::uint8_t(1u << (rng_() % 8));
    }
    decoder_.feed(rx_frame_, deliver, foreign);
    rx_frame_.clear();
    if (fd_ < 0 && !port_.isOpen()) return;  // closed while handling
  }
}

void RobotEndpoint::handleFrame(const Frame& f) {
  auto notReady = [this] { sendError(ErrorCode::NotReady, "no session: send Hello first"); };
  if (const auto* hello = std::get_if<Hello>(&f.message)) {
    if (moving_) stopMotors(StopReason::NewSession);
    command_timeout_ms_ = hello->command_timeout_ms
                              ? std::clamp(hello->command_timeout_ms, kMinTimeoutMs, kMaxTimeoutMs)
                              : settings_.default_command_timeout_ms;
    state_period_ms_ = hello->state_period_ms
                           ? std::clamp(hello->state_period_ms, kMinPeriodMs, kMaxPeriodMs)
                           : settings_.default_state_period_ms;
    session_ = true;
    timeout_fault_ = invalid_fault_ = false;
    HelloAck ack;
    ack.capabilities = settings_.capabilities;
    ack.range_sensors =
        std::uint8_t(std::min<std::size_t>(settings_.range_sensors, kMaxRangeSensors));
    ack.command_timeout_ms = command_timeout_ms_;
    ack.state_period_ms = state_period_ms_;
    ack.setFirmwareName(settings_.firmware);
    ack.nonce = hello->nonce;
    ack.robot_id = settings_.robot_id;
    send(ack);
    state_timer_.start(state_period_ms_);
    armWatchdog();
    emit sessionOpened(*hello);
    return;
  }
  if (std::holds_alternative<Heartbeat>(f.message)) {
    if (session_) armWatchdog();
    return;
  }
  if (const auto* stop = std::get_if<StopCommand>(&f.message)) {
    if (session_) armWatchdog();
    last_command_seq_ = stop->seq;
    invalid_fault_ = false;
    stopMotors(StopReason::StopCommand);
    return;
  }
  if (const auto* v = std::get_if<VelocityCommand>(&f.message)) {
    if (!session_) return notReady();
    armWatchdog();
    if (!std::isfinite(v->v) || !std::isfinite(v->w) || !std::isfinite(v->dtheta1) ||
        !std::isfinite(v->dtheta2)) {
      return rejectCommand("non-finite velocity: motors stopped");
    }
    last_command_seq_ = v->seq;
    timeout_fault_ = invalid_fault_ = false;
    moving_ = v->v != 0 || v->w != 0 || v->dtheta1 != 0 || v->dtheta2 != 0;
    emit velocityApplied(*v);
    return;
  }
  if (const auto* g = std::get_if<GripperCommand>(&f.message)) {
    if (!session_) return notReady();
    armWatchdog();
    if (g->action != GripperAction::Open && g->action != GripperAction::Close) {
      return rejectCommand("unknown gripper action: motors stopped");
    }
    last_command_seq_ = g->seq;
    invalid_fault_ = false;
    emit gripperCommanded(g->action, g->seq);
    return;
  }
  // HelloAck, State, Error are robot -> host: ignored here.
}

void RobotEndpoint::sendState() {
  if (!session_) return;
  RobotState s = measured_;
  s.time_us = std::uint32_t(std::uint64_t(clock_.nsecsElapsed()) / 1000u);
  s.last_command_seq = last_command_seq_;
  if (timeout_fault_) s.faults |= kFaultCommandTimeout;
  if (invalid_fault_) s.faults |= kFaultInvalidCommand;
  s.range_count = std::uint8_t(std::min<std::size_t>(settings_.range_sensors, kMaxRangeSensors));
  send(s);
}

void RobotEndpoint::onWatchdog() {
  if (!session_) return;
  timeout_fault_ = true;
  if (!moving_) return;
  ++stats_.watchdog_stops;
  qCInfo(lcEndpoint) << "no command for" << command_timeout_ms_ << "ms: motors stopped";
  stopMotors(StopReason::Watchdog);
  sendError(ErrorCode::CommandTimeout, "no command in time: motors stopped");
}

void RobotEndpoint::rejectCommand(std::string_view text) {
  invalid_fault_ = true;
  stopMotors(StopReason::InvalidCommand);
  sendError(ErrorCode::InvalidCommand, text);
}

void RobotEndpoint::sendError(ErrorCode code, std::string_view text) {
  ErrorMessage e;
  e.code = code;
  e.setText(text);
  send(e);
}

void RobotEndpoint::stopMotors(StopReason reason) {
  moving_ = false;
  emit motorsStopped(reason, last_command_seq_);
}

}  // namespace visgrasp::robot
