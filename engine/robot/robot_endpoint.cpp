// Robot end of protocol v2 (see robot_endpoint.h, docs/protocol.md section 3).
#include "robot/robot_endpoint.h"

#include <fcntl.h>
#include <stdlib.h>
#include <termios.h>
#include <unistd.h>

#include <QLoggingCategory>
#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstring>

namespace visgrasp::robot {

Q_LOGGING_CATEGORY(lcEndpoint, "visgrasp.endpoint")

namespace {
constexpr int kFdRetryMs = 20;
constexpr qsizetype kMaxFdPending = 64 * 1024;  // a UART with no reader loses bytes too

RobotEndpoint* self(void* ctx) {
  return static_cast<RobotEndpoint*>(ctx);
}

std::uint8_t sensed(GripperState g) {
  switch (g) {
    case GripperState::Open:
      return VG_SENSE_OPEN;
    case GripperState::Closed:
      return VG_SENSE_CLOSED;
    case GripperState::Moving:
      return VG_SENSE_MOVING;
    case GripperState::Holding:
      return VG_SENSE_STALLED;
    default:
      return VG_SENSE_NONE;
  }
}
}  // namespace

// The board functions of the core: trampolines into the endpoint (ctx) with its members.
struct EndpointBoard {
  static const RobotState& m(void* ctx) { return self(ctx)->measured_; }
  static vg_board make(RobotEndpoint* ep) {
    vg_board b{};
    b.ctx = ep;
    b.millis = [](void* ctx) { return std::uint32_t(self(ctx)->clock_.elapsed()); };
    b.uart_read = [](void* ctx) {
      RobotEndpoint* e = self(ctx);
      if (e->rx_taken_ >= e->rx_.size()) return -1;
      return int(e->rx_[e->rx_taken_++]);
    };
    b.uart_write = [](void* ctx, const std::uint8_t* data, std::size_t n) {
      self(ctx)->sendFrame(data, n);
    };
    b.set_wheels = [](void* ctx, float left, float right) {
      RobotEndpoint* e = self(ctx);
      e->wheels_[0] = left;
      e->wheels_[1] = right;
    };
    b.set_joints = [](void* ctx, float d1, float d2) {
      RobotEndpoint* e = self(ctx);
      emit e->motorsDriven(e->wheels_[0], e->wheels_[1], d1, d2);  // after set_wheels
    };
    b.set_gripper = [](void* ctx, std::uint8_t close) { emit self(ctx)->gripperDriven(close); };
    b.read_encoders = [](void* ctx, std::int32_t* l, std::int32_t* r) {
      *l = m(ctx).left_ticks;
      *r = m(ctx).right_ticks;
    };
    b.read_joints = [](void* ctx, float* t1, float* t2) {
      *t1 = m(ctx).theta1;
      *t2 = m(ctx).theta2;
    };
    b.read_gripper = [](void* ctx) { return sensed(m(ctx).gripper); };
    b.read_ranges = [](void* ctx, float* out, std::uint8_t n) {
      for (std::uint8_t i = 0; i < n; ++i) out[i] = m(ctx).ranges[i];
    };
    b.estop = [](void* ctx) { return std::uint8_t((m(ctx).faults & kFaultEstop) != 0); };
    b.faults = [](void* ctx) { return std::uint16_t(m(ctx).faults & ~kFaultEstop); };
    b.event = [](void* ctx, const vg_event* e) { self(ctx)->onEvent(*e); };
    return b;
  }
};

RobotEndpoint::RobotEndpoint(EndpointSettings settings, QObject* parent)
    : QObject(parent), settings_(std::move(settings)), rng_(settings_.faults.seed) {
  qRegisterMetaType<VelocityCommand>();
  qRegisterMetaType<Hello>();
  qRegisterMetaType<StopReason>();
  qRegisterMetaType<GripperAction>();
  clock_.start();
  config_.firmware = settings_.firmware.c_str();
  config_.robot_id = settings_.robot_id;
  config_.capabilities = settings_.capabilities;
  config_.range_sensors = settings_.range_sensors;
  config_.default_command_timeout_ms = settings_.default_command_timeout_ms;
  config_.default_state_period_ms = settings_.default_state_period_ms;
  config_.wheel_radius = settings_.wheel_radius;
  config_.wheel_base = settings_.wheel_base;
  std::copy(settings_.limits.begin(), settings_.limits.end(), config_.limits);
  config_.gripper_timeout_ms = settings_.gripper_timeout_ms;
  board_ = EndpointBoard::make(this);
  vg_robot_init(&core_, &config_, &board_);
  tick_.setSingleShot(true);
  tick_.setTimerType(Qt::PreciseTimer);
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
  connect(&tick_, &QTimer::timeout, this, &RobotEndpoint::poll);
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
  tick_.stop();
  close_timer_.stop();
  fd_retry_timer_.stop();
  vg_robot_end_session(&core_);  // stops the motors (StopReason::Closed if they were moving)
  read_notifier_.reset();
  write_notifier_.reset();
  fd_pending_.clear();
  rx_frame_.clear();
  rx_.clear();
  rx_taken_ = 0;
  if (fd_ >= 0 && own_fd_) ::close(fd_);
  fd_ = -1;
  if (port_.isOpen()) port_.close();
  if (was_open) emit transportClosed();
}

void RobotEndpoint::setFaults(const FaultInjection& f) {
  settings_.faults = f;
  rng_.seed(f.seed);
}

void RobotEndpoint::setMeasuredState(const RobotState& s) {
  measured_ = s;
  poll();  // the E-stop input may have changed
}

const EndpointStats& RobotEndpoint::stats() const {
  const vg_counters& c = core_.counters;
  DecoderStats& rx = stats_.rx;
  rx.bytes = c.bytes;
  rx.frames = c.frames;
  rx.crc_errors = c.crc_errors;
  rx.malformed = c.malformed;
  rx.oversize = c.oversize;
  rx.bad_version = c.bad_version;
  rx.unknown_type = c.unknown_type;
  rx.resyncs = rx.errors();
  rx.bytes_skipped = c.bytes_skipped;
  stats_.watchdog_stops = c.watchdog_stops;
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

void RobotEndpoint::sendFrame(const std::uint8_t* data, std::size_t n) {
  if (settings_.faults.silent || !isOpen()) return;
  std::array<std::uint8_t, kMaxWireFrame> buf;
  std::copy_n(data, std::min(n, buf.size()), buf.begin());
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
  if (settings_.faults.rx_corrupt <= 0) {
    rx_.insert(rx_.end(), data.begin(), data.end());
  } else {
    // A line that damages frames on the way in: whole frames, one bit each, then decoded.
    for (const std::uint8_t b : data) {
      rx_frame_.push_back(b);
      if (b != 0 && rx_frame_.size() < kMaxEncodedFrame + 1) continue;
      if (rx_frame_.size() > 1 && b == 0 && draw(settings_.faults.rx_corrupt)) {
        ++stats_.rx_corrupted;
        rx_frame_[rng_() % (rx_frame_.size() - 1)] ^= std::uint8_t(1u << (rng_() % 8));
      }
      rx_.insert(rx_.end(), rx_frame_.begin(), rx_frame_.end());
      rx_frame_.clear();
    }
  }
  poll();
}

void RobotEndpoint::poll() {
  if (polling_) return;  // a slot of one of the signals below polled again
  polling_ = true;
  vg_robot_poll(&core_);
  polling_ = false;
  rx_.erase(rx_.begin(), rx_.begin() + std::ptrdiff_t(std::min(rx_taken_, rx_.size())));
  rx_taken_ = 0;
  const std::uint32_t due = vg_robot_due_ms(&core_);
  if (due == UINT32_MAX || !isOpen())
    tick_.stop();
  else
    tick_.start(int(std::min<std::uint32_t>(due, 60000)));
}

void RobotEndpoint::onEvent(const vg_event& e) {
  switch (e.kind) {
    case VG_EVENT_SESSION:
      emit sessionOpened(Hello{e.timeout_ms, e.period_ms, e.nonce});
      return;
    case VG_EVENT_VELOCITY:
      emit velocityApplied(VelocityCommand{e.seq, e.u[0], e.u[1], e.u[2], e.u[3]});
      return;
    case VG_EVENT_STOP: {
      if (e.reason == VG_STOP_WATCHDOG)
        qCInfo(lcEndpoint) << "no command for" << core_.timeout_ms << "ms: motors stopped";
      static constexpr StopReason kReasons[] = {StopReason::StopCommand, StopReason::Watchdog,
                                                StopReason::InvalidCommand, StopReason::NewSession,
                                                StopReason::Closed};
      emit motorsStopped(kReasons[std::min<std::size_t>(e.reason, std::size(kReasons) - 1)], e.seq);
      return;
    }
    case VG_EVENT_GRIPPER:
      emit gripperCommanded(e.action ? GripperAction::Close : GripperAction::Open, e.seq);
      return;
  }
}

}  // namespace visgrasp::robot
