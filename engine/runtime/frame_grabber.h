#pragma once
// Pulls a live FrameSource (camera, GStreamer) on its own thread and keeps only the newest frame,
// so a slow engine always works on the latest image and nothing queues up. Every frame that is
// replaced before the engine took it counts as dropped. Non-live sources (files, runs) are not
// grabbed: the engine reads those at its own pace.
//
// Threads: the grabber object lives in the thread that created it (the engine's); its own
// std::thread owns the source while running and only calls offer(). takeNewest(), dropped(),
// delivered() are safe from any thread. Signals are emitted from the grabbing thread, so they
// reach receivers in other threads queued.
#include <QObject>
#include <atomic>
#include <memory>
#include <mutex>
#include <optional>
#include <thread>

#include "runtime/frame_source.h"

namespace visgrasp::runtime {

class FrameGrabber : public QObject {
  Q_OBJECT

 public:
  // `source` must be opened and live().
  explicit FrameGrabber(std::unique_ptr<FrameSource> source, QObject* parent = nullptr);
  ~FrameGrabber() override;  // stops and joins

  // Starts the grabbing thread; false (with a message) for a non-live or missing source, or if
  // already started.
  bool start(QString* error);
  // Asks the thread to stop and joins it (waits for the read in progress, at most a frame
  // period for a working device). Safe to call twice.
  void stop();
  bool running() const { return running_.load(); }

  // The newest frame not yet taken, or nullopt when none arrived since the last take.
  std::optional<Frame> takeNewest();
  long dropped() const;    // frames overwritten before anyone took them
  long delivered() const;  // frames offered to the slot in total
  QString describe() const { return description_; }

  // Puts `frame` into the one-frame slot (the grabbing thread calls this for each frame read;
  // public so the slot accounting can be driven directly). Emits frameReady() only when the
  // slot was empty, so at most one notification is pending per takeNewest().
  void offer(Frame frame);

 signals:
  void frameReady();
  void sourceError(const QString& message);
  void finished();  // the thread ended (stop(), or the source failed)

 private:
  void run();

  std::unique_ptr<FrameSource> source_;  // used by the grabbing thread while it runs
  QString description_;
  std::thread thread_;
  std::atomic<bool> stop_{false};
  std::atomic<bool> running_{false};

  mutable std::mutex mutex_;  // guards the three below
  std::optional<Frame> slot_;
  long dropped_ = 0;
  long delivered_ = 0;
};

}  // namespace visgrasp::runtime
