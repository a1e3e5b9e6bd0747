#pragma once
// Views of a 9x6-inner-corner, 25 mm chessboard and of a 9x7-square ChArUco board rendered
// independently of the project's code (OpenCV's undistortPoints, a ray-plane intersection, and
// OpenCV's own drawing of the ChArUco board as the texture) under known intrinsics and
// distortion, for the calibration tests (tests/cli, tests/gui).
#include <cmath>
#include <opencv2/aruco/charuco.hpp>
#include <opencv2/calib3d.hpp>
#include <opencv2/core.hpp>
#include <vector>

namespace visgrasp::test {

constexpr double kFx = 600, kFy = 610, kCx = 320, kCy = 240, kK1 = -0.15, kK2 = 0.02;
constexpr int kW = 640, kH = 480;
constexpr int kCols = 9, kRows = 6;  // inner corners
constexpr double kSquare = 0.025;    // m
constexpr int kSub = 3;              // supersamples per pixel and axis
// The ChArUco board: 9 x 7 squares of 30 mm, 22 mm markers of the default dictionary.
constexpr int kCharucoCols = 9, kCharucoRows = 7;
constexpr double kCharucoSquare = 0.030, kCharucoMarker = 0.022;
constexpr int kCharucoCorners = (kCharucoCols - 1) * (kCharucoRows - 1);
inline const char* const kCharucoSpec = "charuco:9x7:30mm:22mm";

// A board pose: the centre of the board (of a chessboard's inner-corner grid) projects (pinhole)
// to (u, v) at depth z, the board tilted by (rx, ry, rz) degrees.
struct Pose {
  double u, v, z, rx, ry, rz;
};

// Renders views of the chessboard: for each output subsample, the ray it comes from (the pixel
// undistorted with cv::undistortPoints to convergence), intersected with the board's plane; the
// subsamples' grey levels averaged (anti-aliased, sharp corners).
class BoardRenderer {
 public:
  BoardRenderer() {
    std::vector<cv::Point2d> px;
    px.reserve(size_t(kW) * kH * kSub * kSub);
    for (int y = 0; y < kH; ++y)
      for (int x = 0; x < kW; ++x)
        for (int j = 0; j < kSub; ++j)
          for (int i = 0; i < kSub; ++i)
            px.emplace_back(x + (i + 0.5) / kSub - 0.5, y + (j + 0.5) / kSub - 0.5);
    const cv::Matx33d k(kFx, 0, kCx, 0, kFy, kCy, 0, 0, 1);
    const cv::Matx<double, 1, 5> d(kK1, kK2, 0, 0, 0);
    cv::undistortPoints(
        px, rays_, k, d, cv::noArray(), cv::noArray(),
        cv::TermCriteria(cv::TermCriteria::COUNT | cv::TermCriteria::EPS, 200, 1e-10));
  }

  // The chessboard.
  cv::Mat render(const Pose& p) const {
    return trace(p, {(kCols - 1) * kSquare / 2, (kRows - 1) * kSquare / 2}, chessShade);
  }

  // The ChArUco board, OpenCV's drawing of it (charucoTexture()) as the texture.
  cv::Mat renderCharuco(const Pose& p) const {
    static const cv::Mat tex = charucoTexture();
    const double w = kCharucoCols * kCharucoSquare, h = kCharucoRows * kCharucoSquare;
    return trace(p, {w / 2, h / 2}, [&](double bx, double by) -> double {
      // A white margin of half a square, then grey.
      const double m = kCharucoSquare / 2;
      if (bx < -m || by < -m || bx >= w + m || by >= h + m) return 120;
      if (bx < 0 || by < 0 || bx >= w || by >= h) return 230;
      const int x = int(bx / kTexel), y = int(by / kTexel);
      return tex.at<uchar>(std::min(y, tex.rows - 1), std::min(x, tex.cols - 1)) > 127 ? 230 : 25;
    });
  }

 private:
  static constexpr double kTexel = 0.0005;  // m, the ChArUco texture's pixel

  static cv::Mat charucoTexture() {
    const auto board = cv::aruco::CharucoBoard::create(
        kCharucoCols, kCharucoRows, float(kCharucoSquare), float(kCharucoMarker),
        cv::aruco::getPredefinedDictionary(cv::aruco::DICT_5X5_100));
    cv::Mat tex;
    board->draw(cv::Size(int(std::lround(kCharucoCols * kCharucoSquare / kTexel)),
                         int(std::lround(kCharucoRows * kCharucoSquare / kTexel))),
                tex, 0, 1);
    return tex;
  }

  // Each subsample's ray meets the board's plane at board coordinates (bx, by) (m, x right and
  // y down on the board, `centre` at the pose's point); shade(bx, by) is its grey level.
  template <class Shade>
  cv::Mat trace(const Pose& p, cv::Vec2d centre_on_board, Shade shade) const {
    cv::Matx33d r;
    cv::Rodrigues(cv::Vec3d(p.rx, p.ry, p.rz) * (CV_PI / 180), r);
    const cv::Vec3d centre(p.z * (p.u - kCx) / kFx, p.z * (p.v - kCy) / kFy, p.z);
    const cv::Vec3d t = centre - r * cv::Vec3d(centre_on_board[0], centre_on_board[1], 0);
    const cv::Vec3d n = r * cv::Vec3d(0, 0, 1), ex = r * cv::Vec3d(1, 0, 0),
                    ey = r * cv::Vec3d(0, 1, 0);
    cv::Mat img(kH, kW, CV_8U);
    size_t s = 0;
    for (int y = 0; y < kH; ++y)
      for (int x = 0; x < kW; ++x) {
        double sum = 0;
        for (int q = 0; q < kSub * kSub; ++q, ++s) {
          const cv::Vec3d ray(rays_[s].x, rays_[s].y, 1);
          const double lambda = n.dot(t) / n.dot(ray);
          const cv::Vec3d hit = lambda * ray - t;
          sum += shade(hit.dot(ex), hit.dot(ey));
        }
        img.at<uchar>(y, x) = cv::saturate_cast<uchar>(sum / (kSub * kSub));
      }
    return img;
  }

  // Board coordinates (m, origin at the first inner corner): squares, a white margin, grey.
  static double chessShade(double bx, double by) {
    const double sx = bx / kSquare, sy = by / kSquare;
    if (sx >= -1 && sx < kCols && sy >= -1 && sy < kRows)
      return (int(std::floor(sx)) + int(std::floor(sy))) % 2 == 0 ? 230 : 25;
    if (sx >= -2 && sx < kCols + 1 && sy >= -2 && sy < kRows + 1) return 230;
    return 120;
  }
  std::vector<cv::Point2d> rays_;
};

// 12 views over the whole image (every cell of a 3x3 grid), 0.45 to 0.7 m, tilted up to 30 deg.
inline std::vector<Pose> coveringPoses() {
  return {
      {170, 130, 0.60, 25, -20, 5},  {320, 130, 0.60, 30, 0, -8},    {470, 130, 0.60, 20, 25, 3},
      {170, 240, 0.60, -5, -30, 10}, {320, 240, 0.50, 0, 0, 0},      {470, 240, 0.60, 5, 30, -5},
      {170, 350, 0.60, -25, -20, 0}, {320, 350, 0.60, -30, 5, 6},    {470, 350, 0.60, -20, 25, -4},
      {320, 240, 0.45, 20, 20, 15},  {320, 240, 0.55, -20, 25, -12}, {300, 220, 0.70, 10, -25, 30}};
}

// 12 views of the ChArUco board over the whole image, 0.42 to 0.65 m, tilted up to 30 deg; the
// first four in the image's corners with part of the board outside the image.
inline std::vector<Pose> charucoPoses() {
  return {
      {110, 80, 0.45, 20, -20, 5},   {530, 80, 0.45, 25, 20, -6},    {110, 400, 0.45, -20, -25, 4},
      {530, 400, 0.45, -25, 20, -3}, {320, 130, 0.60, 30, 0, -8},    {170, 240, 0.60, -5, -30, 10},
      {470, 240, 0.60, 5, 30, -5},   {320, 350, 0.60, -30, 5, 6},    {320, 240, 0.55, 0, 0, 0},
      {320, 240, 0.50, 20, 20, 15},  {320, 240, 0.58, -20, 25, -12}, {300, 220, 0.65, 10, -25, 30}};
}

}  // namespace visgrasp::test
