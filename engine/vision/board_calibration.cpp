#include "vision/board_calibration.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <opencv2/calib3d.hpp>
#include <opencv2/imgproc.hpp>
#include <regex>

namespace visgrasp::vision {

std::string ChessboardSpec::text() const {
  char mm[32];
  std::snprintf(mm, sizeof mm, "%g", square * 1e3);
  return "chessboard:" + std::to_string(cols) + "x" + std::to_string(rows) + ":" + mm + "mm";
}

std::optional<ChessboardSpec> parseBoard(const std::string& text, std::string* error) {
  static const std::regex re(R"(chessboard:(\d+)x(\d+):([0-9]*\.?[0-9]+)(mm)?)");
  std::smatch m;
  if (!std::regex_match(text, m, re)) {
    *error = "--board " + text +
             ": expected chessboard:COLSxROWS:SIZEmm (inner corners, square size), e.g. "
             "chessboard:9x6:25mm";
    return std::nullopt;
  }
  ChessboardSpec b;
  b.cols = std::stoi(m[1]);
  b.rows = std::stoi(m[2]);
  b.square = std::stod(m[3]) / 1e3;
  if (b.cols < 3 || b.rows < 3 || b.cols > 50 || b.rows > 50 || b.cols == b.rows) {
    *error = "--board " + text +
             ": 3 to 50 inner corners each way, and not square (the board's orientation must be "
             "unambiguous)";
    return std::nullopt;
  }
  if (!(b.square >= 1e-3 && b.square <= 1.0)) {
    *error = "--board " + text + ": square size 1 to 1000 mm";
    return std::nullopt;
  }
  return b;
}

std::vector<cv::Point2f> findBoardCorners(const cv::Mat& grey, const ChessboardSpec& board) {
  std::vector<cv::Point2f> corners;
  const cv::Size pattern(board.cols, board.rows);
  const int flags =
      cv::CALIB_CB_ADAPTIVE_THRESH | cv::CALIB_CB_NORMALIZE_IMAGE | cv::CALIB_CB_FAST_CHECK;
  if (!cv::findChessboardCorners(grey, pattern, corners, flags)) return {};
  cv::cornerSubPix(grey, corners, cv::Size(5, 5), cv::Size(-1, -1),
                   cv::TermCriteria(cv::TermCriteria::EPS | cv::TermCriteria::COUNT, 40, 1e-3));
  return corners;
}

int Coverage::reached() const {
  int n = 0;
  for (bool c : cells) n += c;
  return n;
}

std::string Coverage::missingText() const {
  static const char* names[9] = {"top-left", "top",         "top-right", "left",        "centre",
                                 "right",    "bottom-left", "bottom",    "bottom-right"};
  std::string s;
  for (int i = 0; i < 9; ++i)
    if (!cells[size_t(i)]) s += (s.empty() ? "" : ", ") + std::string(names[i]);
  return s;
}

Coverage coverageOf(const std::vector<std::vector<cv::Point2f>>& views, cv::Size image) {
  Coverage c;
  for (const auto& v : views)
    for (const cv::Point2f& p : v) {
      const int col = std::clamp(int(p.x * 3 / float(image.width)), 0, 2);
      const int row = std::clamp(int(p.y * 3 / float(image.height)), 0, 2);
      c.cells[size_t(row * 3 + col)] = true;
    }
  return c;
}

BoardCalibration calibrateFromBoard(const std::vector<std::vector<cv::Point2f>>& views,
                                    const ChessboardSpec& board, cv::Size image) {
  BoardCalibration out;
  out.image = image;
  if (int(views.size()) < kMinBoardViews) {
    out.error = std::to_string(views.size()) + " usable view(s) of the board; at least " +
                std::to_string(kMinBoardViews) + " are needed";
    return out;
  }
  const Coverage cov = coverageOf(views, image);
  if (cov.reached() < 9) {
    out.error = "the views do not cover the image: no board corner in the " + cov.missingText() +
                " cell(s) of a 3x3 grid over the image; add views with the board there";
    return out;
  }
  std::vector<cv::Point3f> grid;
  for (int r = 0; r < board.rows; ++r)
    for (int c = 0; c < board.cols; ++c)
      grid.emplace_back(float(c * board.square), float(r * board.square), 0.f);
  const std::vector<std::vector<cv::Point3f>> objects(views.size(), grid);
  cv::Mat k = cv::Mat::eye(3, 3, CV_64F), d = cv::Mat::zeros(1, 5, CV_64F);
  std::vector<cv::Mat> rvecs, tvecs;
  cv::Mat std_in, std_ex, per_view;
  try {
    out.rms =
        cv::calibrateCamera(objects, views, image, k, d, rvecs, tvecs, std_in, std_ex, per_view, 0);
  } catch (const cv::Exception& e) {
    out.error = "the calibration failed (" + e.msg + ")";
    return out;
  }
  out.camera_matrix = k;
  out.distortion = d.reshape(1, 1).clone();
  for (int i = 0; i < int(per_view.total()); ++i) out.view_rms.push_back(per_view.at<double>(i));
  out.ok = std::isfinite(out.rms);
  if (!out.ok) out.error = "the calibration did not converge";
  return out;
}

bool writeOpenCvCalibration(const std::string& path, const BoardCalibration& c) {
  cv::FileStorage fs;
  try {
    if (!fs.open(path, cv::FileStorage::WRITE | cv::FileStorage::FORMAT_YAML)) return false;
  } catch (const cv::Exception&) {
    return false;
  }
  fs << "image_width" << c.image.width;
  fs << "image_height" << c.image.height;
  fs << "camera_matrix" << c.camera_matrix;
  fs << "distortion_coefficients" << c.distortion;
  fs << "avg_reprojection_error" << c.rms;
  return true;
}

}  // namespace visgrasp::vision
