#pragma once
// Standard camera calibration from views of a printed board, beside the thesis's one-view method
// (calibrateFromView): a chessboard (OpenCV's findChessboardCorners + cornerSubPix) or a ChArUco
// board (the contrib aruco module's detectMarkers + interpolateCornersCharuco, partial views
// allowed), then calibrateCamera (lens model k1 k2 p1 p2 k3). Shared by `visgrasp-cli calibrate
// --board` and the window's calibration dialog. See docs/calibration.md.
#include <array>
#include <opencv2/core.hpp>
#include <optional>
#include <string>
#include <vector>

namespace visgrasp::vision {

enum class BoardKind { Chessboard, Charuco };

// A calibration board. Chessboard: `cols` x `rows` inner corners. ChArUco: `cols` x `rows`
// squares, (cols-1) x (rows-1) inner corners, a marker of `dictionary` in every white square.
struct BoardSpec {
  BoardKind kind = BoardKind::Chessboard;
  int cols = 9;
  int rows = 6;
  double square = 0.025;                        // m
  double marker = 0;                            // ChArUco: the markers' side, m
  std::string dictionary = kDefaultDictionary;  // ChArUco: OpenCV's DICT_* name
  static constexpr const char* kDefaultDictionary = "DICT_5X5_100";

  std::string text() const;  // "chessboard:9x6:25mm", "charuco:7x5:30mm:22mm:DICT_5X5_100"
  int cornerCount() const;   // inner corners of the whole board
  // The inner corners on the board (m, z = 0); a view's ids index this list.
  std::vector<cv::Point3f> corners() const;
};

// The ChArUco dictionaries by name (DICT_4X4_50 ... DICT_7X7_1000, DICT_ARUCO_ORIGINAL).
std::vector<std::string> charucoDictionaries();

// Parses "chessboard:COLSxROWS:SIZE" or "charuco:COLSxROWS:SQUARE:MARKER[:DICT]", sizes in mm
// ("25mm" or "25"), DICT with or without "DICT_", any case; nullopt with the reason in *error.
std::optional<BoardSpec> parseBoard(const std::string& text, std::string* error);

// A view of the board: the inner corners found (subpixel) and their ids (indices into
// BoardSpec::corners()).
struct BoardView {
  std::vector<cv::Point2f> corners;
  std::vector<int> ids;
  bool empty() const { return corners.empty(); }
};

inline constexpr int kMinViewCorners = 6;  // a ChArUco view with fewer corners is not used

// The board's inner corners in a grey 8-bit image: a chessboard's all or none; a ChArUco board's
// visible ones when there are at least kMinViewCorners of them, not all on one line; otherwise
// an empty view.
BoardView findBoardCorners(const cv::Mat& grey, const BoardSpec& board);

// Which cells of a 3x3 grid over the image the views' corners reach (row-major, top-left first).
struct Coverage {
  std::array<bool, 9> cells{};
  int reached() const;
  std::string missingText() const;  // "top-left, bottom-right" (empty when all are reached)
};
Coverage coverageOf(const std::vector<BoardView>& views, cv::Size image);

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

// Calibrates from the usable views (findBoardCorners). Refuses fewer than kMinBoardViews views,
// and views whose corners together miss a cell of the 3x3 grid.
BoardCalibration calibrateFromBoard(const std::vector<BoardView>& views, const BoardSpec& board,
                                    cv::Size image);

// The board to print, `square_px` pixels a square, with a white margin of half a square (grey,
// 8 bit).
cv::Mat drawBoard(const BoardSpec& board, int square_px);

// Writes an OpenCV calibration file (image_width, image_height, camera_matrix,
// distortion_coefficients, avg_reprojection_error) with cv::FileStorage, which ParamSet::loadFile
// reads as a camera file. False when the file cannot be opened for writing.
bool writeOpenCvCalibration(const std::string& path, const BoardCalibration& c);

}  // namespace visgrasp::vision
