#include "app/engine_host.h"

#include <QMetaObject>

namespace visgrasp::app {

EngineHost::EngineHost(QObject* parent) : QObject(parent) {
  thread_.setObjectName("engine");
  thread_.start();
  // The engine is constructed in its thread, so that its members (timers included, parented or
  // not) belong to that thread; moveToThread() would move only the engine and its children.
  auto* ctx = new QObject;
  ctx->moveToThread(&thread_);
  QMetaObject::invokeMethod(
      ctx, [this] { engine_ = new Engine; }, Qt::BlockingQueuedConnection);
  delete ctx;  // has no events pending: the blocking call returned
  connect(&thread_, &QThread::finished, engine_, &QObject::deleteLater);
  // The engine's own word on its state, in the order it happened.
  connect(
      engine_, &Engine::stopped, this, [this] { setRunning(false); }, Qt::QueuedConnection);
  connect(
      engine_, &Engine::recordingChanged, this,
      [this](bool on, const QString& dir) {
        recording_ = on;
        recording_dir_ = on ? dir : QString();
        emit recordingChanged(on, recording_dir_);
      },
      Qt::QueuedConnection);
}

EngineHost::~EngineHost() {
  // Close in the engine thread (robot stopped, recording finished), then join.
  Engine* e = engine_;
  QMetaObject::invokeMethod(
      e, [e] { e->close(); }, Qt::BlockingQueuedConnection);
  thread_.quit();
  thread_.wait();
}

void EngineHost::post(std::function<void()> fn) {
  QMetaObject::invokeMethod(engine_, std::move(fn), Qt::QueuedConnection);
}

void EngineHost::setRunning(bool running) {
  if (running == running_) return;
  running_ = running;
  emit runningChanged(running);
}

void EngineHost::postReporting(std::function<void(Engine*)> fn) {
  Engine* e = engine_;
  QPointer<EngineHost> self(this);
  post([e, self, fn = std::move(fn)] {
    fn(e);
    const bool running = e->isRunning();
    QMetaObject::invokeMethod(
        self.data(),
        [self, running] {
          if (self) self->setRunning(running);
        },
        Qt::QueuedConnection);
  });
}

void EngineHost::open(const QString& source, const QString& robot, Pace pace, bool start,
                      const QString& record_dir) {
  source_ = source;
  robot_ = robot;
  pace_ = pace;
  open_ = false;
  ++opens_;
  setRunning(false);
  Engine* e = engine_;
  QPointer<EngineHost> self(this);
  post([e, self, source, robot, pace, start, record_dir] {
    e->close();
    const bool ok = e->open(source, robot, pace);
    if (ok && !record_dir.isEmpty()) e->startRecording(record_dir);
    if (ok && start) e->start();
    const bool running = e->isRunning();
    if (self)
      QMetaObject::invokeMethod(
          self.data(),
          [self, ok, running, source, robot] {
            if (!self) return;
            self->open_ = ok;
            self->setRunning(running);
            emit self->opened(ok, source, robot);
          },
          Qt::QueuedConnection);
  });
}

void EngineHost::start() {
  setRunning(open_);
  postReporting([](Engine* e) { e->start(); });
}

void EngineHost::pause() {
  setRunning(false);
  postReporting([](Engine* e) { e->pause(); });
}

void EngineHost::stopRun() {
  setRunning(false);
  postReporting([](Engine* e) { e->stopRun(); });
}

void EngineHost::close() {
  open_ = false;
  setRunning(false);
  postReporting([](Engine* e) { e->close(); });
}

void EngineHost::startRecording(const QString& dir) {
  Engine* e = engine_;
  post([e, dir] { e->startRecording(dir); });
}

void EngineHost::stopRecording() {
  Engine* e = engine_;
  post([e] { e->stopRecording(); });
}

void EngineHost::tickOnce() {
  Engine* e = engine_;
  post([e] { e->tickOnce(); });
}

void EngineHost::seekReplay(long frame) {
  Engine* e = engine_;
  QPointer<EngineHost> self(this);
  const QString source = source_, robot = robot_;
  const Pace pace = pace_;
  ++opens_;
  post([e, self, source, robot, pace, frame] {
    e->close();
    bool ok = e->open(source, robot, pace);
    std::vector<TickRecord> ticks;
    for (long i = 0; ok && i <= frame; ++i) {
      ok = e->tickOnce();
      if (ok) ticks.push_back(e->latest()->record);
    }
    QMetaObject::invokeMethod(
        self.data(),
        [self, frame, ok, ticks = std::move(ticks)] {
          if (self) emit self->seekDone(frame, ok, ticks);
        },
        Qt::QueuedConnection);
  });
}

void EngineHost::sync() {
  QMetaObject::invokeMethod(
      engine_, [] {}, Qt::BlockingQueuedConnection);
}

}  // namespace visgrasp::app
