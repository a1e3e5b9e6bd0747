#pragma once
// Where the engine's frames come from: one interface over video files, image folders, V4L2
// cameras, GStreamer pipelines and recorded runs (docs/runs.md lists the URIs). The simulator
// source ("sim:SCENARIO") implements the same interface in the engine.
//
// Thread affinity: a FrameSource is used by one thread at a time (the engine, or the
// FrameGrabber's thread for live sources); it has no internal locking.
#include <QString>
#include <QStringList>
#include <memory>
#include <opencv2/core.hpp>
#include <optional>
#include <vector>

#include "behavior/tick_record.h"

namespace visgrasp::runtime {

// One frame as the engine sees it.
struct Frame {
  cv::Mat grey;        // CV_8UC1; colour input is converted
  long index = 0;      // 0-based position in the source (runs, files, folders: seekable position)
  double stamp = 0.0;  // s, source clock (file: media time; run: recorded tick time; live: since
                       // open())
};

// Abstract frame source. Lifecycle: makeFrameSource() (parses the URI), open(), read()... .
class FrameSource {
 public:
  virtual ~FrameSource();
  // Opens the device / file / folder; false with a message naming it and what is wrong.
  virtual bool open(QString* error) = 0;
  // The next frame; nullopt at the end (error left empty) or on an error (error set). A live
  // source never ends normally: a failed read there is an error (device gone, pipeline stopped).
  virtual std::optional<Frame> read(QString* error) = 0;
  virtual bool live() const { return false; }       // true: frames come at the device's pace
  virtual double frameRate() const { return 0.0; }  // frames/s, 0 if unknown
  virtual long frameCount() const { return -1; }    // -1 if unknown or unbounded
  virtual bool seek(long index);     // next read() returns frame `index`; false if not seekable
  virtual QString describe() const;  // the URI it was made from, for logs and run.json
  // Problems that did not stop the source (e.g. an unreadable image skipped), oldest first;
  // taking them clears the list.
  QStringList takeWarnings();

 protected:
  explicit FrameSource(QString uri) : uri_(std::move(uri)) {}
  void warn(const QString& message);  // also logged (category visgrasp.frames)
  const QString& uri() const { return uri_; }

 private:
  QString uri_;
  QStringList warnings_;
};

// Makes (does not open) the source for `uri`: "file:VIDEO", "images:DIR[?fps=F]", "camera:N",
// "gst:PIPELINE" (ending in appsink), "run:DIR". nullptr with a message for an unknown scheme
// (listing the valid ones), a malformed argument, and "sim:" (the engine opens those).
std::unique_ptr<FrameSource> makeFrameSource(const QString& uri, QString* error);

// True when this OpenCV was built with GStreamer (cv::getBuildInformation()).
bool openCvHasGStreamer();

// Replay of a recorded run folder (docs/runs.md): frames from frames/ (lossless PNG, written as
// the run went, survives a crash) or, when that is absent, from video.avi; stamps from the time
// column of telemetry.csv. A truncated run replays whatever frames and rows survived.
class RunSource : public FrameSource {
 public:
  explicit RunSource(const QString& dir);
  bool open(QString* error) override;
  std::optional<Frame> read(QString* error) override;
  double frameRate() const override { return rate_; }
  long frameCount() const override { return count_; }
  bool seek(long index) override;
  // The recorded ticks (telemetry.csv rows), for comparing a replay with its recording.
  const std::vector<TickRecord>& recordedTicks() const { return ticks_; }
  int truncatedRows() const { return truncated_rows_; }  // 1 when the last row was cut short
  bool fromVideo() const { return video_ != nullptr; }   // false: frames/ (the normal case)

 private:
  double stampOf(long index) const;

  QString dir_;
  std::vector<QString> frame_files_;    // frames/NNNNNN.png, in order
  std::unique_ptr<FrameSource> video_;  // when frames/ is absent
  std::vector<TickRecord> ticks_;
  int truncated_rows_ = 0;
  double rate_ = 0.0;
  long count_ = 0;
  long next_ = 0;
};

}  // namespace visgrasp::runtime
