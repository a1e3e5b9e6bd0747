#pragma once
// SIGINT, SIGTERM and SIGHUP as a Qt signal in the GUI thread, by the self-pipe trick: the
// handler only writes the signal's number to a socket pair, which a QSocketNotifier reads in
// the event loop (nothing else is safe in a signal handler). One watcher per process.
#include <QObject>

class QSocketNotifier;

namespace visgrasp::app {

class SignalWatcher : public QObject {
  Q_OBJECT

 public:
  explicit SignalWatcher(QObject* parent = nullptr);  // installs the handlers
  ~SignalWatcher() override;                          // restores the default handlers
  bool ok() const { return notifier_ != nullptr; }

 signals:
  void caught(int signal);

 private:
  QSocketNotifier* notifier_ = nullptr;
};

}  // namespace visgrasp::app
