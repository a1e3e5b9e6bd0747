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

void EngineHost::open(const QString& source, const QString& robot, Pace pace, bool start) {
  source_ = source;
  robot_ = robot;
  pace_ = pace;
  open_ = false;
  Engine* e = engine_;
  QPointer<EngineHost> self(this);
  post([e, self, source, robot, pace, start] {
    e->close();
    const bool ok = e->open(source, robot, pace);
    if (ok && start) e->start();
    if (self)
      QMetaObject::invokeMethod(
          self.data(),
          [self, ok, source, robot] {
            if (!self) return;
            self->open_ = ok;
            emit self->opened(ok, source, robot);
          },
          Qt::QueuedConnection);
  });
}

void EngineHost::start() {
  Engine* e = engine_;
  post([e] { e->start(); });
}

void EngineHost::pause() {
  Engine* e = engine_;
  post([e] { e->pause(); });
}

void EngineHost::stopRun() {
  Engine* e = engine_;
  post([e] { e->stopRun(); });
  emit recordingChanged(false, {});
}

void EngineHost::close() {
  open_ = false;
  Engine* e = engine_;
  post([e] { e->close(); });
}

void EngineHost::startRecording(const QString& dir) {
  Engine* e = engine_;
  QPointer<EngineHost> self(this);
  post([e, self, dir] {
    const bool ok = e->startRecording(dir);
    QMetaObject::invokeMethod(
        self.data(),
        [self, ok, dir] {
          if (self) emit self->recordingChanged(ok, ok ? dir : QString());
        },
        Qt::QueuedConnection);
  });
}

void EngineHost::stopRecording() {
  Engine* e = engine_;
  post([e] { e->stopRecording(); });
  emit recordingChanged(false, {});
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
  post([e, self, source, robot, pace, frame] {
    e->close();
    bool ok = e->open(source, robot, pace);
    for (long i = 0; ok && i <= frame; ++i) ok = e->tickOnce();
    QMetaObject::invokeMethod(
        self.data(),
        [self, frame, ok] {
          if (self) emit self->seekDone(frame, ok);
        },
        Qt::QueuedConnection);
  });
}

void EngineHost::sync() {
  QMetaObject::invokeMethod(
      engine_, [] {}, Qt::BlockingQueuedConnection);
}

}  // namespace visgrasp::app
