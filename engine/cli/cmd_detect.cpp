// visgrasp-cli detect: runs the target detector on images, folders of images or videos and prints
// one JSON object per frame (docs/vision.md).
#include <QDir>
#include <QElapsedTimer>
#include <QFileInfo>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QTextStream>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/videoio.hpp>

#include "cli_common.h"
#include "command.h"
#include "vision/detector.h"

namespace visgrasp::cli {
namespace {

QJsonValue point(const cv::Point2d& p) {
  return QJsonArray{p.x, p.y};
}

QJsonValue features(const vision::Features& f) {
  if (!f.found) return QJsonValue::Null;
  // The corners where they are in the image, and "ideal": the same corners undistorted (the
  // pinhole positions the control law uses; equal to the image ones without lens distortion).
  QJsonObject o{{"tl", point(f.raw_tl)}, {"br", point(f.raw_br)}};
  if (f.has_tr) o["tr"] = point(f.raw_tr);
  if (f.has_bl) o["bl"] = point(f.raw_bl);
  QJsonObject ideal{{"tl", point(f.tl)}, {"br", point(f.br)}};
  if (f.has_tr) ideal["tr"] = point(f.tr);
  if (f.has_bl) ideal["bl"] = point(f.bl);
  o["ideal"] = ideal;
  o["id"] = f.id;
  o["depths_m"] = QJsonArray{f.depth_tl, f.depth_br};
  o["confidence"] = f.confidence;
  return o;
}

bool isImageFile(const QString& path) {
  static const QStringList ext = {"png", "jpg", "jpeg", "pgm", "ppm", "pnm", "bmp", "tif", "tiff"};
  return ext.contains(QFileInfo(path).suffix().toLower());
}

int runDetect(const QStringList& args) {
  const QString name = "detect";
  QCommandLineParser parser;
  parser.setApplicationDescription(
      "Detects the target in each frame of the inputs (images, folders of images, video files) "
      "and prints one JSON object per frame: frame, source, far, near, id, depth_m, time_us.");
  parser.addPositionalArgument("INPUT", "Image, folder of images or video file.", "INPUT...");
  parser.addOption(
      {"target", "Target spec file (default: resources/targets/family.yaml).", "FILE"});
  parser.addOption(
      {"mode", "full (default: the image as given) or thesis (160x120).", "full|thesis"});
  addModelOptions(parser);
  int code = 0;
  if (!parseArgs(parser, name, args, code)) return code;
  const QStringList inputs = parser.positionalArguments();
  if (inputs.isEmpty())
    return usageError(name, "needs at least one INPUT (image, folder or video)");

  vision::DetectorConfig cfg;
  try {
    ParamSet params = loadModelOptions(parser);
    if (parser.isSet("mode")) {
      const QString m = parser.value("mode");
      if (m != "full" && m != "thesis")
        return usageError(name, "--mode must be full or thesis, got '" + m + "'");
      params.setFromText("vision.mode", m.toStdString(), "--mode");
    }
    cfg = vision::DetectorConfig::fromParams(params);
    cfg.family = loadTargetOption(parser);
  } catch (const ConfigError& e) {
    return usageError(name, QString::fromStdString(e.what()));
  }
  const bool camera_given = parser.isSet("camera");
  vision::Detector detector(cfg);
  QTextStream out(stdout), err(stderr);
  int frame = 0;
  bool failed = false;
  cv::Mat grey;
  auto process = [&](const cv::Mat& image, const QString& source) {
    vision::toGrey8(image, grey);
    if (!camera_given && (cfg.camera.width != grey.cols || cfg.camera.height != grey.rows)) {
      // Without a camera file, the default camera is assumed centred on this image's size.
      vision::DetectorConfig c = detector.config();
      c.camera = vision::centredOn(cfg.camera, grey.cols, grey.rows);
      detector.setConfig(c);
    }
    QElapsedTimer timer;
    timer.start();
    const vision::Detection d = detector.detect(grey);
    const double us = timer.nsecsElapsed() / 1e3;
    QJsonObject o{{"frame", frame++}, {"source", source}};
    if (d.status != vision::DetectStatus::Ok) {
      err << "visgrasp-cli detect: " << source << ": " << QString::fromStdString(d.message) << "\n";
      o["error"] = QString::fromStdString(d.message);
      failed = true;
    }
    o["far"] = features(d.far);
    o["near"] = features(d.near);
    o["id"] = d.found ? QJsonValue(d.id) : QJsonValue::Null;
    o["depth_m"] = d.found ? QJsonValue(d.depth_m) : QJsonValue::Null;
    o["confidence"] = d.confidence;
    o["time_us"] = us;
    out << QJsonDocument(o).toJson(QJsonDocument::Compact) << "\n";
    out.flush();
  };
  auto unreadable = [&](const QString& path, const QString& why) {
    err << "visgrasp-cli detect: " << path << ": " << why << " (skipped)\n";
    failed = true;
  };
  auto processFile = [&](const QString& path) {
    if (isImageFile(path)) {
      const cv::Mat img = cv::imread(path.toStdString(), cv::IMREAD_UNCHANGED);
      if (img.empty()) return unreadable(path, "cannot read the image");
      return process(img, path);
    }
    cv::VideoCapture cap(path.toStdString());
    if (!cap.isOpened()) return unreadable(path, "neither a readable image nor a video");
    cv::Mat img;
    int n = 0;
    while (cap.read(img) && !img.empty()) {
      process(img, path);
      ++n;
    }
    if (n == 0) unreadable(path, "video without readable frames");
  };
  for (const QString& input : inputs) {
    const QFileInfo info(input);
    if (!info.exists()) {
      unreadable(input, "no such file or folder");
      continue;
    }
    if (info.isDir()) {
      const QStringList files = QDir(input).entryList(QDir::Files, QDir::Name);
      int n = 0;
      for (const QString& f : files)
        if (isImageFile(f)) processFile(QDir(input).filePath(f)), ++n;
      if (n == 0) unreadable(input, "folder holds no images");
    } else {
      processFile(input);
    }
  }
  return failed ? 1 : 0;
}

static Registrar reg("detect", "Detect the target in images, folders or videos (JSON lines)",
                     runDetect);

}  // namespace
}  // namespace visgrasp::cli
