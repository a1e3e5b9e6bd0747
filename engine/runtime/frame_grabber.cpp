#include "runtime/frame_grabber.h"

namespace visgrasp::runtime {

FrameGrabber::FrameGrabber(std::unique_ptr<FrameSource> source, QObject* parent)
    : QObject(parent), source_(std::move(source)) {
  if (source_) description_ = source_->describe();
}

FrameGrabber::~FrameGrabber() {
  stop();
}

bool FrameGrabber::start(QString* error) {
  const auto fail = [&](const QString& what) {
    if (error) *error = what;
    return false;
  };
  if (!source_) return fail("frame grabber: no source");
  if (!source_->live())
    return fail(description_ + ": not a live source; the engine reads it directly");
  if (thread_.joinable()) return fail(description_ + ": the grabber was already started");
  stop_ = false;
  running_ = true;
  thread_ = std::thread([this] { run(); });
  return true;
}

void FrameGrabber::stop() {
  stop_ = true;
  if (thread_.joinable()) thread_.join();
}

void FrameGrabber::run() {
  while (!stop_.load()) {
    QString error;
    std::optional<Frame> f = source_->read(&error);
    if (!f) {
      // A live source does not end: no frame means the device or pipeline is gone.
      emit sourceError(error.isEmpty() ? description_ + ": the source ended" : error);
      break;
    }
    offer(std::move(*f));
  }
  running_ = false;
  emit finished();
}

void FrameGrabber::offer(Frame frame) {
  bool was_empty;
  {
    std::lock_guard lock(mutex_);
    was_empty = !slot_.has_value();
    if (!was_empty) ++dropped_;
    slot_ = std::move(frame);
    ++delivered_;
  }
  if (was_empty) emit frameReady();
}

std::optional<Frame> FrameGrabber::takeNewest() {
  std::lock_guard lock(mutex_);
  return std::exchange(slot_, std::nullopt);
}

long FrameGrabber::dropped() const {
  std::lock_guard lock(mutex_);
  return dropped_;
}

long FrameGrabber::delivered() const {
  std::lock_guard lock(mutex_);
  return delivered_;
}

}  // namespace visgrasp::runtime
