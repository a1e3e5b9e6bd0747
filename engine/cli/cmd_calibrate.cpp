// visgrasp-cli calibrate: camera lambda_x, lambda_y from one view of the target at a known
// distance (thesis 3.4, 3.5), written as a camera file; or, with --board, the standard
// calibration from views of a chessboard or a ChArUco board (docs/calibration.md), written as an
// OpenCV calibration file; or, with --print-board, the board's image to print.
#include <QImage>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QTextStream>
#include <cmath>
#include <opencv2/imgcodecs.hpp>

#include "cli_common.h"
#include "command.h"
#include "vision/board_calibration.h"
#include "vision/detector.h"

namespace visgrasp::cli {
namespace {

// --print-board: the board as a PNG at --dpi (default 300), the resolution in the file so that
// it prints at its size.
int printBoard(const QCommandLineParser& parser, const QString& name) {
  std::string why;
  const auto board = vision::parseBoard(parser.value("print-board").toStdString(), &why);
  if (!board)
    return usageError(name, QString::fromStdString(why).replace("--board", "--print-board"));
  if (!parser.isSet("out")) return usageError(name, "--out board.png is required");
  if (parser.isSet("board") || !parser.positionalArguments().isEmpty() || parser.isSet("image"))
    return usageError(name, "--print-board writes a board; it takes no images");
  bool ok = true;
  const double dpi = parser.isSet("dpi") ? parser.value("dpi").toDouble(&ok) : 300.0;
  if (!ok || !(dpi >= 50 && dpi <= 1200)) return usageError(name, "--dpi: 50 to 1200");
  const int square_px = int(std::lround(board->square / 0.0254 * dpi));
  if (square_px < (board->kind == vision::BoardKind::Charuco ? 24 : 4))
    return usageError(name, QString("--dpi %1: a square of %2 px is too small to print; a higher "
                                    "--dpi or larger squares")
                                .arg(dpi)
                                .arg(square_px));
  const cv::Mat img = vision::drawBoard(*board, square_px);
  QImage q(img.data, img.cols, img.rows, int(img.step), QImage::Format_Grayscale8);
  q.setDotsPerMeterX(int(std::lround(dpi / 0.0254)));
  q.setDotsPerMeterY(int(std::lround(dpi / 0.0254)));
  const QString file = parser.value("out");
  if (!q.save(file, "PNG")) {
    QTextStream(stderr) << "visgrasp-cli calibrate: " << file << ": cannot write\n";
    return 1;
  }
  const double px_mm = 25.4 / dpi;
  QTextStream(stdout) << QString(
                             "wrote %1: %2, %3x%4 px at %5 dpi = %6 x %7 mm, squares %8 mm; print "
                             "at 100 % (no fit to page), then measure a square\n")
                             .arg(file, QString::fromStdString(board->text()))
                             .arg(img.cols)
                             .arg(img.rows)
                             .arg(dpi)
                             .arg(img.cols * px_mm, 0, 'f', 1)
                             .arg(img.rows * px_mm, 0, 'f', 1)
                             .arg(square_px * px_mm, 0, 'f', 2);
  return 0;
}

// --board: intrinsics and distortion from views of a chessboard or a ChArUco board
// (docs/calibration.md).
int runBoardCalibration(const QCommandLineParser& parser, const QString& name) {
  std::string why;
  const auto board = vision::parseBoard(parser.value("board").toStdString(), &why);
  if (!board) return usageError(name, QString::fromStdString(why));
  const QStringList images = parser.positionalArguments();
  if (images.isEmpty()) return usageError(name, "--board needs the IMAGES of the board");
  if (!parser.isSet("out")) return usageError(name, "--out camera.yaml is required");
  if (parser.isSet("image") || parser.isSet("distance"))
    return usageError(name, "--image and --distance are the one-view method's, not --board's");
  QTextStream out(stdout), err(stderr);
  const bool json = parser.isSet("json");
  std::vector<vision::BoardView> views;
  QStringList used, no_board, skipped;
  cv::Size size;
  for (const QString& path : images) {
    const cv::Mat grey = cv::imread(path.toStdString(), cv::IMREAD_GRAYSCALE);
    if (grey.empty()) {
      err << "visgrasp-cli calibrate: " << path << ": cannot read the image (skipped)\n";
      skipped << path;
      continue;
    }
    if (size.empty()) size = grey.size();
    if (grey.size() != size) {
      err << "visgrasp-cli calibrate: " << path << ": " << grey.cols << "x" << grey.rows
          << ", not the first image's " << size.width << "x" << size.height << " (skipped)\n";
      skipped << path;
      continue;
    }
    vision::BoardView view = vision::findBoardCorners(grey, *board);
    if (view.empty()) {
      err << "visgrasp-cli calibrate: " << path << ": no board found"
          << (board->kind == vision::BoardKind::Charuco
                  ? QString(" (at least %1 corners off one line)").arg(vision::kMinViewCorners)
                  : QString())
          << " (skipped)\n";
      no_board << path;
      continue;
    }
    views.push_back(std::move(view));
    used << path;
  }
  const vision::BoardCalibration c = vision::calibrateFromBoard(views, *board, size);
  if (!c.ok) {
    err << "visgrasp-cli calibrate: " << QString::fromStdString(c.error) << "\n";
    if (!no_board.isEmpty())
      err << "visgrasp-cli calibrate: no board found in " << no_board.join(", ") << "\n";
    return 1;
  }
  const QString file = parser.value("out");
  if (!vision::writeOpenCvCalibration(file.toStdString(), c)) {
    err << "visgrasp-cli calibrate: " << file << ": cannot write\n";
    return 1;
  }
  const cv::Mat& k = c.camera_matrix;
  const double* d = c.distortion.ptr<double>();
  if (json) {
    QJsonArray per_view;
    for (int i = 0; i < used.size(); ++i)
      per_view.append(QJsonObject{{"image", used[i]},
                                  {"corners", int(views[size_t(i)].corners.size())},
                                  {"rms_px", c.view_rms[size_t(i)]}});
    QJsonObject o{{"board", QString::fromStdString(board->text())},
                  {"image_width", size.width},
                  {"image_height", size.height},
                  {"rms_px", c.rms},
                  {"views", per_view},
                  {"no_board", QJsonArray::fromStringList(no_board)},
                  {"skipped", QJsonArray::fromStringList(skipped)},
                  {"lx", k.at<double>(0, 0)},
                  {"ly", k.at<double>(1, 1)},
                  {"cx", k.at<double>(0, 2)},
                  {"cy", k.at<double>(1, 2)},
                  {"k1", d[0]},
                  {"k2", d[1]},
                  {"p1", d[2]},
                  {"p2", d[3]},
                  {"k3", d[4]},
                  {"out", file}};
    out << QJsonDocument(o).toJson(QJsonDocument::Compact) << "\n";
    return 0;
  }
  out << "board " << QString::fromStdString(board->text()) << ", " << used.size() << " of "
      << images.size() << " images used, " << size.width << "x" << size.height << "\n";
  if (!no_board.isEmpty()) out << "no board found in: " << no_board.join(", ") << "\n";
  if (!skipped.isEmpty()) out << "skipped: " << skipped.join(", ") << "\n";
  out << "per view: corners of " << board->cornerCount() << ", reprojection error (RMS, px):\n";
  for (int i = 0; i < used.size(); ++i)
    out << QString("  %1  %2  %3\n")
               .arg(views[size_t(i)].corners.size(), 4)
               .arg(c.view_rms[size_t(i)], 6, 'f', 3)
               .arg(used[i]);
  out << QString("RMS reprojection error %1 px\n").arg(c.rms, 0, 'f', 3);
  out << QString("lx %1  ly %2  cx %3  cy %4 px\n")
             .arg(k.at<double>(0, 0), 0, 'f', 2)
             .arg(k.at<double>(1, 1), 0, 'f', 2)
             .arg(k.at<double>(0, 2), 0, 'f', 2)
             .arg(k.at<double>(1, 2), 0, 'f', 2);
  out << QString("k1 %1  k2 %2  p1 %3  p2 %4  k3 %5\n")
             .arg(d[0], 0, 'f', 5)
             .arg(d[1], 0, 'f', 5)
             .arg(d[2], 0, 'f', 5)
             .arg(d[3], 0, 'f', 5)
             .arg(d[4], 0, 'f', 5);
  out << "wrote " << file << "\n";
  return 0;
}

int runCalibrate(const QStringList& args) {
  const QString name = "calibrate";
  QCommandLineParser parser;
  parser.setApplicationDescription(
      "Calibrates lambda_x = z (u2-u1)/W and lambda_y = z (v2-v1)/H (thesis 3.4, 3.5) from one "
      "image of the target, camera level and facing it; --distance is the camera-to-axis "
      "distance of the can (m). Writes camera.* as YAML.\n"
      "With --board chessboard:COLSxROWS:SIZEmm IMAGES... (inner corners) or --board "
      "charuco:COLSxROWS:SQUAREmm:MARKERmm[:DICT] IMAGES... (squares; DICT default "
      "DICT_5X5_100): the standard calibration (OpenCV's calibrateCamera, k1 k2 p1 p2 k3) from at "
      "least 8 views of a printed board that together reach every cell of a 3x3 grid over the "
      "image; prints the RMS and per-view reprojection errors and writes an OpenCV calibration "
      "file (docs/calibration.md).\n"
      "With --print-board SPEC --out board.png [--dpi N]: writes the board to print.");
  parser.addPositionalArgument("IMAGES", "With --board: the images of the board.", "[IMAGES...]");
  parser.addOption({"image", "Image of the target (far features visible).", "FILE"});
  parser.addOption({"distance", "Camera centre to the can's axis, m.", "M"});
  parser.addOption({"out", "Camera file to write.", "camera.yaml"});
  parser.addOption(
      {"target", "Target spec file (default: resources/targets/family.yaml).", "FILE"});
  parser.addOption({"board",
                    "Board calibration: chessboard:9x6:25mm (inner corners, square size) or "
                    "charuco:7x5:30mm:22mm[:DICT] (squares, square and marker size).",
                    "SPEC"});
  parser.addOption({"print-board", "Write the board SPEC as a PNG to print (--out).", "SPEC"});
  parser.addOption({"dpi", "With --print-board: printer resolution (default 300).", "N"});
  parser.addOption({"json", "With --board: print the result as one JSON object."});
  addModelOptions(parser);
  int code = 0;
  if (!parseArgs(parser, name, args, code)) return code;
  if (parser.isSet("print-board")) return printBoard(parser, name);
  if (parser.isSet("dpi")) return usageError(name, "--dpi goes with --print-board");
  if (parser.isSet("board")) return runBoardCalibration(parser, name);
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
