#include "runtime/recorder.h"

#include <QDateTime>
#include <QDir>
#include <QFileInfo>
#include <QJsonDocument>
#include <QJsonObject>
#include <QLoggingCategory>
#include <QSaveFile>
#include <opencv2/imgcodecs.hpp>
#include "visgrasp_paths.h"

Q_LOGGING_CATEGORY(lcRecorder, "visgrasp.recorder")

namespace visgrasp::runtime {

namespace {

constexpr int kPngCompression = 1;  // fastest zlib level, with the RLE strategy (docs/runs.md)
constexpr double kDefaultVideoRate = 30.0;

QString nowIsoUtc() {
  return QDateTime::currentDateTimeUtc().toString(Qt::ISODateWithMs);
}

QString csvField(const QString& s) {
  if (!s.contains(',') && !s.contains('"') && !s.contains('\n') && !s.contains('\r') &&
      s.trimmed() == s)
    return s;
  QString q = s;
  q.replace('"', "\"\"");
  return '"' + q + '"';
}

[[noreturn]] void throwConfig(const QString& what) {
  throw ConfigError(what.toStdString());
}

}  // namespace

Recorder::Recorder(const QString& dir, const RunInfo& info, const ParamSet& params)
    : dir_(QDir::cleanPath(dir)), info_(info) {
  QDir d(dir_);
  if (d.exists() && !d.isEmpty(QDir::AllEntries | QDir::NoDotAndDotDot | QDir::Hidden))
    throwConfig("run folder " + dir_ + ": exists and is not empty");
  if (!QDir().mkpath(dir_ + "/frames")) throwConfig("run folder " + dir_ + ": cannot create it");
  start_time_ = nowIsoUtc();

  params.saveFile(d.filePath("config.yaml").toStdString());
  telemetry_ = std::make_unique<TelemetryWriter>(d.filePath("telemetry.csv").toStdString());
  events_.setFileName(d.filePath("events.csv"));
  if (!events_.open(QIODevice::WriteOnly | QIODevice::Truncate | QIODevice::Unbuffered) ||
      events_.write("time[s],kind,text\n") < 0)
    throwConfig(events_.fileName() + ": cannot write: " + events_.errorString());
  QString error;
  if (!writeRunJson(&error)) throwConfig(error);
  qCInfo(lcRecorder).noquote() << "recording" << info_.source << "to" << dir_;
}

Recorder::~Recorder() {
  QString error;
  if (!stop(&error)) qCWarning(lcRecorder).noquote() << error;
}

bool Recorder::writeRunJson(QString* error) {
  QJsonObject o;
  o["format"] = "visgrasp-run";
  o["format_version"] = 1;
  o["visgrasp_version"] = VISGRASP_VERSION;
  o["start_time"] = start_time_;
  o["end_time"] = end_time_.isEmpty() ? QJsonValue() : QJsonValue(end_time_);
  o["finished"] = stopped_;
  o["source"] = info_.source;
  o["robot"] = info_.robot;
  o["scenario"] = info_.scenario;
  o["frame_width"] = info_.frame_size.width;
  o["frame_height"] = info_.frame_size.height;
  o["frame_rate"] = info_.frame_rate;
  o["ticks"] = static_cast<qint64>(ticks_);
  o["frames_dir"] = "frames";
  o["frame_format"] = "png-grey8";
  o["video"] = "video.avi";
  o["video_codec"] = "MJPG";
  o["video_backend"] = video_backend_;
  QSaveFile f(QDir(dir_).filePath("run.json"));
  if (!f.open(QIODevice::WriteOnly) ||
      f.write(QJsonDocument(o).toJson(QJsonDocument::Indented)) < 0 || !f.commit()) {
    if (error) *error = f.fileName() + ": cannot write: " + f.errorString();
    return false;
  }
  return true;
}

bool Recorder::openVideo(cv::Size size, QString* error) {
  const std::string path = QDir(dir_).filePath("video.avi").toStdString();
  const double fps = info_.frame_rate > 0.0 ? info_.frame_rate : kDefaultVideoRate;
  const int fourcc = cv::VideoWriter::fourcc('M', 'J', 'P', 'G');
  // FFmpeg's MJPG encoder first; OpenCV's built-in MJPEG writer if FFmpeg is unavailable.
  for (int api : {int(cv::CAP_FFMPEG), int(cv::CAP_OPENCV_MJPEG)}) {
    if (video_.open(path, api, fourcc, fps, size, /*isColor=*/false)) {
      video_backend_ = QString::fromStdString(video_.getBackendName());
      return true;
    }
  }
  if (error) *error = QString::fromStdString(path) + ": cannot open an MJPG writer";
  return false;
}

bool Recorder::writeFrame(const FrameJob& job, QString* error) {
  const auto fail = [&](const QString& what) {
    if (error) *error = what;
    return false;
  };
  // Lossless copy first, written under a temporary name and renamed: a kill leaves either a
  // whole frames/NNNNNN.png or an ignored NNNNNN.png.part, never a torn frame.
  const QString name =
      QDir(dir_).filePath(QString("frames/%1.png").arg(job.index, 6, 10, QChar('0')));
  if (!cv::imencode(".png", job.grey, png_,
                    {cv::IMWRITE_PNG_COMPRESSION, kPngCompression, cv::IMWRITE_PNG_STRATEGY,
                     cv::IMWRITE_PNG_STRATEGY_RLE}))
    return fail(name + ": PNG encoding failed");
  QFile part(name + ".part");
  if (!part.open(QIODevice::WriteOnly | QIODevice::Truncate) ||
      part.write(reinterpret_cast<const char*>(png_.data()), static_cast<qint64>(png_.size())) !=
          static_cast<qint64>(png_.size()))
    return fail(part.fileName() + ": cannot write: " + part.errorString());
  part.close();
  if (!QFile::rename(part.fileName(), name))
    return fail(name + ": cannot rename from " + QFileInfo(part.fileName()).fileName());
  video_.write(job.grey);
  return true;
}

void Recorder::writerLoop() {
  for (;;) {
    FrameJob job;
    bool failed;
    {
      std::unique_lock lock(queue_mutex_);
      queue_cv_.wait(lock, [&] { return !queue_.empty() || closing_; });
      if (queue_.empty()) return;  // closing, all written
      job = std::move(queue_.front());
      queue_.pop_front();
      failed = !writer_error_.isEmpty();
    }
    queue_cv_.notify_all();  // room in the queue
    if (failed) continue;    // keep frames/ contiguous: nothing is written after a failure
    QString error;
    if (!writeFrame(job, &error)) {
      qCWarning(lcRecorder).noquote() << error;
      {
        std::lock_guard lock(queue_mutex_);
        writer_error_ = error;
      }
      queue_cv_.notify_all();
    }
  }
}

bool Recorder::record(const Frame& frame, const TickRecord& tick, QString* error) {
  const auto fail = [&](const QString& what) {
    if (error) *error = "recorder " + dir_ + ": " + what;
    return false;
  };
  if (stopped_) return fail("already stopped");
  if (frame.grey.empty() || frame.grey.type() != CV_8UC1)
    return fail(QString("frame %1 is not an 8-bit grey image").arg(frame.index));
  if (!video_.isOpened() && info_.frame_size.empty()) info_.frame_size = frame.grey.size();
  if (frame.grey.size() != info_.frame_size) {
    return fail(QString("frame %1 is %2x%3 px, the run is %4x%5 px")
                    .arg(frame.index)
                    .arg(frame.grey.cols)
                    .arg(frame.grey.rows)
                    .arg(info_.frame_size.width)
                    .arg(info_.frame_size.height));
  }
  QString why;
  if (!video_.isOpened()) {
    if (!openVideo(info_.frame_size, &why) || !writeRunJson(&why)) return fail(why);
    writer_ = std::thread([this] { writerLoop(); });
  }
  {
    std::unique_lock lock(queue_mutex_);
    queue_cv_.wait(lock, [&] { return queue_.size() < kFrameQueue || !writer_error_.isEmpty(); });
    if (!writer_error_.isEmpty()) return fail(writer_error_);
    queue_.push_back({ticks_, frame.grey.clone()});
  }
  queue_cv_.notify_all();
  try {
    telemetry_->write(tick);
  } catch (const std::exception& e) {
    return fail(QString("telemetry.csv: ") + e.what());
  }
  ++ticks_;
  return true;
}

void Recorder::event(double time, const QString& kind, const QString& text) {
  const QString row = QString::number(time, 'g', QLocale::FloatingPointShortest) + ',' +
                      csvField(kind.isEmpty() ? QString("info") : kind) + ',' + csvField(text) +
                      '\n';
  std::lock_guard lock(events_mutex_);
  if (!events_.isOpen()) return;
  if (events_.write(row.toUtf8()) < 0)
    qCWarning(lcRecorder).noquote()
        << events_.fileName() << "cannot write:" << events_.errorString();
}

bool Recorder::stop(QString* error) {
  if (stopped_) return true;
  stopped_ = true;
  if (writer_.joinable()) {
    {
      std::lock_guard lock(queue_mutex_);
      closing_ = true;
    }
    queue_cv_.notify_all();
    writer_.join();
  }
  end_time_ = nowIsoUtc();
  if (video_.isOpened()) video_.release();
  {
    std::lock_guard lock(events_mutex_);
    events_.close();
  }
  telemetry_.reset();
  qCInfo(lcRecorder).noquote() << "recorded" << ticks_ << "ticks to" << dir_;
  const bool json_ok = writeRunJson(error);
  if (!writer_error_.isEmpty()) {
    if (error) *error = "recorder " + dir_ + ": " + writer_error_;
    return false;
  }
  return json_ok;
}

QString newRunDir(const QString& parent) {
  const QString base =
      QDir(parent).filePath("run-" + QDateTime::currentDateTimeUtc().toString("yyyyMMdd-HHmmss"));
  QString dir = base;
  for (int n = 2; QFileInfo::exists(dir); ++n) dir = base + QString("-%1").arg(n);
  return dir;
}

std::vector<RunEvent> readEvents(const QString& path, int* truncated) {
  if (truncated) *truncated = 0;
  QFile f(path);
  if (!f.open(QIODevice::ReadOnly)) throwConfig(path + ": cannot read: " + f.errorString());
  const QString text = QString::fromUtf8(f.readAll());
  std::vector<RunEvent> events;
  qsizetype i = 0;
  int line = 1;
  bool header = true;
  while (i < text.size()) {
    // One record: fields separated by ',', ended by '\n' outside quotes.
    const int record_line = line;
    QStringList fields;
    QString field;
    bool quoted = false, ended = false;
    for (; i < text.size(); ++i) {
      const QChar c = text[i];
      if (quoted) {
        if (c == '"' && i + 1 < text.size() && text[i + 1] == '"') {
          field += '"';
          ++i;
        } else if (c == '"') {
          quoted = false;
        } else {
          if (c == '\n') ++line;
          field += c;
        }
      } else if (c == '"' && field.isEmpty()) {
        quoted = true;
      } else if (c == ',') {
        fields << field;
        field.clear();
      } else if (c == '\n') {
        ++line;
        ++i;
        ended = true;
        break;
      } else if (c != '\r') {
        field += c;
      }
    }
    fields << field;
    if (!ended) {  // the last row, cut short by a crash
      if (truncated) ++*truncated;
      break;
    }
    const auto bad = [&](const QString& what) {
      throwConfig(QString("%1:%2: %3").arg(path).arg(record_line).arg(what));
    };
    if (header) {
      if (fields != QStringList{"time[s]", "kind", "text"})
        bad("not an events.csv header (expected time[s],kind,text)");
      header = false;
      continue;
    }
    if (fields.size() != 3) bad(QString("%1 fields, expected 3").arg(fields.size()));
    bool ok = false;
    const double t = fields[0].toDouble(&ok);
    if (!ok) bad("time '" + fields[0] + "' is not a number");
    events.push_back({t, fields[1], fields[2]});
  }
  return events;
}

}  // namespace visgrasp::runtime
