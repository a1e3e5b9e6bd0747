#pragma once
// SIGINT, SIGTERM and SIGHUP as a Qt signal (the self-pipe trick: the handler only writes a
// byte), so that a process told to exit stops the robot and closes its recording before it goes.
// One per process; create it in the main thread once the QCoreApplication exists.
#include <QObject>
#include <QSocketNotifier>
#include <memory>

namespace visgrasp::runtime {

class TerminationSignals : public QObject {
  Q_OBJECT
 public:
  explicit TerminationSignals(QObject* parent = nullptr);
  ~TerminationSignals() override;                   // restores the default handlers
  bool ok() const { return notifier_ != nullptr; }  // false: the handlers could not be set

  static const char* name(int signo);  // "SIGTERM"...

 signals:
  void received(int signo);

 private:
  void onReadable();
  std::unique_ptr<QSocketNotifier> notifier_;
};

}  // namespace visgrasp::runtime
