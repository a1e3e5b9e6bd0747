#include "runtime/termination.h"

#include <sys/socket.h>
#include <unistd.h>

#include <csignal>

namespace visgrasp::runtime {

namespace {
int g_fds[2] = {-1, -1};  // [0]: read end (Qt), [1]: write end (the handler)
constexpr int kSignals[] = {SIGINT, SIGTERM, SIGHUP};

void onSignal(int signo) {
  const unsigned char b = static_cast<unsigned char>(signo);
  [[maybe_unused]] const ssize_t n = ::write(g_fds[1], &b, 1);  // async-signal-safe
}
}  // namespace

TerminationSignals::TerminationSignals(QObject* parent) : QObject(parent) {
  if (::socketpair(AF_UNIX, SOCK_STREAM | SOCK_CLOEXEC, 0, g_fds) != 0) return;
  notifier_ = std::make_unique<QSocketNotifier>(g_fds[0], QSocketNotifier::Read);
  connect(notifier_.get(), &QSocketNotifier::activated, this, &TerminationSignals::onReadable);
  struct sigaction sa = {};
  sa.sa_handler = onSignal;
  sigemptyset(&sa.sa_mask);
  sa.sa_flags = SA_RESTART;
  for (int s : kSignals) ::sigaction(s, &sa, nullptr);
}

TerminationSignals::~TerminationSignals() {
  for (int s : kSignals) std::signal(s, SIG_DFL);
  notifier_.reset();
  for (int& fd : g_fds) {
    if (fd >= 0) ::close(fd);
    fd = -1;
  }
}

const char* TerminationSignals::name(int signo) {
  switch (signo) {
    case SIGINT:
      return "SIGINT";
    case SIGTERM:
      return "SIGTERM";
    case SIGHUP:
      return "SIGHUP";
  }
  return "signal";
}

void TerminationSignals::onReadable() {
  unsigned char b = 0;
  if (::read(g_fds[0], &b, 1) == 1) emit received(int(b));
}

}  // namespace visgrasp::runtime
