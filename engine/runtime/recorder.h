#pragma once
// Writes a run folder (docs/runs.md): every frame as a lossless PNG in frames/ (the copy that
// survives a crash and that replay reads) and in video.avi (MJPG, for viewing), one telemetry.csv
// row per tick, events.csv, config.yaml and run.json. Rows are on disk (in the kernel's page
// cache) when record() returns; frames are encoded and written by the recorder's own thread
// through a bounded queue (kFrameQueue frames; record() waits when it is full, never drops), so
// a killed process loses at most the frames still queued.
//
// Threads: construct, record() and stop() on one thread (the engine's); event() may be called
// from any thread; the writer thread owns the PNG encoding and video.avi writes.
#include <QFile>
#include <QString>
#include <condition_variable>
#include <deque>
#include <memory>
#include <mutex>
#include <opencv2/core.hpp>
#include <opencv2/videoio.hpp>
#include <thread>
#include <vector>

#include "behavior/telemetry_csv.h"
#include "behavior/tick_record.h"
#include "config/params.h"
#include "runtime/frame_source.h"

namespace visgrasp::runtime {

// What run.json says about a run besides times and counts.
struct RunInfo {
  QString source;           // frame source URI
  QString robot;            // robot profile name
  QString scenario;         // scenario name (simulation), empty otherwise
  cv::Size frame_size;      // px; 0x0: taken from the first frame
  double frame_rate = 0.0;  // frames/s; 0: unknown (video.avi is then stamped 30 fps)
};

// One row of events.csv.
struct RunEvent {
  double time = 0.0;  // s since the run started (the telemetry clock)
  QString kind;       // "behavior", "link", "error", "info", ...
  QString text;
};

class Recorder {
 public:
  static constexpr size_t kFrameQueue = 16;  // frames waiting for the writer thread, at most

  // Creates `dir` (which must not exist or be empty), writes config.yaml (`params`), run.json,
  // and the headers of telemetry.csv and events.csv. Throws ConfigError naming the file.
  Recorder(const QString& dir, const RunInfo& info, const ParamSet& params);
  ~Recorder();  // stop() if not stopped
  Recorder(const Recorder&) = delete;
  Recorder& operator=(const Recorder&) = delete;

  // Records one tick: queues its frame (frames/NNNNNN.png, NNNNNN = ticks() before the call,
  // and video.avi) and writes its telemetry row. False with a message (frame size changed, a
  // write failed — possibly for an earlier frame, reported here —, after stop()); the run folder
  // stays readable up to the failure.
  bool record(const Frame& frame, const TickRecord& tick, QString* error);
  // One events.csv row, flushed. `kind` must not be empty; text may hold any characters.
  void event(double time, const QString& kind, const QString& text);
  // Writes the queued frames, finishes video.avi (writes its index) and run.json (end time,
  // counts). False with a message if something could not be written; idempotent.
  bool stop(QString* error);

  long ticks() const { return ticks_; }
  const QString& dir() const { return dir_; }

 private:
  struct FrameJob {
    long index;
    cv::Mat grey;
  };
  bool writeRunJson(QString* error);
  bool openVideo(cv::Size size, QString* error);
  void writerLoop();
  bool writeFrame(const FrameJob& job, QString* error);  // writer thread

  // Engine thread.
  QString dir_;
  RunInfo info_;
  QString start_time_, end_time_;
  long ticks_ = 0;
  bool stopped_ = false;
  std::unique_ptr<TelemetryWriter> telemetry_;
  QString video_backend_;

  // Opened by the engine thread at the first frame, then written only by the writer thread
  // until stop() has joined it.
  cv::VideoWriter video_;
  std::vector<uchar> png_;  // writer thread: encode buffer, reused
  std::thread writer_;

  std::mutex queue_mutex_;  // guards the four below
  std::condition_variable queue_cv_;
  std::deque<FrameJob> queue_;
  bool closing_ = false;
  QString writer_error_;  // first write failure; later frames are not written

  std::mutex events_mutex_;  // guards events_
  QFile events_;
};

// A fresh run folder name under `parent`: PARENT/run-YYYYMMDD-HHMMSS (UTC), with "-2", "-3"...
// appended when taken.
QString newRunDir(const QString& parent);

// Reads events.csv. A last row cut short is skipped and counted in `truncated`; any other
// malformed row throws ConfigError naming the file and line.
std::vector<RunEvent> readEvents(const QString& path, int* truncated = nullptr);

}  // namespace visgrasp::runtime
