#pragma once
// Real pseudo-terminals for the serial tests: the master side plays the robot's UART, the slave
// /dev/pts/N is what QSerialPort opens, usually through a symlink the test re-points (a new pty
// gets a new name; the host re-opens the same path). Also: a QCoreApplication for the tests and
// an event-driven wait with a deadline.
#include <fcntl.h>
#include <gtest/gtest.h>
#include <termios.h>
#include <unistd.h>

#include <QCoreApplication>
#include <QDeadlineTimer>
#include <QDir>
#include <QTemporaryDir>
#include <cerrno>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "robot/protocol.h"

namespace visgrasp::test {

// The one QCoreApplication of the test binary (created on first use, lives until exit).
inline QCoreApplication* ensureApp() {
  if (!QCoreApplication::instance()) {
    static int argc = 1;
    static char arg0[] = "robot_tests";
    static char* argv[] = {arg0, nullptr};
    new QCoreApplication(argc, argv);  // NOLINT: intentionally lives until exit
  }
  return QCoreApplication::instance();
}

// Runs the event loop until pred() holds or timeout_ms passes; wakes on events, no fixed sleeps.
inline bool waitFor(const std::function<bool()>& pred, int timeout_ms) {
  QDeadlineTimer deadline(timeout_ms);
  while (!pred()) {
    if (deadline.hasExpired()) return pred();
    QCoreApplication::processEvents(QEventLoop::WaitForMoreEvents,
                                    int(std::min<qint64>(10, deadline.remainingTime())));
  }
  return true;
}

// Runs the event loop for ms milliseconds (for checks that something does NOT happen).
inline void runFor(int ms) {
  waitFor([] { return false; }, ms);
}

// A pty pair. The slave is set raw and held open by the fixture, so the master never reads EIO
// while the host's port is closed; closeMaster() makes the device disappear.
class Pty {
 public:
  Pty() {
    master_ = ::posix_openpt(O_RDWR | O_NOCTTY);
    if (master_ < 0 || ::grantpt(master_) != 0 || ::unlockpt(master_) != 0) {
      ADD_FAILURE() << "cannot create a pty: " << std::strerror(errno);
      return;
    }
    const char* name = ::ptsname(master_);
    slave_path_ = name ? name : "";
    slave_ = ::open(slave_path_.c_str(), O_RDWR | O_NOCTTY | O_NONBLOCK);
    if (slave_ < 0) {
      ADD_FAILURE() << "cannot open " << slave_path_ << ": " << std::strerror(errno);
      return;
    }
    termios t{};
    ::tcgetattr(slave_, &t);
    ::cfmakeraw(&t);
    ::tcsetattr(slave_, TCSANOW, &t);
  }
  ~Pty() { closeAll(); }
  Pty(const Pty&) = delete;
  Pty& operator=(const Pty&) = delete;

  int master() const { return master_; }
  int slave() const { return slave_; }  // raw, non-blocking; for tests that play the host
  const std::string& slavePath() const { return slave_path_; }
  // The port disappears: closing the master hangs up every open slave fd.
  void closeAll() {
    if (slave_ >= 0) ::close(slave_);
    if (master_ >= 0) ::close(master_);
    slave_ = master_ = -1;
  }

  // Writes all of bytes to fd (non-blocking fds: retries while the event loop runs).
  static bool writeAll(int fd, const std::vector<std::uint8_t>& bytes) {
    std::size_t done = 0;
    return waitFor(
        [&] {
          const ssize_t n = ::write(fd, bytes.data() + done, bytes.size() - done);
          if (n > 0) done += std::size_t(n);
          return done == bytes.size();
        },
        1000);
  }
  // Throws away what is waiting on fd (which must be non-blocking, as the master is after
  // RobotEndpoint::attachFd).
  static void drainDiscard(int fd) {
    std::uint8_t buf[512];
    while (::read(fd, buf, sizeof buf) > 0) {
    }
  }
  // Reads what is available on a non-blocking fd into the decoder.
  template <class OnFrame>
  static void drain(int fd, robot::Decoder& d, OnFrame&& on_frame) {
    std::uint8_t buf[512];
    ssize_t n;
    while ((n = ::read(fd, buf, sizeof buf)) > 0) d.feed(std::span(buf, std::size_t(n)), on_frame);
  }

 private:
  int master_ = -1, slave_ = -1;
  std::string slave_path_;
};

// The host's end of a serial device, driven by hand, frame by frame: fd is the pty's slave side
// (non-blocking, raw), not owned.
class RawHost {
 public:
  explicit RawHost(int fd) : fd_(fd) {}
  void send(const robot::Message& m) {
    ASSERT_TRUE(Pty::writeAll(fd_, robot::encodeFrame(m, seq_++)));
    ++sent_;
  }
  void sendBytes(const std::vector<std::uint8_t>& b) { ASSERT_TRUE(Pty::writeAll(fd_, b)); }
  void poll() {
    Pty::drain(fd_, decoder_, [this](const robot::Frame& f) { received.push_back(f); });
  }
  // Waits for a frame not seen by an earlier wait that satisfies pred.
  std::optional<robot::Frame> waitForFrame(const std::function<bool(const robot::Frame&)>& pred,
                                           int timeout_ms) {
    std::optional<robot::Frame> found;
    waitFor(
        [&] {
          poll();
          for (; checked_ < received.size(); ++checked_) {
            if (pred(received[checked_])) {
              found = received[checked_++];
              return true;
            }
          }
          return false;
        },
        timeout_ms);
    return found;
  }
  // Waits for a received message of type T satisfying pred.
  template <class T, class Pred>
  std::optional<T> waitForMessage(Pred pred, int timeout_ms) {
    const auto f = waitForFrame(
        [&](const robot::Frame& fr) {
          const auto* m = std::get_if<T>(&fr.message);
          return m && pred(*m);
        },
        timeout_ms);
    if (!f) return std::nullopt;
    return std::get<T>(f->message);
  }
  std::uint64_t framesSent() const { return sent_; }
  std::vector<robot::Frame> received;

 private:
  int fd_;
  std::uint16_t seq_ = 0;
  std::uint64_t sent_ = 0;
  std::size_t checked_ = 0;
  robot::Decoder decoder_;
};

// A stable device path for the host (like /dev/serial/by-id/...), re-pointed to each new pty.
class PtyLink {
 public:
  PtyLink() : path_(dir_.filePath("robot").toStdString()) {}
  const std::string& path() const { return path_; }
  QString qpath() const { return QString::fromStdString(path_); }
  // Atomically re-points the link (symlink to a temporary name, then rename over).
  void pointTo(const Pty& pty) {
    const std::string tmp = path_ + ".new";
    ::unlink(tmp.c_str());
    ASSERT_EQ(::symlink(pty.slavePath().c_str(), tmp.c_str()), 0) << std::strerror(errno);
    ASSERT_EQ(::rename(tmp.c_str(), path_.c_str()), 0) << std::strerror(errno);
  }
  // The device unplugged: its path goes (as a USB adapter's does). Left pointing at the closed
  // pty, it would lead to whatever pty takes that number next: under ctest -j, another test's.
  void unplug() { ::unlink(path_.c_str()); }

 private:
  QTemporaryDir dir_;
  std::string path_;
};

}  // namespace visgrasp::test
