#pragma once
// Standard camera calibration from views of a printed chessboard (OpenCV's
// findChessboardCorners + cornerSubPix + calibrateCamera, lens model k1 k2 p1 p2 k3), beside
// the thesis's one-view method (calibrateFromView). Shared by `visgrasp-cli calibrate --board`
// and the window's calibration dialog. See docs/calibration.md.
#include <array>
#include <opencv2/core.hpp>
#include <optional>
#include <string>
#include <vector>

namespace visgrasp::vision {

// A chessboard: `cols` x `rows` inner corners, `square` metres apart.
struct ChessboardSpec {
  int cols = 9;
  int rows = 6;
  double square = 0.025;
  std::string text() const;  // "chessboard:9x6:25mm"
};

// Parses "chessboard:COLSxROWS:SIZE" with SIZE in mm (e.g. "25mm" or "25"); nullopt with the
// reason in *error.
std::optional<ChessboardSpec> parseBoard(const std::string& text, std::string* error);

// The inner corners of the board in a grey image, row by row (subpixel), or empty when the
// whole board is not found.
std::vector<cv::Point2f> findBoardCorners(const cv::Mat& grey, const ChessboardSpec& board);

// Which cells of a 3x3 grid over the image the given corners reach (row-major, top-left first).
struct Coverage {
  std::array<bool, 9> cells{};
  int reached() const;
  std::string missingText() const;  // "top-left, bottom-right" (empty when all are reached)
};
Coverage coverageOf(const std::vector<std::vector<cv::Point2f>>& views, cv::Size image);

inline constexpr int kMinBoardViews = 8;  // fewer usable views are refused

struct BoardCalibration {
  bool ok = false;
  std::string error;             // why it was refused (ok == false)
  cv::Size image;                // image size, px
  cv::Mat camera_matrix;         // 3x3, CV_64F
  cv::Mat distortion;            // 1x5: k1 k2 p1 p2 k3
  double rms = 0;                // RMS reprojection error over every corner, px
  std::vector<double> view_rms;  // per view, px
};

// Calibrates from the corners of each usable view (findBoardCorners). Refuses fewer than
// kMinBoardViews views, and views whose corners together miss a cell of the 3x3 grid.
BoardCalibration calibrateFromBoard(const std::vector<std::vector<cv::Point2f>>& views,
                                    const ChessboardSpec& board, cv::Size image);

// Writes an OpenCV calibration file (image_width, image_height, camera_matrix,
// distortion_coefficients, avg_reprojection_error) with cv::FileStorage, which ParamSet::loadFile
// reads as a camera file. False when the file cannot be opened for writing.
bool writeOpenCvCalibration(const std::string& path, const BoardCalibration& c);

}  // namespace visgrasp::vision
