#include "vision/board_calibration.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdio>
#include <opencv2/aruco/charuco.hpp>
#include <opencv2/calib3d.hpp>
#include <opencv2/imgproc.hpp>
#include <regex>

namespace visgrasp::vision {
namespace {

struct NamedDictionary {
  const char* name;
  cv::aruco::PREDEFINED_DICTIONARY_NAME id;
};
const NamedDictionary kDictionaries[] = {{"DICT_4X4_50", cv::aruco::DICT_4X4_50},
                                         {"DICT_4X4_100", cv::aruco::DICT_4X4_100},
                                         {"DICT_4X4_250", cv::aruco::DICT_4X4_250},
                                         {"DICT_4X4_1000", cv::aruco::DICT_4X4_1000},
                                         {"DICT_5X5_50", cv::aruco::DICT_5X5_50},
                                         {"DICT_5X5_100", cv::aruco::DICT_5X5_100},
                                         {"DICT_5X5_250", cv::aruco::DICT_5X5_250},
                                         {"DICT_5X5_1000", cv::aruco::DICT_5X5_1000},
                                         {"DICT_6X6_50", cv::aruco::DICT_6X6_50},
                                         {"DICT_6X6_100", cv::aruco::DICT_6X6_100},
                                         {"DICT_6X6_250", cv::aruco::DICT_6X6_250},
                                         {"DICT_6X6_1000", cv::aruco::DICT_6X6_1000},
                                         {"DICT_7X7_50", cv::aruco::DICT_7X7_50},
                                         {"DICT_7X7_100", cv::aruco::DICT_7X7_100},
                                         {"DICT_7X7_250", cv::aruco::DICT_7X7_250},
                                         {"DICT_7X7_1000", cv::aruco::DICT_7X7_1000},
                                         {"DICT_ARUCO_ORIGINAL", cv::aruco::DICT_ARUCO_ORIGINAL}};

const NamedDictionary* findDictionary(std::string name) {
  for (char& ch : name) ch = char(std::toupper(static_cast<unsigned char>(ch)));
  if (name.rfind("DICT_", 0) != 0) name = "DICT_" + name;
  for (const NamedDictionary& d : kDictionaries)
    if (name == d.name) return &d;
  return nullptr;
}

cv::Ptr<cv::aruco::Dictionary> dictionary(const std::string& name) {
  return cv::aruco::getPredefinedDictionary(findDictionary(name)->id);
}

// The OpenCV board of a ChArUco spec (parseBoard has checked it).
cv::Ptr<cv::aruco::CharucoBoard> charucoBoard(const BoardSpec& b) {
  return cv::aruco::CharucoBoard::create(b.cols, b.rows, float(b.square), float(b.marker),
                                         dictionary(b.dictionary));
}

std::string mm(double metres) {
  char s[32];
  std::snprintf(s, sizeof s, "%gmm", metres * 1e3);
  return s;
}

}  // namespace

std::string BoardSpec::text() const {
  const std::string size = std::to_string(cols) + "x" + std::to_string(rows) + ":" + mm(square);
  if (kind == BoardKind::Chessboard) return "chessboard:" + size;
  return "charuco:" + size + ":" + mm(marker) + ":" + dictionary;
}

int BoardSpec::cornerCount() const {
  return kind == BoardKind::Chessboard ? cols * rows : (cols - 1) * (rows - 1);
}

std::vector<cv::Point3f> BoardSpec::corners() const {
  if (kind == BoardKind::Charuco) return charucoBoard(*this)->chessboardCorners;
  std::vector<cv::Point3f> grid;
  for (int r = 0; r < rows; ++r)
    for (int c = 0; c < cols; ++c) grid.emplace_back(float(c * square), float(r * square), 0.f);
  return grid;
}

std::vector<std::string> charucoDictionaries() {
  std::vector<std::string> names;
  for (const NamedDictionary& d : kDictionaries) names.push_back(d.name);
  return names;
}

std::optional<BoardSpec> parseBoard(const std::string& text, std::string* error) {
  static const std::regex chess(R"(chessboard:(\d+)x(\d+):([0-9]*\.?[0-9]+)(mm)?)");
  static const std::regex charuco(
      R"(charuco:(\d+)x(\d+):([0-9]*\.?[0-9]+)(mm)?:([0-9]*\.?[0-9]+)(mm)?(:(\w+))?)");
  auto fail = [&](const std::string& why) {
    *error = "--board " + text + ": " + why;
    return std::nullopt;
  };
  std::smatch m;
  BoardSpec b;
  if (std::regex_match(text, m, chess)) {
    b.cols = std::stoi(m[1]);
    b.rows = std::stoi(m[2]);
    b.square = std::stod(m[3]) / 1e3;
    if (b.cols < 3 || b.rows < 3 || b.cols > 50 || b.rows > 50 || b.cols == b.rows)
      return fail(
          "3 to 50 inner corners each way, and not square (the board's orientation must be "
          "unambiguous)");
  } else if (std::regex_match(text, m, charuco)) {
    b.kind = BoardKind::Charuco;
    b.cols = std::stoi(m[1]);
    b.rows = std::stoi(m[2]);
    b.square = std::stod(m[3]) / 1e3;
    b.marker = std::stod(m[5]) / 1e3;
    if (m[8].matched) {
      const NamedDictionary* d = findDictionary(m[8]);
      if (!d) return fail("unknown dictionary " + m[8].str() + " (DICT_4X4_50 ... DICT_7X7_1000)");
      b.dictionary = d->name;
    }
    if (b.cols < 3 || b.rows < 3 || b.cols > 50 || b.rows > 50)
      return fail("3 to 50 squares each way");
    if (!(b.marker > 0 && b.marker < b.square))
      return fail("the marker must be smaller than the square");
    const int markers = b.cols * b.rows / 2;
    const int codes = dictionary(b.dictionary)->bytesList.rows;
    if (markers > codes)
      return fail(std::to_string(markers) + " markers, more than " + b.dictionary + "'s " +
                  std::to_string(codes) + " (a larger dictionary, e.g. DICT_5X5_250)");
  } else {
    return fail(
        "expected chessboard:COLSxROWS:SIZEmm (inner corners, square size), e.g. "
        "chessboard:9x6:25mm, or charuco:COLSxROWS:SQUAREmm:MARKERmm[:DICT] (squares, square and "
        "marker size, dictionary, default " +
        std::string(BoardSpec::kDefaultDictionary) + "), e.g. charuco:7x5:30mm:22mm");
  }
  if (!(b.square >= 1e-3 && b.square <= 1.0)) return fail("square size 1 to 1000 mm");
  return b;
}

namespace {

BoardView findCorners(const cv::Mat& grey, const BoardSpec& board) {
  BoardView v;
  if (board.kind == BoardKind::Chessboard) {
    const cv::Size pattern(board.cols, board.rows);
    const int flags =
        cv::CALIB_CB_ADAPTIVE_THRESH | cv::CALIB_CB_NORMALIZE_IMAGE | cv::CALIB_CB_FAST_CHECK;
    if (!cv::findChessboardCorners(grey, pattern, v.corners, flags)) return {};
    cv::cornerSubPix(grey, v.corners, cv::Size(5, 5), cv::Size(-1, -1),
                     cv::TermCriteria(cv::TermCriteria::EPS | cv::TermCriteria::COUNT, 40, 1e-3));
    for (int i = 0; i < int(v.corners.size()); ++i) v.ids.push_back(i);
    return v;
  }
  const cv::Ptr<cv::aruco::CharucoBoard> b = charucoBoard(board);
  std::vector<std::vector<cv::Point2f>> markers, rejected;
  std::vector<int> ids;
  cv::aruco::detectMarkers(grey, b->dictionary, markers, ids,
                           cv::aruco::DetectorParameters::create(), rejected);
  if (ids.empty()) return {};
  cv::aruco::refineDetectedMarkers(grey, b, markers, ids, rejected);
  cv::aruco::interpolateCornersCharuco(markers, ids, grey, b, v.corners, v.ids);
  if (int(v.ids.size()) < kMinViewCorners || cv::aruco::testCharucoCornersCollinear(b, v.ids))
    return {};
  return v;
}

}  // namespace

BoardView findBoardCorners(const cv::Mat& grey, const BoardSpec& board) {
  if (grey.empty() || grey.type() != CV_8UC1) return {};
  try {
    return findCorners(grey, board);
  } catch (const cv::Exception&) {  // an image OpenCV's finders cannot take: no board in it
    return {};
  }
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

Coverage coverageOf(const std::vector<BoardView>& views, cv::Size image) {
  Coverage c;
  for (const BoardView& v : views)
    for (const cv::Point2f& p : v.corners) {
      const int col = std::clamp(int(p.x * 3 / float(image.width)), 0, 2);
      const int row = std::clamp(int(p.y * 3 / float(image.height)), 0, 2);
      c.cells[size_t(row * 3 + col)] = true;
    }
  return c;
}

BoardCalibration calibrateFromBoard(const std::vector<BoardView>& views, const BoardSpec& board,
                                    cv::Size image) {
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
  // What calibrateCameraCharuco does too: each view's corners paired with the board's by id.
  const std::vector<cv::Point3f> grid = board.corners();
  std::vector<std::vector<cv::Point3f>> objects;
  std::vector<std::vector<cv::Point2f>> images;
  for (const BoardView& v : views) {
    std::vector<cv::Point3f> o;
    for (int id : v.ids) o.push_back(grid.at(size_t(id)));
    objects.push_back(std::move(o));
    images.push_back(v.corners);
  }
  cv::Mat k = cv::Mat::eye(3, 3, CV_64F), d = cv::Mat::zeros(1, 5, CV_64F);
  std::vector<cv::Mat> rvecs, tvecs;
  cv::Mat std_in, std_ex, per_view;
  try {
    out.rms = cv::calibrateCamera(objects, images, image, k, d, rvecs, tvecs, std_in, std_ex,
                                  per_view, 0);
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

cv::Mat drawBoard(const BoardSpec& board, int square_px) {
  // A chessboard's squares are one more than its inner corners each way; a ChArUco board's are
  // its size.
  const bool chess = board.kind == BoardKind::Chessboard;
  const int nx = chess ? board.cols + 1 : board.cols, ny = chess ? board.rows + 1 : board.rows;
  cv::Mat squares;
  if (chess) {
    squares.create(ny * square_px, nx * square_px, CV_8U);
    for (int r = 0; r < ny; ++r)
      for (int c = 0; c < nx; ++c)
        squares(cv::Rect(c * square_px, r * square_px, square_px, square_px))
            .setTo((r + c) % 2 == 0 ? 0 : 255);
  } else {
    charucoBoard(board)->draw(cv::Size(nx * square_px, ny * square_px), squares, 0, 1);
  }
  cv::Mat out;
  const int margin = square_px / 2;
  cv::copyMakeBorder(squares, out, margin, margin, margin, margin, cv::BORDER_CONSTANT, 255);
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
