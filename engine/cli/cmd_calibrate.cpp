// visgrasp-cli calibrate: camera lambda_x, lambda_y from one view of the target at a known
// distance (thesis 3.4, 3.5), written as a camera file.
#include <QJsonDocument>
#include <QJsonObject>
#include <QTextStream>
#include <opencv2/imgcodecs.hpp>

#include "cli_common.h"
#include "command.h"
#include "vision/detector.h"

namespace visgrasp::cli {
namespace {

int runCalibrate(const QStringList& args) {
  const QString name = "calibrate";
  QCommandLineParser parser;
  parser.setApplicationDescription(
      "Calibrates lambda_x = z (u2-u1)/W and lambda_y = z (v2-v1)/H (thesis 3.4, 3.5) from one "
      "image of the target, camera level and facing it; --distance is the camera-to-axis "
      "distance of the can (m). Writes camera.* as YAML.");
  parser.addOption({"image", "Image of the target (far features visible).", "FILE"});
  parser.addOption({"distance", "Camera centre to the can's axis, m.", "M"});
  parser.addOption({"out", "Camera file to write.", "camera.yaml"});
  parser.addOption(
      {"target", "Target spec file (default: resources/targets/family.yaml).", "FILE"});
  addModelOptions(parser);
  int code = 0;
  if (!parseArgs(parser, name, args, code)) return code;
  if (!parser.positionalArguments().isEmpty())
    return usageError(name, "unexpected argument '" + parser.positionalArguments().first() + "'");
  if (!parser.isSet("image")) return usageError(name, "--image FILE is required");
  if (!parser.isSet("out")) return usageError(name, "--out camera.yaml is required");
  bool ok = false;
  const double distance = parser.value("distance").toDouble(&ok);
  if (!ok || !(distance > 0.05 && distance < 20))
    return usageError(name, "--distance M is required: the camera-to-axis distance, 0.05..20 m");
  ParamSet params;
  vision::DetectorConfig cfg;
  try {
    params = loadModelOptions(parser);
    cfg = vision::DetectorConfig::fromParams(params);
    cfg.family = loadTargetOption(parser);
  } catch (const ConfigError& e) {
    return usageError(name, QString::fromStdString(e.what()));
  }
  QTextStream err(stderr);
  const cv::Mat img = cv::imread(parser.value("image").toStdString(), cv::IMREAD_GRAYSCALE);
  if (img.empty()) {
    err << "visgrasp-cli calibrate: " << parser.value("image") << ": cannot read the image\n";
    return 1;
  }
  if (!parser.isSet("camera")) {
    // No camera file: principal point at the image centre, lx/ly only start values.
    params.set("camera.width", img.cols, "image");
    params.set("camera.height", img.rows, "image");
    params.set("camera.cx", (img.cols - 1) / 2.0, "image");
    params.set("camera.cy", (img.rows - 1) / 2.0, "image");
    cfg.camera = CameraModel::fromParams(params);
  }
  vision::Detector det(cfg);
  const vision::Detection d = det.detect(img);
  if (!d.far.found) {
    err << "visgrasp-cli calibrate: " << parser.value("image")
        << ": far features not found (the whole pattern must be in view)\n";
    return 1;
  }
  const TargetSpec* spec = cfg.family.find(d.far.id);
  double lx = 0, ly = 0;
  if (!spec || !vision::calibrateFromView(d.far, *spec, distance, &lx, &ly)) {
    err << "visgrasp-cli calibrate: the view cannot be used (distance inside the can?)\n";
    return 1;
  }
  try {
    params.set("camera.lx", lx, "calibration");
    params.set("camera.ly", ly, "calibration");
    params.saveFile(parser.value("out").toStdString(), {"camera."});
  } catch (const ConfigError& e) {
    err << "visgrasp-cli calibrate: " << e.what() << "\n";
    return 1;
  }
  QJsonObject o{{"lx", lx},
                {"ly", ly},
                {"id", d.far.id},
                {"tl", QJsonArray{d.far.tl.x, d.far.tl.y}},
                {"br", QJsonArray{d.far.br.x, d.far.br.y}},
                {"out", parser.value("out")}};
  QTextStream(stdout) << QJsonDocument(o).toJson(QJsonDocument::Compact) << "\n";
  return 0;
}

static Registrar reg("calibrate", "Calibrate lambda_x, lambda_y from one view (3.4, 3.5)",
                     runCalibrate);

}  // namespace
}  // namespace visgrasp::cli
