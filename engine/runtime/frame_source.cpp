#include "runtime/frame_source.h"

#include <QDir>
#include <QElapsedTimer>
#include <QFile>
#include <QFileInfo>
#include <QJsonDocument>
#include <QJsonObject>
#include <QLoggingCategory>
#include <algorithm>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>
#include <opencv2/videoio.hpp>

#include "behavior/telemetry_csv.h"

Q_LOGGING_CATEGORY(lcFrames, "visgrasp.frames")

namespace visgrasp::runtime {

FrameSource::~FrameSource() = default;
bool FrameSource::seek(long) {
  return false;
}
QString FrameSource::describe() const {
  return uri_;
}

QStringList FrameSource::takeWarnings() {
  QStringList w;
  w.swap(warnings_);
  return w;
}

void FrameSource::warn(const QString& message) {
  qCWarning(lcFrames).noquote() << message;
  warnings_ << message;
}

bool openCvHasGStreamer() {
  static const bool has = [] {
    const std::string info = cv::getBuildInformation();
    const auto at = info.find("GStreamer:");
    if (at == std::string::npos) return false;
    const auto eol = info.find('\n', at);
    return info.substr(at, eol - at).find("YES") != std::string::npos;
  }();
  return has;
}

namespace {

// Any 8/16-bit, 1/3/4-channel image as CV_8UC1.
cv::Mat toGrey(const cv::Mat& in) {
  cv::Mat m = in;
  if (m.depth() == CV_16U)
    m.convertTo(m, CV_8U, 1.0 / 256.0);
  else if (m.depth() != CV_8U)
    m.convertTo(m, CV_8U);
  cv::Mat grey;
  if (m.channels() == 3)
    cv::cvtColor(m, grey, cv::COLOR_BGR2GRAY);
  else if (m.channels() == 4)
    cv::cvtColor(m, grey, cv::COLOR_BGRA2GRAY);
  else
    grey = m.clone();
  return grey;
}

// Natural order: "img2" before "img10"; digit runs compare by value.
bool naturalLess(const QString& a, const QString& b) {
  int i = 0, j = 0;
  while (i < a.size() && j < b.size()) {
    if (a[i].isDigit() && b[j].isDigit()) {
      int i2 = i, j2 = j;
      while (i2 < a.size() && a[i2].isDigit()) ++i2;
      while (j2 < b.size() && b[j2].isDigit()) ++j2;
      QString da = a.mid(i, i2 - i), db = b.mid(j, j2 - j);
      while (da.size() > 1 && da[0] == '0') da.remove(0, 1);
      while (db.size() > 1 && db[0] == '0') db.remove(0, 1);
      if (da.size() != db.size()) return da.size() < db.size();
      if (da != db) return da < db;
      i = i2;
      j = j2;
    } else {
      if (a[i] != b[j]) return a[i] < b[j];
      ++i;
      ++j;
    }
  }
  return a.size() - i < b.size() - j;
}

const QStringList kImageFilters = {"*.png",  "*.jpg", "*.jpeg", "*.bmp", "*.tif",
                                   "*.tiff", "*.pgm", "*.ppm",  "*.pbm", "*.pnm",
                                   "*.webp", "*.jp2", "*.exr",  "*.hdr", "*.pfm"};

// file:VIDEO through OpenCV's FFmpeg backend.
class VideoFileSource : public FrameSource {
 public:
  VideoFileSource(const QString& uri, QString path) : FrameSource(uri), path_(std::move(path)) {}

  bool open(QString* error) override {
    const QFileInfo fi(path_);
    if (!fi.exists()) return fail(error, "no such file");
    if (!fi.isFile()) return fail(error, "not a regular file");
    if (!fi.isReadable()) return fail(error, "not readable (permissions)");
    if (fi.size() == 0) return fail(error, "cannot open: the file is empty");
    if (!cap_.open(path_.toStdString(), cv::CAP_FFMPEG))
      return fail(error,
                  "cannot open: not a video OpenCV's FFmpeg backend can read (unknown "
                  "format or damaged header)");
    rate_ = cap_.get(cv::CAP_PROP_FPS);
    if (!(rate_ > 0.0 && rate_ < 1e4)) rate_ = 0.0;
    const double n = cap_.get(cv::CAP_PROP_FRAME_COUNT);
    count_ = n >= 1.0 ? static_cast<long>(n) : -1;
    next_ = 0;
    pending_ = grab();
    if (!pending_) {
      return count_ > 0 ? fail(error, QString("decode failure at frame 0 of %1").arg(count_))
                        : fail(error, "no frames");
    }
    return true;
  }

  std::optional<Frame> read(QString* error) override {
    if (error) error->clear();
    if (pending_) return std::exchange(pending_, std::nullopt);
    if (!cap_.isOpened()) {
      fail(error, "not open");
      return std::nullopt;
    }
    auto f = grab();
    if (!f && count_ > 0 && next_ < count_)
      fail(error, QString("decode failure at frame %1 of %2").arg(next_).arg(count_));
    return f;
  }

  double frameRate() const override { return rate_; }
  long frameCount() const override { return count_; }

  bool seek(long index) override {
    if (!cap_.isOpened() || index < 0 || (count_ > 0 && index >= count_)) return false;
    pending_.reset();
    if (!cap_.set(cv::CAP_PROP_POS_FRAMES, static_cast<double>(index))) return false;
    next_ = index;
    return true;
  }

 private:
  std::optional<Frame> grab() {
    cv::Mat m;
    if (!cap_.read(m) || m.empty()) return std::nullopt;
    Frame f{toGrey(m), next_, 0.0};
    const double ms = cap_.get(cv::CAP_PROP_POS_MSEC);
    f.stamp = ms >= 0.0 ? ms / 1000.0 : (rate_ > 0.0 ? next_ / rate_ : 0.0);
    ++next_;
    return f;
  }
  bool fail(QString* error, const QString& what) const {
    if (error) *error = QString("file:%1: %2").arg(path_, what);
    return false;
  }

  QString path_;
  cv::VideoCapture cap_;
  double rate_ = 0.0;
  long count_ = -1;
  long next_ = 0;
  std::optional<Frame> pending_;  // the first frame, read by open() to prove the file decodes
};

// images:DIR — the image files of a folder in natural name order.
class ImageDirSource : public FrameSource {
 public:
  ImageDirSource(const QString& uri, QString dir, double fps)
      : FrameSource(uri), dir_(std::move(dir)), rate_(fps) {}

  bool open(QString* error) override {
    const QDir d(dir_);
    if (!d.exists()) return fail(error, "no such folder");
    QStringList names = d.entryList(kImageFilters, QDir::Files | QDir::Readable);
    std::sort(names.begin(), names.end(), naturalLess);
    files_.clear();
    for (const QString& n : names) {
      const QString path = d.filePath(n);
      if (cv::haveImageReader(path.toStdString()))
        files_.push_back(path);
      else
        warn(QString("images:%1: skipped %2: not a readable image").arg(dir_, n));
    }
    if (files_.empty()) {
      return fail(error, names.isEmpty()
                             ? QString("no image files (%1)").arg(kImageFilters.join(' '))
                             : QString("none of the %1 image files is readable").arg(names.size()));
    }
    next_ = 0;
    return true;
  }

  std::optional<Frame> read(QString* error) override {
    if (error) error->clear();
    while (next_ < static_cast<long>(files_.size())) {
      const long i = next_++;
      const cv::Mat m = cv::imread(files_[i].toStdString(), cv::IMREAD_UNCHANGED);
      if (!m.empty()) return Frame{toGrey(m), i, i / rate_};
      warn(QString("images:%1: skipped %2: cannot decode")
               .arg(dir_, QFileInfo(files_[i]).fileName()));
    }
    return std::nullopt;
  }

  double frameRate() const override { return rate_; }
  long frameCount() const override { return static_cast<long>(files_.size()); }
  bool seek(long index) override {
    if (index < 0 || index >= static_cast<long>(files_.size())) return false;
    next_ = index;
    return true;
  }

 private:
  bool fail(QString* error, const QString& what) const {
    if (error) *error = QString("images:%1: %2").arg(dir_, what);
    return false;
  }

  QString dir_;
  double rate_;
  std::vector<QString> files_;
  long next_ = 0;
};

// camera:N (V4L2) and gst:PIPELINE (GStreamer): frames at the device's pace, stamped with the
// time since open().
class LiveCaptureSource : public FrameSource {
 public:
  // camera:N
  LiveCaptureSource(const QString& uri, int camera) : FrameSource(uri), camera_(camera) {}
  // gst:PIPELINE
  LiveCaptureSource(const QString& uri, QString pipeline)
      : FrameSource(uri), pipeline_(std::move(pipeline)) {}

  bool open(QString* error) override {
    if (camera_ >= 0) {
      const QString dev = QString("/dev/video%1").arg(camera_);
      if (!QFileInfo::exists(dev)) return fail(error, "no V4L2 device " + dev);
      if (!cap_.open(camera_, cv::CAP_V4L2))
        return fail(error,
                    "cannot open " + dev + " (busy, no permission, or not a video capture device)");
    } else {
      if (!openCvHasGStreamer())
        return fail(error,
                    "this OpenCV was built without GStreamer (cv::getBuildInformation() "
                    "lists GStreamer: NO)");
      if (!pipeline_.contains("appsink"))
        return fail(error,
                    "the pipeline must end in appsink (e.g. \"videotestsrc ! videoconvert "
                    "! appsink\")");
      if (!cap_.open(pipeline_.toStdString(), cv::CAP_GSTREAMER))
        return fail(error,
                    "GStreamer could not start the pipeline (unknown element, missing "
                    "plugin, or caps that do not link)");
    }
    rate_ = cap_.get(cv::CAP_PROP_FPS);
    if (!(rate_ > 0.0 && rate_ < 1e4)) rate_ = 0.0;
    clock_.start();
    next_ = 0;
    return true;
  }

  std::optional<Frame> read(QString* error) override {
    if (error) error->clear();
    cv::Mat m;
    if (!cap_.isOpened()) {
      fail(error, "not open");
      return std::nullopt;
    }
    if (!cap_.read(m) || m.empty()) {
      fail(error, camera_ >= 0 ? QString("no frame from /dev/video%1 after %2 frames (camera "
                                         "disconnected?)")
                                     .arg(camera_)
                                     .arg(next_)
                               : QString("the pipeline stopped delivering frames after %1 frames "
                                         "(end of stream, or a pipeline error)")
                                     .arg(next_));
      cap_.release();
      return std::nullopt;
    }
    return Frame{toGrey(m), next_++, clock_.nsecsElapsed() * 1e-9};
  }

  bool live() const override { return true; }
  double frameRate() const override { return rate_; }

 private:
  bool fail(QString* error, const QString& what) const {
    if (error) *error = QString("%1: %2").arg(uri(), what);
    return false;
  }

  int camera_ = -1;
  QString pipeline_;
  cv::VideoCapture cap_;
  QElapsedTimer clock_;
  double rate_ = 0.0;
  long next_ = 0;
};

const char* const kSchemes =
    "file:VIDEO, images:DIR, camera:N, gst:PIPELINE, run:DIR, sim:SCENARIO";

}  // namespace

// ---- run:DIR ----

RunSource::RunSource(const QString& dir) : FrameSource("run:" + dir), dir_(dir) {}

bool RunSource::open(QString* error) {
  const auto fail = [&](const QString& what) {
    if (error) *error = QString("run:%1: %2").arg(dir_, what);
    return false;
  };
  const QDir d(dir_);
  if (!d.exists()) return fail("no such folder");
  const QString telemetry = d.filePath("telemetry.csv");
  if (!QFileInfo::exists(telemetry)) return fail("not a run folder (no telemetry.csv)");
  try {
    ticks_ = readTelemetry(telemetry.toStdString(), &truncated_rows_);
  } catch (const std::exception& e) {
    return fail(QString::fromStdString(e.what()));
  }
  if (truncated_rows_ > 0)
    warn(QString("run:%1: telemetry.csv: last row cut short, skipped").arg(dir_));

  rate_ = 0.0;
  QFile json(d.filePath("run.json"));
  if (json.open(QIODevice::ReadOnly)) {
    const QJsonDocument doc = QJsonDocument::fromJson(json.readAll());
    if (doc.isObject())
      rate_ = doc.object().value("frame_rate").toDouble(0.0);
    else
      warn(QString("run:%1: run.json is not valid JSON, ignored").arg(dir_));
  } else {
    warn(QString("run:%1: no run.json").arg(dir_));
  }
  if (!(rate_ > 0.0) && ticks_.size() >= 2 && ticks_.back().time > ticks_.front().time)
    rate_ = (ticks_.size() - 1) / (ticks_.back().time - ticks_.front().time);

  frame_files_.clear();
  video_.reset();
  const QDir frames(d.filePath("frames"));
  if (frames.exists()) {
    // NNNNNN.png, zero-padded: name order is frame order. *.part files are frames a killed
    // recorder did not finish; they are ignored.
    for (const QString& n : frames.entryList({"*.png"}, QDir::Files, QDir::Name))
      frame_files_.push_back(frames.filePath(n));
  }
  if (!frame_files_.empty()) {
    count_ = static_cast<long>(frame_files_.size());
  } else if (QFileInfo::exists(d.filePath("video.avi"))) {
    auto video = std::make_unique<VideoFileSource>("file:" + d.filePath("video.avi"),
                                                   d.filePath("video.avi"));
    QString why;
    if (!video->open(&why)) return fail(why);
    count_ = video->frameCount();
    if (!(rate_ > 0.0)) rate_ = video->frameRate();
    video_ = std::move(video);
  } else {
    return fail("no frames (neither frames/*.png nor video.avi)");
  }
  next_ = 0;
  return true;
}

double RunSource::stampOf(long index) const {
  const long n = static_cast<long>(ticks_.size());
  if (index < n) return ticks_[index].time;
  const double dt = rate_ > 0.0 ? 1.0 / rate_ : 0.0;
  return n > 0 ? ticks_.back().time + (index - n + 1) * dt : index * dt;
}

std::optional<Frame> RunSource::read(QString* error) {
  if (error) error->clear();
  if (video_) {
    QString why;
    auto f = video_->read(&why);
    if (!f) {
      if (!why.isEmpty() && error) *error = QString("run:%1: %2").arg(dir_, why);
      return std::nullopt;
    }
    f->stamp = stampOf(f->index);
    next_ = f->index + 1;
    return f;
  }
  if (next_ >= count_) return std::nullopt;
  const long i = next_;
  const cv::Mat m = cv::imread(frame_files_[i].toStdString(), cv::IMREAD_GRAYSCALE);
  if (m.empty()) {
    if (error)
      *error = QString("run:%1: %2: cannot decode (corrupt frame %3)")
                   .arg(dir_, QDir(dir_).relativeFilePath(frame_files_[i]))
                   .arg(i);
    return std::nullopt;
  }
  ++next_;
  return Frame{m, i, stampOf(i)};
}

bool RunSource::seek(long index) {
  if (index < 0 || (count_ >= 0 && index >= count_)) return false;
  if (video_ && !video_->seek(index)) return false;
  next_ = index;
  return true;
}

// ---- factory ----

std::unique_ptr<FrameSource> makeFrameSource(const QString& uri, QString* error) {
  const auto fail = [&](const QString& what) -> std::unique_ptr<FrameSource> {
    if (error) *error = what;
    return nullptr;
  };
  const qsizetype colon = uri.indexOf(':');
  const QString scheme = colon > 0 ? uri.left(colon) : QString();
  const QString arg = colon > 0 ? uri.mid(colon + 1) : QString();
  if (scheme.isEmpty())
    return fail(QString("frame source '%1': no scheme; valid: %2").arg(uri, kSchemes));
  if (scheme == "sim") return fail("sim: sources are opened by the engine");
  if (arg.isEmpty())
    return fail(QString("frame source '%1': nothing after '%2:'").arg(uri, scheme));
  if (scheme == "file") return std::make_unique<VideoFileSource>(uri, arg);
  if (scheme == "run") return std::make_unique<RunSource>(arg);
  if (scheme == "gst") return std::make_unique<LiveCaptureSource>(uri, arg);
  if (scheme == "camera") {
    bool ok = false;
    const int n = arg.toInt(&ok);
    if (!ok || n < 0)
      return fail(QString("frame source '%1': camera index must be an integer >= 0").arg(uri));
    return std::make_unique<LiveCaptureSource>(uri, n);
  }
  if (scheme == "images") {
    QString dir = arg;
    double fps = 30.0;
    const qsizetype q = arg.lastIndexOf("?fps=");
    if (q >= 0) {
      bool ok = false;
      fps = arg.mid(q + 5).toDouble(&ok);
      if (!ok || !(fps > 0.0) || fps > 1e4)
        return fail(QString("frame source '%1': fps must be a number in (0, 10000]").arg(uri));
      dir = arg.left(q);
    }
    return std::make_unique<ImageDirSource>(uri, dir, fps);
  }
  return fail(
      QString("frame source '%1': unknown scheme '%2:'; valid: %3").arg(uri, scheme, kSchemes));
}

}  // namespace visgrasp::runtime
