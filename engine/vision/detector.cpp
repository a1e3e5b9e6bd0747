#include "vision/detector.h"

#include <algorithm>
#include <climits>
#include <cmath>
#include <cstring>
#include <limits>
#include <numbers>
#include <tuple>
#include <opencv2/core/hal/intrin.hpp>
#include <opencv2/imgproc.hpp>

namespace visgrasp::vision {

namespace {

// The thesis's 5x5 corner templates (3.1) on 0/1 pixels (1 = white, 0 = black), with the corner
// pixel at the centre: top-left = black below-right, white elsewhere (a bright background). The
// same corners before a dark background (black outside the silhouette) are checked too; the
// smaller SSD counts.
int ssdCorner(const cv::Mat& bin, int x, int y, bool top_left) {
  int bright = 0, dark = 0;
  for (int j = -2; j <= 2; ++j) {
    const unsigned char* row = bin.ptr<unsigned char>(y + j);
    for (int i = -2; i <= 2; ++i) {
      const int a = top_left ? i : -i, b = top_left ? j : -j;  // BR = TL turned by 180 deg
      const int p_bright = (a >= 0 && b >= 0) ? 0 : 1;
      const int p_dark = (a >= 0 && b < 0) ? 1 : 0;
      const int v = row[x + i];
      bright += (v - p_bright) * (v - p_bright);  // (3.1)
      dark += (v - p_dark) * (v - p_dark);
    }
  }
  return std::min(bright, dark);
}
int ssdTopLeft(const cv::Mat& bin, int x, int y) {
  return ssdCorner(bin, x, y, true);
}
int ssdBottomRight(const cv::Mat& bin, int x, int y) {
  return ssdCorner(bin, x, y, false);
}
// The best (least SSD) top-left or bottom-right corner in [x0, x1] x [y0, y1] (kept 2 px inside
// the image): {x, y, SSD}, x = -1 if the window is empty.
std::array<int, 3> bestCorner(const cv::Mat& bin, int x0, int x1, int y0, int y1, bool top_left) {
  int bs = 1 << 20, bx = -1, by = -1;
  for (int y = std::max(2, y0); y <= std::min(bin.rows - 3, y1); ++y)
    for (int x = std::max(2, x0); x <= std::min(bin.cols - 3, x1); ++x) {
      const int s = top_left ? ssdTopLeft(bin, x, y) : ssdBottomRight(bin, x, y);
      if (s < bs) bs = s, bx = x, by = y;
    }
  return {bx, by, bs};
}

// The line u = a + b v (|b| <= 0.3: the silhouettes of an upright cylinder are near vertical)
// through the most points: of the lines through two of them that `accept` (where the side can
// be, from where it was seen), the one most points lie within a pixel of (a background edge
// some rows run into, or a stripe's end, lies off it), then least squares on those (twice: a
// few rows past a corner, where the band's edge curves into the silhouette, pull the first fit
// over by up to a pixel). The first n_dark points (black-band rows) count twice and alone make
// the least squares when they hold the line: a white band's shading falls off toward the limb
// and can move its edge in. With a slope given (fixed_b not NaN) only the offset is fitted.
// Returns the points' score on the line (0: no line) and the rows its points span.
template <class Accept>
int fitLine(const std::vector<cv::Point2d>& pts, int n_dark, double fixed_b, Accept accept,
            double* a, double* b, double* span) {
  const int n = static_cast<int>(pts.size());
  if (n < 4) return 0;
  const bool fixed = !std::isnan(fixed_b);
  // The score of the first `last` points within tol of a line, and the rows they span.
  auto onLine = [&](double aa, double bb, double tol, int last, double* lo_hi = nullptr) {
    int fit = 0;
    double lo = 1e9, hi = -1e9;
    for (int k = 0; k < last; ++k)
      if (std::abs(pts[k].x - (aa + bb * pts[k].y)) < tol) {
        fit += k < n_dark ? 2 : 1;
        lo = std::min(lo, pts[k].y), hi = std::max(hi, pts[k].y);
      }
    if (lo_hi) *lo_hi = hi - lo;
    return fit;
  };
  const int stride = std::max(1, n / 32);  // (the candidate lines from at most ~32 points)
  int best = 0;
  double best_a = 0, best_b = 0;
  for (int i = 0; i < n; i += stride)
    for (int j = fixed ? i : i + stride; j < (fixed ? i + 1 : n); j += stride) {
      double bb = fixed_b;
      if (!fixed) {
        const double dv = pts[j].y - pts[i].y;
        if (std::abs(dv) < 3) continue;
        bb = (pts[j].x - pts[i].x) / dv;
      }
      if (!(std::abs(bb) <= 0.3)) continue;
      const double aa = pts[i].x - bb * pts[i].y;
      if (!accept(aa, bb)) continue;
      const int fit = onLine(aa, bb, 1.0, n);
      if (fit > best) best = fit, best_a = aa, best_b = bb;
    }
  if (best < std::max(5, (n + n_dark) / 3)) return 0;
  *a = best_a, *b = best_b;
  for (int pass = 0; pass < 2; ++pass) {
    const double tol = pass == 0 ? 1.0 : 0.75;
    // The dark points alone when those on the line span most of what all of them span.
    double all_extent = 0, dark_extent = 0;
    onLine(*a, *b, tol, n, &all_extent);
    const int m_dark = onLine(*a, *b, tol, n_dark, &dark_extent) / 2;
    const int last = m_dark >= 4 && dark_extent >= 0.5 * all_extent ? n_dark : n;
    double m = 0, sv = 0, su = 0, svv = 0, svu = 0;
    for (int k = 0; k < last; ++k) {
      const cv::Point2d& p = pts[k];
      if (std::abs(p.x - (*a + *b * p.y)) >= tol) continue;
      m += 1, sv += p.y, su += p.x, svv += p.y * p.y, svu += p.y * p.x;
    }
    const double den = m * svv - sv * sv;
    if (m < (fixed ? 1 : 3) || (!fixed && den < 1e-9)) break;
    const double bb = fixed ? fixed_b : (m * svu - sv * su) / den, aa = (su - bb * sv) / m;
    if (!(std::abs(bb) <= 0.3) || !accept(aa, bb)) break;
    *b = bb, *a = aa;
  }
  onLine(*a, *b, 0.75, n, span);
  return best;
}

}  // namespace

DetectorConfig DetectorConfig::fromParams(const ParamSet& p) {
  DetectorConfig c;
  c.mode = p.getChoice("vision.mode") == "thesis" ? Mode::Thesis : Mode::Full;
  c.thesis_width = p.getInt("vision.thesis_width");
  c.threshold =
      p.getChoice("vision.threshold") == "global" ? Threshold::Global : Threshold::Adaptive;
  c.tile_size = p.getInt("vision.tile_size");
  c.min_contrast = p.getInt("vision.min_contrast");
  c.black_ratio = p.get("vision.black_ratio");
  c.scan_step = p.getInt("vision.scan_step");
  c.code.ratio = p.get("vision.code_tolerance");
  c.code.v15 = p.get("vision.v15_tolerance");
  c.ssd_max = p.getInt("vision.ssd_max");
  c.ssd_search = p.getInt("vision.ssd_search");
  c.side_step = p.get("vision.side_step");
  c.near_end_black = p.get("vision.near_end_black");
  c.near_ssd_max = p.getInt("vision.near_ssd_max");
  c.aspect_tolerance = p.get("vision.aspect_tolerance");
  c.near_aspect_tolerance = p.get("vision.near_aspect_tolerance");
  c.near_max_distance = p.get("vision.near_max_distance");
  c.far_max_distance = p.get("vision.far_max_distance");
  c.near_code_tolerance = p.get("vision.near_code_tolerance");
  c.stripe_count_tolerance = p.get("vision.stripe_count_tolerance");
  c.min_far_height = p.getInt("vision.min_far_height");
  c.min_near_height = p.getInt("vision.min_near_height");
  c.min_columns = p.getInt("vision.min_columns");
  c.subpixel = p.getBool("vision.subpixel");
  c.second_look = p.getBool("vision.second_look");
  c.depth_model =
      p.getChoice("vision.depth_model") == "thesis" ? DepthModel::Thesis : DepthModel::Cylinder;
  c.target_id = p.getInt("vision.target_id");
  c.camera = CameraModel::fromParams(p);
  c.lens = {p.get("camera.k1"), p.get("camera.k2"), p.get("camera.p1"), p.get("camera.p2"),
            p.get("camera.k3")};
  return c;
}

Detector::Detector(DetectorConfig config) : cfg_(std::move(config)) {}

Detection detect(const cv::Mat& grey8, const DetectorConfig& config) {
  Detector d(config);
  return d.detect(grey8);
}

void toGrey8(const cv::Mat& image, cv::Mat& grey) {
  if (image.channels() == 3)
    cv::cvtColor(image, grey, cv::COLOR_BGR2GRAY);
  else if (image.channels() == 4)
    cv::cvtColor(image, grey, cv::COLOR_BGRA2GRAY);
  else
    grey = image;
  if (grey.depth() != CV_8U) grey.convertTo(grey, CV_8U, grey.depth() == CV_16U ? 1.0 / 257 : 1);
}

CameraModel centredOn(const CameraModel& c, int width, int height) {
  CameraModel m = c;
  m.lx = c.lx * width / c.width;
  m.ly = c.ly * width / c.width;
  m.cx = (width - 1) / 2.0;
  m.cy = (height - 1) / 2.0;
  m.width = width;
  m.height = height;
  return m;
}

PairDepth silhouetteDepth(double uL, double uR, double R, double lx, double cx, DepthModel model) {
  PairDepth d;
  if (!(uR > uL) || !(lx > 0) || !(R > 0)) return d;
  if (model == DepthModel::Thesis) {
    d.left = d.right = lx * 2 * R / (uR - uL);  // (3.2) with the reference x d = lx D
    d.axis = d.left + R;
    return d;
  }
  CameraModel cam;
  cam.lx = cam.ly = lx;
  cam.cx = cx, cam.cy = 0;
  return silhouetteDepth({uL, 0}, {uR, 0}, R, cam, 0, 0);  // on the row through the centre
}

PairDepth silhouetteDepth(cv::Point2d left, cv::Point2d right, double R, const CameraModel& cam,
                          double pitch, double roll) {
  PairDepth d;
  if (!(right.x > left.x) || !(cam.lx > 0) || !(cam.ly > 0) || !(R > 0)) return d;
  // The levelled frame (the can's axis along its y): w = Rx(pitch) Rz(-roll) r, camera x right,
  // y down, z forward.
  const double cp = std::cos(pitch), sp = std::sin(pitch), cr = std::cos(roll), sr = std::sin(roll);
  const double M[3][3] = {{cr, sr, 0}, {-cp * sr, cp * cr, -sp}, {-sp * sr, sp * cr, cp}};
  double w[2][3];
  for (int i = 0; i < 2; ++i) {
    const cv::Point2d& p = i ? right : left;
    const double r[3] = {(p.x - cam.cx) / cam.lx, (p.y - cam.cy) / cam.ly, 1};
    for (int k = 0; k < 3; ++k) w[i][k] = M[k][0] * r[0] + M[k][1] * r[1] + M[k][2] * r[2];
  }
  // Horizontal angles of the two tangent planes, the axis's horizontal distance d, the tangent
  // points' horizontal range; each point on its ray at that range, and its camera z.
  const double thL = std::atan2(w[0][0], w[0][2]), thR = std::atan2(w[1][0], w[1][2]);
  const double half = 0.5 * (thR - thL);
  if (!(half > 0)) return d;
  d.axis = R / std::sin(half);
  const double range = std::sqrt(std::max(0.0, d.axis * d.axis - R * R));
  double z[2];
  for (int i = 0; i < 2; ++i) {
    const double s = range / std::hypot(w[i][0], w[i][2]);
    z[i] = s * (M[0][2] * w[i][0] + M[1][2] * w[i][1] + M[2][2] * w[i][2]);
  }
  d.left = z[0], d.right = z[1];
  return d;
}

bool calibrateFromView(const Features& far, const TargetSpec& spec, double axis_distance,
                       double* lx, double* ly) {
  const double R = spec.radius();
  if (!far.found || !(axis_distance > R * 1.05)) return false;
  const double du = far.br.x - far.tl.x, dv = far.br.y - far.tl.y;
  if (!(du > 0) || !(dv > 0)) return false;
  // Tangent points at distance d from the axis: depth z = (d^2 - R^2)/d, true width between them
  // W = 2 R sqrt(d^2 - R^2) / d, true height H (3.4, 3.5).
  const double d = axis_distance;
  const double z = (d * d - R * R) / d;
  const double W = 2 * R * std::sqrt(d * d - R * R) / d;
  *lx = z * du / W;                     // (3.4)
  *ly = z * dv / spec.patternHeight();  // (3.5)
  return true;
}

cv::Point2d distortPoint(const CameraModel& cam, const Lens& lens, cv::Point2d ideal) {
  const double x = (ideal.x - cam.cx) / cam.lx, y = (ideal.y - cam.cy) / cam.ly;
  const double r2 = x * x + y * y;
  const double radial = 1 + r2 * (lens.k1 + r2 * (lens.k2 + r2 * lens.k3));
  const double xd = x * radial + 2 * lens.p1 * x * y + lens.p2 * (r2 + 2 * x * x);
  const double yd = y * radial + lens.p1 * (r2 + 2 * y * y) + 2 * lens.p2 * x * y;
  return {cam.cx + cam.lx * xd, cam.cy + cam.ly * yd};
}

cv::Point2d undistortPoint(const CameraModel& cam, const Lens& lens, cv::Point2d raw) {
  if (lens.none()) return raw;
  // Fixed-point iteration of the forward model (as cv::undistortPoints, but to convergence).
  const double xd = (raw.x - cam.cx) / cam.lx, yd = (raw.y - cam.cy) / cam.ly;
  double x = xd, y = yd;
  for (int i = 0; i < 50; ++i) {
    const double r2 = x * x + y * y;
    const double radial = 1 + r2 * (lens.k1 + r2 * (lens.k2 + r2 * lens.k3));
    const double dx = 2 * lens.p1 * x * y + lens.p2 * (r2 + 2 * x * x);
    const double dy = lens.p1 * (r2 + 2 * y * y) + 2 * lens.p2 * x * y;
    const double nx = (xd - dx) / radial, ny = (yd - dy) / radial;
    const bool done = std::abs(nx - x) + std::abs(ny - y) < 1e-12;
    x = nx, y = ny;
    if (done) break;
  }
  return {cam.cx + cam.lx * x, cam.cy + cam.ly * y};
}

cv::Point2d Detector::ideal(cv::Point2d raw) const {
  return undistortPoint(cam_, cfg_.lens, raw);
}

cv::Point2d Detector::rawOf(cv::Point2d ideal) const {
  return cfg_.lens.none() ? ideal : distortPoint(cam_, cfg_.lens, ideal);
}

double Detector::threshAt(int x, int y) const {
  if (cfg_.threshold == Threshold::Global) return thr_.at<short>(0, 0);
  const int T = tile_;
  return thr_.at<short>(std::min(y / T, thr_.rows - 1), std::min(x / T, thr_.cols - 1));
}

void Detector::binarise(const cv::Mat& g) {
  const int W = g.cols, H = g.rows;
  if (cfg_.threshold == Threshold::Global) {
    const double t = cv::threshold(g, bin_, 0, 1, cv::THRESH_BINARY | cv::THRESH_OTSU);
    thr_.create(1, 1, CV_16S);
    thr_.at<short>(0, 0) = static_cast<short>(t);
    return;
  }
  // The contrast a tile neighbourhood needs to count as an edge: vision.min_contrast, or 8 x
  // the image's noise when that is more (with 4-6 grey levels of noise, flat black between two
  // stripes spans min_contrast and binarised into speckles). Noise: from the median absolute
  // difference of neighbouring pixels (every 4th row), robust to the edges. The median matters
  // only above min_contrast / 8: first count the differences up to that (16 at a time), and
  // build their histogram only when more than half lie above it.
  const int quiet = std::min(255, cfg_.min_contrast / 8);
  int samples = 0, at_most_quiet = 0;
  for (int y = 0; y < H; y += 4) {
    const unsigned char* p = g.ptr<unsigned char>(y);
    int x = 0;
#if CV_SIMD128
    const cv::v_uint8x16 lim = cv::v_setall_u8(static_cast<unsigned char>(quiet));
    while (x + 17 <= W) {
      cv::v_uint8x16 n = cv::v_setzero_u8();  // per-lane counts, at most 255 rounds
      for (int r = 0; r < 255 && x + 17 <= W; ++r, x += 16)
        n = cv::v_sub_wrap(n, cv::v_absdiff(cv::v_load(p + x + 1), cv::v_load(p + x)) <= lim);
      at_most_quiet += static_cast<int>(cv::v_reduce_sum(n));
    }
#endif
    for (; x + 1 < W; ++x) at_most_quiet += std::abs(p[x + 1] - p[x]) <= quiet;
    samples += W - 1;
  }
  int min_contrast = cfg_.min_contrast;
  noise_contrast_ = 0;
  if (at_most_quiet * 2 < samples) {
    int hist[4][256] = {};  // four, so that runs of equal differences do not wait on each other
    for (int y = 0; y < H; y += 4) {
      const unsigned char* p = g.ptr<unsigned char>(y);
      int x = 0;
      for (; x + 4 < W; x += 4)
        for (int j = 0; j < 4; ++j) ++hist[j][std::abs(p[x + j + 1] - p[x + j])];
      for (; x + 1 < W; ++x) ++hist[0][std::abs(p[x + 1] - p[x])];
    }
    int med = 0;
    for (int acc = 0; med < 255 && (acc += hist[0][med] + hist[1][med] + hist[2][med] +
                                           hist[3][med]) * 2 < samples;)
      ++med;
    noise_contrast_ = 8 * med;
    min_contrast = std::max(cfg_.min_contrast, noise_contrast_);
  }
  const int T = tile_;
  const int tw = (W + T - 1) / T, th = (H + T - 1) / T;
  tmin_.create(th, tw, CV_8UC1);
  tmax_.create(th, tw, CV_8UC1);
  cmin_.resize(W);
  cmax_.resize(W);
  std::vector<unsigned char>& cmin = cmin_;
  std::vector<unsigned char>& cmax = cmax_;
  for (int ty = 0; ty < th; ++ty) {
    std::fill(cmin.begin(), cmin.end(), 255);
    std::fill(cmax.begin(), cmax.end(), 0);
    for (int y = ty * T; y < std::min(H, ty * T + T); ++y) {
      const unsigned char* p = g.ptr<unsigned char>(y);
      int x = 0;
#if CV_SIMD128
      for (; x + 16 <= W; x += 16) {
        const cv::v_uint8x16 v = cv::v_load(p + x);
        cv::v_store(cmin.data() + x, cv::v_min(cv::v_load(cmin.data() + x), v));
        cv::v_store(cmax.data() + x, cv::v_max(cv::v_load(cmax.data() + x), v));
      }
#endif
      for (; x < W; ++x) {
        cmin[x] = std::min(cmin[x], p[x]);
        cmax[x] = std::max(cmax[x], p[x]);
      }
    }
    unsigned char* mn = tmin_.ptr<unsigned char>(ty);
    unsigned char* mx = tmax_.ptr<unsigned char>(ty);
    for (int tx = 0; tx < tw; ++tx) {
      unsigned char a = 255, b = 0;
      for (int x = tx * T; x < std::min(W, tx * T + T); ++x) {
        a = std::min(a, cmin[x]);
        b = std::max(b, cmax[x]);
      }
      mn[tx] = a;
      mx[tx] = b;
    }
  }
  min_contrast_ = min_contrast;
  thresholdTiles(g, false);
}

void Detector::thresholdTiles(const cv::Mat& g, bool columns) {
  const int W = g.cols, H = g.rows, T = tile_;
  const int tw = tmin_.cols, th = tmin_.rows;
  const int min_contrast = min_contrast_;
  bin_.create(H, W, CV_8UC1);
  // Threshold per tile = (min + max) / 2 over the smallest neighbourhood (3x3, 7x7, 15x15
  // tiles) that holds both a real black and a real white (min <= ratio * max, and twice the
  // contrast a tile needs for an edge of its own): shading that varies across a wide white band
  // then does not split it, and the noise of a wide black area (the gap between two stripes up
  // close, where the sRGB curve amplifies the noise of the darks) does not set a threshold
  // inside the black that turns its flat tiles white.
  cv::Mat* mn = lvl_min_;
  cv::Mat* mx = lvl_max_;
  // The second look (columns) starts with the tile's own column, 3 tiles tall: a can lit from
  // one side is lit alike along its axis, so the column's black and white share their light
  // (across the can a lit half, a highlight or a bright background beside the shaded half puts
  // the 3x3 midpoint above the shaded white). There the black at most half the white is the
  // print's evidence and the contrast need be a tile's own only: the shaded half of a can lit
  // from the side (ambient 0.15) is white 45 over black 10.
  const cv::Mat first = columns ? cv::Mat::ones(3, 1, CV_8U) : cv::Mat();
  cv::erode(tmin_, mn[0], first);
  cv::dilate(tmax_, mx[0], first);
  cv::erode(mn[0], mn[1], cv::Mat(), cv::Point(-1, -1), 2);
  cv::dilate(mx[0], mx[1], cv::Mat(), cv::Point(-1, -1), 2);
  cv::erode(mn[1], mn[2], cv::Mat(), cv::Point(-1, -1), 4);
  cv::dilate(mx[1], mx[2], cv::Mat(), cv::Point(-1, -1), 4);
  thr_.create(th, tw, CV_16S);
  int valid = 0;
  const int ratio256 = static_cast<int>(std::lround(cfg_.black_ratio * 256));
  for (int ty = 0; ty < th; ++ty) {
    short* row = thr_.ptr<short>(ty);
    const unsigned char* lo[3] = {mn[0].ptr(ty), mn[1].ptr(ty), mn[2].ptr(ty)};
    const unsigned char* hi[3] = {mx[0].ptr(ty), mx[1].ptr(ty), mx[2].ptr(ty)};
    for (int tx = 0; tx < tw; ++tx) {
      short t = -1;
      for (int lv = 0; lv < 3 && t < 0; ++lv) {
        const int a = lo[lv][tx], b = hi[lv][tx];
        if (b - a >= (columns ? 1 : 2) * min_contrast && a * 256 <= ratio256 * b)
          t = static_cast<short>((a + b) / 2);
      }
      row[tx] = t;
      valid += t >= 0;
    }
  }
  // Flat tiles take their neighbours' threshold (so a wide white band stays white).
  if (valid == 0) {
    double lo, hi;
    cv::minMaxLoc(g, &lo, &hi);
    thr_.setTo(static_cast<short>((lo + hi) / 2));
  } else {
    // Multi-source breadth-first fill: each flat tile takes the nearest set tile's threshold.
    queue_.clear();
    short* t0 = thr_.ptr<short>(0);  // continuous (created above)
    for (int ty = 0; ty < th; ++ty)
      for (int tx = 0; tx < tw; ++tx)
        if (t0[ty * tw + tx] >= 0) queue_.push_back(ty << 16 | tx);
    int flat = th * tw - valid;  // until every flat tile has one
    for (size_t q = 0; flat > 0 && q < queue_.size(); ++q) {
      const int ty = queue_[q] >> 16, tx = queue_[q] & 0xffff;
      const short v = t0[ty * tw + tx];
      auto fill = [&](bool inside, int yy, int xx) {
        if (!inside || t0[yy * tw + xx] >= 0) return;
        t0[yy * tw + xx] = v;
        queue_.push_back(yy << 16 | xx);
        --flat;
      };
      fill(ty > 0, ty - 1, tx);
      fill(ty + 1 < th, ty + 1, tx);
      fill(tx > 0, ty, tx - 1);
      fill(tx + 1 < tw, ty, tx + 1);
    }
  }
  trow_.resize(W);
  std::vector<unsigned char>& trow = trow_;
  for (int ty = 0; ty < th; ++ty) {
    const short* t = thr_.ptr<short>(ty);
    const unsigned char* mn0 = tmin_.ptr<unsigned char>(ty);
    const unsigned char* mx0 = tmax_.ptr<unsigned char>(ty);
    for (int tx = 0; tx < tw; ++tx) {
      unsigned char v = static_cast<unsigned char>(std::clamp<int>(t[tx], 0, 255));
      // A tile without an edge of its own is one colour (no noise speckle where a flat
      // background lies at the neighbourhood's threshold).
      if (mx0[tx] - mn0[tx] < min_contrast) v = (mn0[tx] + mx0[tx]) / 2 > t[tx] ? 0 : 255;
      std::fill(trow.begin() + tx * T, trow.begin() + std::min(W, tx * T + T), v);
    }
    for (int y = ty * T; y < std::min(H, ty * T + T); ++y) {
      const unsigned char* p = g.ptr<unsigned char>(y);
      unsigned char* b = bin_.ptr<unsigned char>(y);
      int x = 0;
#if CV_SIMD128
      const cv::v_uint8x16 one = cv::v_setall_u8(1);
      for (; x + 16 <= W; x += 16)
        cv::v_store(b + x, (cv::v_load(p + x) > cv::v_load(trow.data() + x)) & one);
#endif
      for (; x < W; ++x) b[x] = p[x] > trow[x] ? 1 : 0;
    }
  }
}

void Detector::thresholdColumns(const cv::Mat& g, const std::vector<char>& cols) {
  // Across a can lit from the side the white falls from 230 to 35 within a few tiles, so a
  // tile's one threshold (its max's midpoint) turns the white of its darker columns black;
  // along the can the light does not change, so each pixel's column, 3 px wide, holds its own
  // black and white.
  const int W = g.cols, step = std::max(1, cfg_.scan_step);
  int x0 = W, x1 = -1;
  for (int k = 0; k < static_cast<int>(cols.size()); ++k)
    if (cols[k]) x0 = std::min(x0, k * step), x1 = std::max(x1, std::min(W - 1, k * step + step - 1));
  if (x1 < x0) return;
  x0 = std::max(0, x0 - 1), x1 = std::min(W - 1, x1 + 1);
  // In strips of 64 columns (the windows' buffers stay in the cache).
  for (int s0 = x0; s0 <= x1; s0 += 64) thresholdColumnStrip(g, s0, std::min(x1, s0 + 63));
}

void Detector::thresholdEdges(const cv::Mat& g) {
  // A can in shade under a lid lit from above (or before a brighter wall) has its white darker
  // than what lies around it, so a window's min/max midpoint turns the white next to the
  // brighter part black. Along each column the pattern's black bands are the valleys: a run
  // darker by the contrast than both sides, and a real black against them (vision.black_ratio).
  // Each valley is black out to where the column crosses the middle of its nearest step on
  // each side (the step's top: the highest of the 3 rows from where it leaves the black); the
  // rest is white. Columns are rows of the transposed image.
  cv::transpose(g, edge_t_);
  edge_bin_.create(edge_t_.size(), CV_8U);
  const int n = edge_t_.cols, c = std::max(1, min_contrast_);
  const double ratio = cfg_.black_ratio;
  for (int x = 0; x < edge_t_.rows; ++x) {
    const unsigned char* v = edge_t_.ptr<unsigned char>(x);
    unsigned char* b = edge_bin_.ptr<unsigned char>(x);
    std::memset(b, 1, size_t(n));
    // The valley at row m between the last peak above (up_bound) and the row where the column
    // rose out of it (down_bound). A side that never leaves the black within its bound runs off
    // the image there (no step to take the level from).
    auto mark = [&](int m, int up_bound, int down_bound) {
      const int lo = v[m];
      int top = m, bottom = m, hi = 256;  // the lower step top (256: no step yet)
      int y = m;
      while (y > up_bound && v[y] < lo + c) --y;
      if (v[y] >= lo + c) {
        const int hi_up =
            std::max({v[y], v[std::max(up_bound, y - 1)], v[std::max(up_bound, y - 2)]});
        while (top > up_bound && 2 * v[top - 1] < lo + hi_up) --top;
        hi = hi_up;
      } else {
        top = up_bound;
      }
      y = m;
      while (y < down_bound && v[y] < lo + c) ++y;
      if (v[y] >= lo + c) {
        const int hi_down =
            std::max({v[y], v[std::min(down_bound, y + 1)], v[std::min(down_bound, y + 2)]});
        while (bottom < down_bound && 2 * v[bottom + 1] < lo + hi_down) ++bottom;
        hi = std::min(hi, hi_down);
      } else {
        bottom = down_bound;
      }
      if (hi == 256) return;  // no step on either side
      if (lo <= ratio * hi) std::memset(b + top, 0, size_t(bottom - top + 1));
    };
    // Peaks and valleys of prominence c (hysteresis), alternating.
    enum { Unknown, Valley, Peak } seek = Unknown;
    int ymin = 0, ymax = 0, last_peak = 0;
    for (int y = 1; y < n; ++y) {
      if (seek != Peak && v[y] < v[ymin]) ymin = y;
      if (seek != Valley && v[y] > v[ymax]) ymax = y;
      if (seek != Peak && v[y] >= v[ymin] + c) {
        mark(ymin, last_peak, y);
        seek = Peak;
        ymax = y;
      } else if (seek != Valley && v[y] + c <= v[ymax]) {
        last_peak = ymax;
        seek = Valley;
        ymin = y;
      }
    }
    if (seek == Valley) mark(ymin, last_peak, n - 1);
  }
  cv::transpose(edge_bin_, bin_);
}

void Detector::thresholdColumnStrip(const cv::Mat& g, int x0, int x1) {
  const int W = g.cols;
  // The windows' min and max by doubling (each the extremum of the last one shifted up and
  // down: 1, 3, 7, 13, 25, 49 and 97 rows), 3 px wide, on the columns padded by 48 rows of
  // their edge rows (the tallest window's reach) and a column each side where the image ends.
  const int pad = 48, w = x1 - x0 + 1;
  const int l = std::max(0, x0 - 1), r = std::min(W - 1, x1 + 1);
  cv::copyMakeBorder(g(cv::Rect(l, 0, r - l + 1, g.rows)), col_pad_, pad, pad, l == x0 ? 1 : 0,
                     r == x1 ? 1 : 0, cv::BORDER_REPLICATE);
  const int Hp = col_pad_.rows;
  for (int e = 0; e < 2; ++e) {
    auto pick = [e](const cv::Mat& a, const cv::Mat& b, cv::Mat d) {
      if (e)
        cv::max(a, b, d);
      else
        cv::min(a, b, d);
    };
    auto shift = [&](const cv::Mat& src, cv::Mat& dst, int k) {
      dst.create(Hp, w, CV_8U);
      pick(src.rowRange(0, Hp - 2 * k), src.rowRange(2 * k, Hp), dst.rowRange(k, Hp - k));
    };
    cv::Mat& a = col_work_[0];
    cv::Mat& b = col_work_[1];
    a.create(Hp, w, CV_8U);
    pick(col_pad_.colRange(0, w), col_pad_.colRange(1, w + 1), a);
    pick(a, col_pad_.colRange(2, w + 2), a);
    shift(a, b, 1);
    pick(b.rowRange(1, Hp - 1), a.rowRange(1, Hp - 1), b.rowRange(1, Hp - 1));
    shift(b, a, 2);
    shift(a, b, 3);
    cv::Mat* level = e ? col_max_ : col_min_;
    shift(b, level[0], 6);
    shift(level[0], level[1], 12);
    shift(level[1], level[2], 24);
  }
  const cv::Rect roi(x0, 0, w, g.rows);
  const cv::Mat sub = g(roi);
  const int need = min_contrast_;
  // (Its own column is the least context a threshold has: the black at most half what
  // vision.black_ratio asks of a tile's neighbourhood, against a grey grid or diagram.)
  const int ratio256 = static_cast<int>(std::lround(cfg_.black_ratio * 128));
  for (int y = 0; y < g.rows; ++y) {
    const unsigned char* p = sub.ptr<unsigned char>(y);
    unsigned char* b = bin_.ptr<unsigned char>(y) + x0;
    const int yp = y + pad;
    const unsigned char* lo[3] = {col_min_[0].ptr(yp), col_min_[1].ptr(yp), col_min_[2].ptr(yp)};
    const unsigned char* hi[3] = {col_max_[0].ptr(yp), col_max_[1].ptr(yp), col_max_[2].ptr(yp)};
    for (int x = 0; x < roi.width; ++x)
      for (int lv = 0; lv < 3; ++lv) {
        const int a = lo[lv][x], c = hi[lv][x];
        if (c - a >= need && a * 256 <= ratio256 * c) {
          b[x] = 2 * p[x] > a + c ? 1 : 0;
          break;
        }
      }
  }
}

void Detector::scanColumns(std::vector<ColumnHit>& far_hits, std::vector<ColumnHit>& near_hits,
                           const std::vector<char>* only) {
  const int W = bin_.cols, H = bin_.rows, step = std::max(1, cfg_.scan_step);
  const int ncol = (W + step - 1) / step;
  columns_.resize(ncol);
  std::vector<int>& start = scan_start_;
  start.assign(ncol, 0);
  for (int k = 0; k < ncol; ++k) columns_[k].clear();
  // Vertical transitions, found a machine word at a time (row y vs row y-1). bin_ holds 0/1, so
  // a transition is bit 0 of its byte; a mask per word keeps the scanned columns' bytes only.
  const int words = W / 8;
  scan_mask_.assign(words, 0);
  for (int x = 0; x < words * 8; x += step)
    if (!only || (*only)[x / step]) scan_mask_[x / 8] |= 1ull << (x % 8 * 8);
  const int shift = (step & (step - 1)) == 0 ? __builtin_ctz(step) : -1;  // step = 2^shift
  for (int y = 1; y < H; ++y) {
    const unsigned char* cur = bin_.ptr<unsigned char>(y);
    const unsigned char* prev = bin_.ptr<unsigned char>(y - 1);
    for (int w = 0; w < words; ++w) {
      uint64_t a, b;
      std::memcpy(&a, cur + w * 8, 8);
      std::memcpy(&b, prev + w * 8, 8);
      for (uint64_t d = (a ^ b) & scan_mask_[w]; d; d &= d - 1) {
        const int xx = w * 8 + (__builtin_ctzll(d) >> 3);
        const int k = shift >= 0 ? xx >> shift : xx / step;
        columns_[k].push_back(Run{start[k], y - start[k], prev[xx] != 0});
        start[k] = y;
      }
    }
    for (int x = words * 8; x < W; ++x) {
      if (cur[x] == prev[x] || x % step || (only && !(*only)[x / step])) continue;
      const int k = x / step;
      columns_[k].push_back(Run{start[k], y - start[k], prev[x] != 0});
      start[k] = y;
    }
  }
  for (int k = 0; k < ncol; ++k) {
    const int x = k * step;
    const bool last = bin_.at<unsigned char>(H - 1, x) != 0;
    columns_[k].push_back(Run{start[k], H - start[k], last});
  }
  const TargetFamily& fam = cfg_.family;
  code_expect_.resize(fam.targets.size());
  for (size_t f = 0; f < fam.targets.size(); ++f) {
    const auto& b = fam.targets[f].bands;
    const double t4 = b[0] + b[1] + b[2] + b[3];
    code_expect_[f] = {farRatio(b, true),  farRatio(b, false), (b[0] + b[1]) / t4,
                       (b[1] + b[2]) / t4, (b[2] + b[3]) / t4, (b[3] + b[4]) / t4};
  }
  // Bounds that let a far code fail its V1/V5 and first two ratio tests without a division:
  // outside them by a margin (1e-9, far above the rounding) the tests below refuse it too.
  constexpr double kIn = 1 - 1e-9, kOut = 1 + 1e-9;
  const double v15_lo = (1 - cfg_.code.v15) * kIn, v15_hi = (1 + cfg_.code.v15) * kOut;
  double ratio_lo[2] = {HUGE_VAL, HUGE_VAL}, ratio_hi[2] = {-HUGE_VAL, -HUGE_VAL};
  for (const auto& x : code_expect_)
    for (int q = 0; q < 2; ++q) {
      ratio_lo[q] = std::min(ratio_lo[q], x[q] * (1 - cfg_.code.ratio) * kIn);
      ratio_hi[q] = std::max(ratio_hi[q], x[q] * (1 + cfg_.code.ratio) * kOut);
    }
  for (int k = 0; k < ncol; ++k) {
    const auto& r = columns_[k];
    const int n = static_cast<int>(r.size());
    for (int i = 0; i < n; ++i) {
      if (r[i].white) continue;
      // Near: a black bar (maybe B W B: a stripe) between white runs, or running off the
      // image (up close its curved edge leaves the image in the middle columns).
      for (int span : {1, 3}) {
        if (i + span > n) break;
        const bool top_cut = i == 0, bottom_cut = i + span == n;
        if (top_cut && bottom_cut) break;
        const int top = r[i].start, bottom = r[i + span - 1].end();
        if (bottom - top < cfg_.min_near_height) continue;
        // The white runs around it are at least 2 px unless cut by the image border.
        if ((!top_cut && r[i - 1].length < 2 && r[i - 1].start > 0) ||
            (!bottom_cut && r[i + span].length < 2 && r[i + span].end() < H))
          continue;
        if (span == 3) {
          const double frac = double(r[i + 1].length) / (bottom - top);
          if (frac < 0.2 || frac > 0.9) continue;
        }
        ColumnHit h;
        h.x = k * step;
        h.k = k;
        h.edges[0] = top;
        h.edges[1] = bottom;
        h.cut_top = top_cut;
        h.cut_bottom = bottom_cut;
        near_hits.push_back(h);
      }
      // The bar cut by the image border inside a stripe (its margin there out of view): a
      // black margin, then a stripe running off the bottom (or from the top). Such a column
      // only bridges its neighbours (both ends count as cut).
      const bool stripe_bottom = i >= 1 && i + 2 == n && (r[i - 1].length >= 2 || i == 1);
      const bool stripe_top = i == 1 && i + 1 < n && (r[i + 1].length >= 2 || i + 2 == n);
      if ((stripe_bottom || stripe_top) && r[i].length >= 2) {
        ColumnHit h;
        h.x = k * step;
        h.k = k;
        h.edges[0] = stripe_top ? 0 : r[i].start;
        h.edges[1] = stripe_top ? r[i].end() : H;
        h.cut_top = h.cut_bottom = true;
        if (h.edges[1] - h.edges[0] >= cfg_.min_near_height) near_hits.push_back(h);
      }
      // Far: V1..V5, V3 maybe split by stripes (or their ragged edges) into 3 or 5 runs.
      // Up close the pattern's curved top (bottom) edge may leave the image in the middle
      // columns: V1 (V5) then touches the image border and is read as V5 (V1), since V1 = V5.
      for (int span : {5, 7, 9}) {
        if (i + span > n) break;
        const bool top_cut = i == 0, bottom_cut = i + span == n;
        if (top_cut && bottom_cut) break;
        std::array<double, 5> v;
        int e[6];
        e[0] = r[i].start;
        e[1] = r[i + 1].start;
        e[2] = r[i + 2].start;
        e[3] = r[i + span - 2].start;
        e[4] = r[i + span - 1].start;
        e[5] = r[i + span - 1].end();
        if (span > 5) {
          int white = 0;
          for (int j = i + 3; j < i + span - 3; j += 2) white += r[j].length;
          if (white > 0.9 * (e[3] - e[2])) continue;
        }
        if (top_cut) {
          if (e[1] - e[0] > (1 + cfg_.code.v15) * (e[5] - e[4])) continue;
          e[0] = e[1] - (e[5] - e[4]);
        } else if (bottom_cut) {
          if (e[5] - e[4] > (1 + cfg_.code.v15) * (e[1] - e[0])) continue;
          e[5] = e[4] + (e[1] - e[0]);
        }
        if (e[5] - e[0] < cfg_.min_far_height) continue;
        for (int j = 0; j < 5; ++j) v[j] = e[j + 1] - e[j];
        // Both ratios (read down and read up) must fit the same ID: each alone may fit two.
        int a = -1;
        double err = cfg_.code.ratio;
        if (v[0] < v[4] * v15_lo || v[0] > v[4] * v15_hi) continue;
        if (std::abs(v[0] / v[4] - 1.0) > cfg_.code.v15) continue;
        const double t4 = v[0] + v[1] + v[2] + v[3];
        const double num[6] = {v[0] + v[1], v[4] + v[3], v[0] + v[1],
                               v[1] + v[2], v[2] + v[3], v[3] + v[4]};
        const double den[6] = {v[2] + v[3], v[2] + v[1], t4, t4, t4, t4};
        if (num[0] < den[0] * ratio_lo[0] || num[0] > den[0] * ratio_hi[0] ||
            num[1] < den[1] * ratio_lo[1] || num[1] > den[1] * ratio_hi[1])
          continue;
        double m[6];  // the code's ratios, each divided out when first needed
        unsigned have = 0;
        for (int f = 0; f < static_cast<int>(fam.targets.size()); ++f) {
          double worst = 0;
          for (int q = 0; q < 6 && worst <= err; ++q) {
            if (!(have >> q & 1)) m[q] = num[q] / den[q], have |= 1u << q;
            worst = std::max(worst, std::abs(m[q] / code_expect_[f][q] - 1.0));
          }
          if (worst <= err) err = worst, a = f;
        }
        if (a < 0) continue;
        ColumnHit h;
        h.x = k * step;
        h.k = k;
        std::copy(e, e + 6, h.edges);
        h.family_index = a;
        h.error = err;
        h.cut_top = top_cut;
        h.cut_bottom = bottom_cut;
        h.solid_mid = span == 5;
        far_hits.push_back(h);
      }
    }
  }
}

namespace {

// Clusters of hits in neighbouring columns with matching edges (one per target candidate).
struct Cluster {
  int last = -1;  // index of the rightmost hit so far
  // The leftmost hit with a seen top (its top-left corner is searched) and the rightmost with a
  // seen bottom (for the bottom-right corner); -1: none.
  int left = -1, right = -1;
  int count = 0;
  int last_k = 0;
  std::vector<int> members;  // indices of its hits, left to right
};

constexpr int kMaxGap = 4;  // scanned columns a cluster may skip (stripe edges, noise)

// Hits in column order (as scanColumns gives them). A hit joins the first-made cluster whose last
// hit lies in one of the kMaxGap columns before its own and continues its every edge (within an
// eighth of its height), else it starts one. The clusters within reach are listed once per
// column with their last hit's top and bottom edge; a hit compares those four at a time and
// checks the rest only where they match.
template <typename Edges>
std::vector<Cluster> clusterHits(const std::vector<Edges>& hits, int top_i, int bot_i) {
  std::vector<Cluster> clusters;
  const int n = static_cast<int>(hits.size());
  clusters.reserve(n);  // at most one per hit, never moved
  constexpr int kTaken = std::numeric_limits<int>::min();  // took a hit of this column already
  std::vector<int> of(n);          // each hit's cluster
  std::vector<int> active;         // the clusters within reach, in the order made
  std::vector<int> atop, abot;     // their last hit's top and bottom edge, or kTaken
  for (int b = 0, e = 0; b < n; b = e) {
    const int k = hits[b].k;
    while (e < n && hits[e].k == k) ++e;
    size_t kept = 0;
    for (int c : active)
      if (clusters[c].last_k >= k - kMaxGap) active[kept++] = c;
    active.resize(kept);
    atop.resize(kept);
    abot.resize(kept);
    for (size_t j = 0; j < kept; ++j) {
      atop[j] = hits[clusters[active[j]].last].edges[top_i];
      abot[j] = hits[clusters[active[j]].last].edges[bot_i];
    }
    for (int h = b; h < e; ++h) {
      const auto& hit = hits[h];
      const int top = hit.edges[top_i], bot = hit.edges[bot_i];
      const int tol = std::max(2, (bot - top) / 8);
      auto joins = [&](int j) {  // hit h continues active cluster j
        const auto& last = hits[clusters[active[j]].last];
        if (last.family_index != hit.family_index) return false;
        bool same = true;  // every band edge continues from the neighbouring column
        for (int i = top_i; i <= bot_i; ++i) same &= std::abs(last.edges[i] - hit.edges[i]) <= tol;
        return same;
      };
      const int na = static_cast<int>(active.size());
      int found = -1, j = 0;
#if CV_SIMD128
      const cv::v_int32x4 t0 = cv::v_setall_s32(top - tol), t1 = cv::v_setall_s32(top + tol);
      const cv::v_int32x4 b0 = cv::v_setall_s32(bot - tol), b1 = cv::v_setall_s32(bot + tol);
      for (; found < 0 && j + 4 <= na; j += 4) {
        const cv::v_int32x4 vt = cv::v_load(atop.data() + j), vb = cv::v_load(abot.data() + j);
        for (int m = cv::v_signmask((vt >= t0) & (vt <= t1) & (vb >= b0) & (vb <= b1));
             m && found < 0; m &= m - 1)
          if (joins(j + __builtin_ctz(m))) found = j + __builtin_ctz(m);
      }
#endif
      for (; found < 0 && j < na; ++j)
        if (atop[j] >= top - tol && atop[j] <= top + tol && std::abs(abot[j] - bot) <= tol &&
            joins(j))
          found = j;
      int joined;
      if (found < 0) {
        clusters.push_back(Cluster{h, -1, -1, 0, hit.k, {}});
        joined = static_cast<int>(clusters.size()) - 1;
        active.push_back(joined);
        atop.push_back(kTaken);
        abot.push_back(kTaken);
      } else {
        joined = active[found];
        atop[found] = kTaken;
      }
      Cluster& c = clusters[joined];
      if (!hit.cut_top && c.left < 0) c.left = h;
      if (!hit.cut_bottom) c.right = h;
      c.last = h;
      c.last_k = hit.k;
      c.count++;
      of[h] = joined;
    }
  }
  for (Cluster& c : clusters) c.members.reserve(c.count);
  for (int h = 0; h < n; ++h) clusters[of[h]].members.push_back(h);
  // A cluster's end column must continue the edges of the two columns next to it (within a
  // twentieth of the height): next to the limb a column can run into a stripe's end or the
  // background and read an edge 15-20 px off, which would seed its corner there. Up to three
  // such columns are passed over at each end.
  auto continues = [&](int a, int b, int c) {  // hit a against the line through hits b and c
    const auto &A = hits[a], &B = hits[b], &C = hits[c];
    if (B.x == C.x || B.cut_top || B.cut_bottom || C.cut_top || C.cut_bottom) return true;
    const double tol = std::max(2.0, (B.edges[bot_i] - B.edges[top_i]) / 20.0);
    for (int e = top_i; e <= bot_i; ++e) {
      const double pred = B.edges[e] + double(B.edges[e] - C.edges[e]) * (A.x - B.x) / (B.x - C.x);
      if (std::abs(A.edges[e] - pred) > tol) return false;
    }
    return true;
  };
  for (Cluster& c : clusters) {
    const auto& m = c.members;
    const int n = static_cast<int>(m.size());
    for (int i = 0; i < std::min(3, n - 2); ++i)
      if (m[i] == c.left && !continues(m[i], m[i + 1], m[i + 2])) {
        for (int j = i + 1; j < n; ++j)
          if (!hits[m[j]].cut_top) {
            c.left = m[j];
            break;
          }
      }
    for (int i = n - 1; i >= std::max(2, n - 3); --i)
      if (m[i] == c.right && !continues(m[i], m[i - 1], m[i - 2])) {
        for (int j = i - 1; j >= 0; --j)
          if (!hits[m[j]].cut_bottom) {
            c.right = m[j];
            break;
          }
      }
  }
  return clusters;
}

}  // namespace

namespace {

// A row per column x0 .. x0 + w - 1 of a candidate: value(hit) at its member hits' columns (those
// `use` takes), linear between them (rounded), held before the first and after the last;
// `fallback` everywhere when no member is taken.
template <class Hit, class Value, class Use>
void columnProfile(const std::vector<Hit>& hits, const std::vector<int>& members, int x0,
                   int w, int fallback, Value value, Use use, std::vector<int>& out) {
  out.assign(w, fallback);
  int prev = -1;
  for (int q : members) {
    const Hit& c = hits[q];
    const int i = c.x - x0;
    if (i < 0 || i >= w || !use(c)) continue;
    out[i] = value(c);
    if (prev < 0)
      std::fill(out.begin(), out.begin() + i, out[i]);
    else
      for (int j = prev + 1; j < i; ++j)
        out[j] = static_cast<int>(
            std::lround(out[prev] + double(j - prev) / (i - prev) * (out[i] - out[prev])));
    prev = i;
  }
  if (prev >= 0) std::fill(out.begin() + prev, out.end(), out[prev]);
}

// The column where the line through p and q crosses row y (their mean column when they share a
// row).
double xAtRow(cv::Point2d p, cv::Point2d q, double y) {
  return std::abs(q.y - p.y) < 1 ? 0.5 * (p.x + q.x) : p.x + (q.x - p.x) * (y - p.y) / (q.y - p.y);
}

// Sub-pixel step-edge position along samples g[0..3] (stride apart) that run from a pixel fully
// at level `from` to one fully at level `to`: the box-filtered step puts the edge where the
// summed coverage says (exact for an area-sampled edge, and the noise of four pixels averages).
// Returns the offset of the edge from sample 0's centre, in samples.
double edgeOffset(const unsigned char* g, int stride, double from, double to) {
  double cover = 0;
  for (int i = 0; i < 4; ++i) cover += (g[i * stride] - to) / (from - to);
  return std::clamp(cover, 0.0, 4.0) - 0.5;
}

// Least squares v = c0 + c1 f1 + c2 f2 (c2 = 0 when `three` is false); false if degenerate.
bool fitCurve(const std::vector<std::array<double, 3>>& pts, bool three, double c[3]) {
  double A[3][3] = {}, r[3] = {};
  const int m = three ? 3 : 2;
  for (const auto& p : pts) {
    const double f[3] = {1, p[0], p[1]};
    for (int i = 0; i < m; ++i) {
      r[i] += f[i] * p[2];
      for (int j = 0; j < m; ++j) A[i][j] += f[i] * f[j];
    }
  }
  // Gaussian elimination with partial pivoting (m <= 3).
  for (int col = 0; col < m; ++col) {
    int piv = col;
    for (int i = col + 1; i < m; ++i)
      if (std::abs(A[i][col]) > std::abs(A[piv][col])) piv = i;
    if (std::abs(A[piv][col]) < 1e-9) return false;
    std::swap(A[piv], A[col]);
    std::swap(r[piv], r[col]);
    for (int i = col + 1; i < m; ++i) {
      const double q = A[i][col] / A[col][col];
      for (int j = col; j < m; ++j) A[i][j] -= q * A[col][j];
      r[i] -= q * r[col];
    }
  }
  for (int i = m - 1; i >= 0; --i) {
    double v = r[i];
    for (int j = i + 1; j < m; ++j) v -= A[i][j] * c[j];
    c[i] = v / A[i][i];
  }
  if (!three) c[2] = 0;
  return true;
}

}  // namespace

void Detector::setFound(const Box& box, Features& f) const {
  f.found = true;
  f.tl = box.tl, f.br = box.br, f.tr = box.tr, f.bl = box.bl;
  f.raw_tl = rawOf(box.tl), f.raw_br = rawOf(box.br), f.raw_tr = rawOf(box.tr);
  f.raw_bl = rawOf(box.bl);
  f.has_tr = box.has_tr, f.has_bl = box.has_bl;
}

// Sub-pixel corners: silhouette lines fitted to the grey-level step edges of the band rows, and
// the band's top (bottom) edge measured in columns (its step between the local black and white
// levels of the same column) and extrapolated to the silhouette along the ellipse the circle
// projects to; each corner is the intersection of the two.
int Detector::refineBox(Box& box) const {
  const cv::Mat& g = grey_;
  const int W = g.cols, H = g.rows;
  // How far out from the box's side the silhouette is looked for: up close the columns next to
  // the limb may not read (foreshortened stripes, a shaded limb), leaving the outermost hit
  // column a few scan steps inside (one step and 4 px missed it by up to 25 px in the demo).
  const int reach = 3 * cfg_.scan_step + 6;
  // When walking (below) the silhouette is looked for farther out: a quarter of the width, or
  // what the box lacks of the width its height gives.
  const int far_reach = std::max({reach, static_cast<int>(0.25 * (box.uR - box.uL)),
                                  static_cast<int>(box.width - (box.uR - box.uL)) + reach});
  const int stride = static_cast<int>(g.step[0]);
  // Silhouette points: in a white band's row the strongest step going outwards from inside
  // (u0) within the reach (when `walk`, the first step of the contrast within far_reach), in a
  // black band's row where it first leaves its black (within the reach, or far_reach when
  // `walk`), placed by edgeOffset between the band's level inside and the background's level
  // outside. Points of black bands weigh more (a white band's shading falls off toward the
  // limb). The line's slope is held within b_tol of b_ref (b_tol infinite: free; 0: the slope
  // is b_ref); returns the line's score (0: none found) and the rows its points span.
  auto silhouette = [&](const std::vector<int>& rows, double u0, double v_corner, int dir,
                        double b_ref, double b_tol, bool walk, double* a, double* b,
                        double* span) {
    std::vector<cv::Point2d> dark, light;
    for (int y : rows) {
      if (y < 0 || y >= H) continue;
      const unsigned char* p = g.ptr<unsigned char>(y);
      const int x0 = static_cast<int>(std::lround(u0)) - 2 * dir;
      if (x0 - dir < 0 || x0 - dir >= W) continue;
      auto inside = [&](int x) { return x - 3 * dir >= 0 && x - 3 * dir < W && x + 4 * dir >= 0 &&
                                        x + 4 * dir < W; };
      // The strongest step among the columns x0 + dir * [from, to).
      auto strongest = [&](int from, int to) {
        int best = -1, bestd = 0;
        for (int s = from; s < to; ++s) {
          const int x = x0 + dir * s;
          if (!inside(x)) break;
          const int d = std::abs(p[x + dir] - p[x]);
          if (d > bestd) bestd = d, best = x;
        }
        return best;
      };
      int best = -1;
      if (bin_.at<unsigned char>(y, x0) == 0 && bin_.at<unsigned char>(y, x0 - dir) == 0) {
        // A black band keeps its printed black to the limb, whatever the shading or a bright
        // background does to the threshold next to it: the silhouette is where the row first
        // leaves that black (not a stronger step beyond: a background edge). Followed out to
        // far_reach when the code's columns stopped well inside the limb.
        const double level = 0.5 * (p[x0] + p[x0 - dir]);
        const int to = walk ? far_reach : reach + 2;
        for (int s = 0; s < to && inside(x0 + dir * s); ++s) {
          const int x = x0 + dir * s;
          if (std::abs(0.5 * (p[x] + p[x + dir]) - level) > contrast_) {
            best = strongest(std::max(0, s - 2), s + 2);
            break;
          }
        }
      } else if (walk) {
        // A white band's paper shades off gradually toward the limb; the limb is a step: the
        // first 2-px step of the contrast, out to far_reach.
        for (int s = 0; s < far_reach && inside(x0 + dir * (s + 2)); ++s) {
          const int x = x0 + dir * s;
          if (std::abs(p[x + 2 * dir] - p[x]) >= contrast_) {
            best = strongest(s, s + 2);
            break;
          }
        }
      } else {
        best = strongest(0, reach + 2);
      }
      if (best < 0) continue;
      const double in = 0.5 * (p[best - 2 * dir] + p[best - 3 * dir]);
      const double outl = 0.5 * (p[best + 3 * dir] + p[best + 4 * dir]);
      if (std::abs(in - outl) < contrast_) continue;
      const double off = edgeOffset(p + best - dir, dir, in, outl);
      const cv::Point2d q = ideal({best - dir + dir * off, double(y)});
      (in < outl ? dark : light).push_back(q);
    }
    // Where the side can be: at the template corner's row (v_corner) within the reach past
    // the outermost column that read every band (u0), and nowhere inside that column (less
    // the limb's mixed pixels); slanted, it lies farther out at the other end.
    const cv::Point2d c = ideal({u0, v_corner});
    const double v0 = ideal({u0, box.topL}).y, v1 = ideal({u0, box.botR}).y;
    auto accept = [&](double aa, double bb) {
      const double out = dir * (aa + bb * c.y - c.x);
      return out >= -3 && out <= far_reach + 2 && dir * (aa + bb * v0 - c.x) >= -3 &&
             dir * (aa + bb * v1 - c.x) >= -3 && !(std::abs(bb - b_ref) > b_tol);
    };
    const int n_dark = static_cast<int>(dark.size());
    dark.insert(dark.end(), light.begin(), light.end());
    return fitLine(dark, n_dark, b_tol == 0 ? b_ref : std::nan(""), accept, a, b, span);
  };
  // The silhouette lines u = a + b v, in the ideal (undistorted) image, where the can's sides
  // are straight; the measurements are taken in the raw image.
  const double mid_v = 0.5 * (box.topL + box.botR);
  const double uL0 = ideal({box.uL, mid_v}).x, uR0 = ideal({box.uR, mid_v}).x;
  double aL = uL0, bL = 0, aR = uR0, bR = 0;
  const double free = std::numeric_limits<double>::infinity();
  // The print is on the can: just inside a silhouette the white bands' rows are lighter than
  // the black bands' by much of the contrast they show at the code's columns (u0), at most 0.6
  // of them black (shading scales both alike), and the white rows run to it without a step
  // (a shaded white fades; crossing the limb into the background is a step): off the can, a
  // background edge, nothing sets those rows apart so, or the white rows step down on the way.
  auto printInside = [&](const std::vector<int>& rows, double u0, int dir, double a, double b) {
    double sum[2][2] = {}, cnt[2][2] = {};  // [at u0 | inside the line][black | white row]
    std::vector<int> steps;                 // the largest 2-px step of each white row
    for (int y : rows) {
      if (y < 0 || y >= H) continue;
      const int x0 = static_cast<int>(std::lround(u0)) - 2 * dir;
      const int x1 = static_cast<int>(std::lround(rawOf({a + b * y, double(y)}).x)) - 3 * dir;
      if (x0 < 0 || x0 >= W || x1 - dir < 0 || x1 - dir >= W || x1 < 0 || x1 >= W) continue;
      const int white = bin_.at<unsigned char>(y, x0);
      const unsigned char* p = g.ptr<unsigned char>(y);
      sum[0][white] += p[x0], cnt[0][white] += 1;
      sum[1][white] += 0.5 * (p[x1] + p[x1 - dir]), cnt[1][white] += 1;
      if (!white) continue;
      int step = 0;
      for (int x = std::min(x0, x1); x + 2 <= std::max(x0, x1); ++x)
        step = std::max(step, std::abs(p[x + 2] - p[x]));
      steps.push_back(step);
    }
    for (const auto& c : cnt)
      if (c[0] == 0 || c[1] == 0) return false;
    const double at_u0 = sum[0][1] / cnt[0][1] - sum[0][0] / cnt[0][0];
    const double black_in = sum[1][0] / cnt[1][0], white_in = sum[1][1] / cnt[1][1];
    std::nth_element(steps.begin(), steps.begin() + steps.size() / 2, steps.end());
    return white_in - black_in >= std::max(0.5 * contrast_, 0.2 * at_u0) &&
           black_in <= 0.6 * white_in && steps[steps.size() / 2] <= 0.5 * at_u0;
  };
  // Each side: the line of the steps within the reach of the code's columns, or, when the
  // bands followed out farther (the code's columns stopped well inside the limb: shading, or a
  // bright background raising the threshold) give a line farther out with the print inside it
  // and more points on it, that one. (A shaded white band's strongest step within the reach
  // can be its own fall-off, 10-20 px inside the limb.)
  auto side = [&](const std::vector<int>& rows, double u0, double v_corner, int dir, double* a,
                  double* b, double* span) {
    const int n = silhouette(rows, u0, v_corner, dir, 0, free, false, a, b, span);
    double a2 = *a, b2 = *b, span2 = 0;
    const int n2 = silhouette(rows, u0, v_corner, dir, 0, free, true, &a2, &b2, &span2);
    const double mid = 0.5 * (box.topL + box.botR);
    const bool farther = n == 0 || dir * ((a2 + b2 * mid) - (*a + *b * mid)) > 1.0;
    if (n2 > n && farther && printInside(rows, u0, dir, a2, b2)) {
      *a = a2, *b = b2, *span = span2;
      return n2;
    }
    return n;
  };
  double spanL = 0, spanR = 0, ignored = 0;
  int nL = side(box.rowsL, box.uL, box.topL, -1, &aL, &bL, &spanL);
  int nR = side(box.rowsR, box.uR, box.botR, +1, &aR, &bR, &spanR);
  // The two sides are two vertical lines of the world close together: their slopes differ by
  // at most their distance / focal length x tan(pitch) (15 deg) and a little noise. When they
  // differ by more, one of them ran along a background edge: each is refitted with the other's
  // slope, and the pair that more points lie on is kept.
  const double b_tol = 0.02 + 0.3 * (uR0 - uL0) / cam_.lx;
  if (nL > 0 && nR > 0 && std::abs(bL - bR) > b_tol) {
    double aL2 = aL, bL2 = bL, aR2 = aR, bR2 = bR;
    const int nL2 =
        silhouette(box.rowsL, box.uL, box.topL, -1, bR, b_tol, false, &aL2, &bL2, &ignored);
    const int nR2 =
        silhouette(box.rowsR, box.uR, box.botR, +1, bL, b_tol, false, &aR2, &bR2, &ignored);
    if (nL2 + nR >= nL + nR2 && nL2 > 0)
      aL = aL2, bL = bL2, nL = nL2;
    else if (nR2 > 0)
      aR = aR2, bR = bR2, nR = nR2;
  }
  // A side seen over a short stretch of rows only (the background next to the rest is as dark
  // or as light as the bands) has no slope of its own to trust: it takes the other side's.
  // (Only where perspective keeps the two slopes within 0.03 of each other: a wide box seen
  // pitched has sides that converge.)
  const double need = 0.5 * (box.botR - box.topL);
  if (nL > 0 && nR > 0 && (spanL < need) != (spanR < need) && b_tol - 0.02 <= 0.03) {
    if (spanL < need)
      silhouette(box.rowsL, box.uL, box.topL, -1, bR, 0, false, &aL, &bL, &ignored);
    else
      silhouette(box.rowsR, box.uR, box.botR, +1, bL, 0, false, &aR, &bR, &ignored);
  }
  box.sides = int(nL > 0) | int(nR > 0) << 1;
  if (nL == 0) aL = uL0, bL = 0;
  if (nR == 0) aR = uR0, bR = 0;
  // Horizontal edge near a side: tracked in every column from the seed (x0, v0) -- a point on
  // it -- inwards to 0.6 of the half width and outwards to the silhouette, predicting each
  // column's row from the last two (the edge steepens toward the silhouette, where the ellipse
  // touches it); in each column the edge lies between the black level (black_off rows from it)
  // and the white level (white_off rows). The tracking runs in the raw image; the points are
  // appended to `pts` in the ideal one. Returns how many it found.
  auto track = [&](int x0, double v0, bool top, int side, int black_off, int white_off,
                   std::vector<cv::Point2d>& pts) {
    const double vi = ideal({double(x0), v0}).y;  // the seed's row in the ideal image
    const double uSi = side < 0 ? aL + bL * vi : aR + bR * vi;
    const double halfi = 0.5 * ((aR + bR * vi) - (aL + bL * vi));
    const double uS = rawOf({uSi, vi}).x;
    const double half = 0.5 * (rawOf({aR + bR * vi, vi}).x - rawOf({aL + bL * vi, vi}).x);
    if (!(half > 2) || !(halfi > 2)) return 0;
    // The sub-pixel edge row in column x near the prediction vp (NaN if none).
    auto measure = [&](int x, double vp, double reach_px) {
      int best = -1;
      double bestd = reach_px + 0.5;
      for (int y = static_cast<int>(std::floor(vp - reach_px));
           y <= static_cast<int>(vp + reach_px) + 1; ++y) {
        if (y < 1 || y >= H) continue;
        const unsigned char a = bin_.at<unsigned char>(y - 1, x), b = bin_.at<unsigned char>(y, x);
        if (top ? (a == 1 && b == 0) : (a == 0 && b == 1)) {
          const double d = std::abs(y - 0.5 - vp);
          if (d < bestd) bestd = d, best = y;
        }
      }
      if (best < 0) return std::nan("");
      const int yb = best + black_off, yw = best + white_off;
      if (best - 2 < 0 || best + 2 >= H || yb < 0 || yb >= H || yw < 0 || yw >= H)
        return std::nan("");
      const double black = g.at<unsigned char>(yb, x), white = g.at<unsigned char>(yw, x);
      if (white - black < contrast_) return std::nan("");
      const unsigned char* col = g.ptr<unsigned char>(best - 2) + x;
      return best - 2 +
             (top ? edgeOffset(col, stride, white, black) : edgeOffset(col, stride, black, white));
    };
    int found = 0;
    for (int dir : {-side, side}) {  // inwards, then outwards
      double v = v0, slope = 0;
      int misses = 0;
      for (int x = x0 + (dir == side ? dir : 0);; x += dir) {
        const double delta = (x - uS) * -side;
        if ((dir == side ? delta < 1.0 : delta > 0.6 * half) || x < 0 || x >= W) break;
        // Each miss widens the next column's search by 3 rows (near the limb the edge steepens
        // faster than the prediction, and the shading can hide it for a few columns).
        const double ve = measure(x, v + slope, 3 + std::abs(slope) + 3 * misses);
        if (std::isnan(ve)) {
          if (++misses > 5) break;
          v += slope;
          continue;
        }
        misses = 0;
        if (x != x0) slope = std::clamp(ve - v, -20.0, 20.0);
        v = ve;
        if (delta >= 1.0) pts.push_back(ideal({double(x), ve})), ++found;
      }
    }
    return found;
  };
  // One edge (the pattern's top or bottom, the bar's top or bottom) is the image of one circle,
  // an ellipse that touches both silhouette lines: with t = dL / (dL + dR), dL and dR a point's
  // horizontal distances to the left and right line in its row (t is the exact projective
  // coordinate across the two lines, which meet at the vertical's vanishing point),
  // v = v_L + s sqrt(t (1 - t)) + k t, the corners' rows v_L (t = 0) and v_L + k (t = 1).
  // Fitted to pts[lo, hi) (s and k from 8 points on, or when `three`); returns the RMS
  // residual (NaN: no fit) and the two ends' rows.
  auto fitEdge = [&](const std::vector<cv::Point2d>& pts, size_t lo, size_t hi, bool three,
                     double* vl, double* vr) {
    std::vector<std::array<double, 3>> f;
    for (size_t i = lo; i < hi; ++i) {
      const cv::Point2d& p = pts[i];
      const double dl = p.x - (aL + bL * p.y), dr = (aR + bR * p.y) - p.x;
      if (!(dl > 0) || !(dr > 0)) continue;
      const double t = dl / (dl + dr);
      f.push_back({std::sqrt(t * (1 - t)), t, p.y});
    }
    double c[3];
    if (f.size() < 3 || !fitCurve(f, three || f.size() >= 8, c)) return std::nan("");
    // Once more without the points 2 px off that curve (a column whose edge search caught a
    // stripe's end or a background edge; the edge's own noise is a few tenths), if 8 remain.
    auto off = [&](const std::array<double, 3>& q) {
      return std::abs(q[2] - (c[0] + c[1] * q[0] + c[2] * q[1]));
    };
    std::vector<std::array<double, 3>> kept;
    for (const auto& q : f)
      if (off(q) <= 2.0) kept.push_back(q);
    double c2[3];
    if (kept.size() >= 8 && kept.size() < f.size() && fitCurve(kept, true, c2)) {
      f.swap(kept);
      std::copy(c2, c2 + 3, c);
    }
    double ss = 0;
    for (const auto& q : f) ss += off(q) * off(q);
    *vl = c[0], *vr = c[0] + c[2];
    return std::sqrt(ss / f.size());
  };
  // Each edge from both sides' points in one fit, where they lie on one curve: the whole width
  // fixes the curve's shape, where one side's points (t up to 0.3) left it to an extrapolation
  // that missed by pixels at 1-2 m. Where they do not (the joint fit's residual well above each
  // side's own: two edges that are no circle's image, as on a checkerboard), each side's own.
  // own_l, own_r: each side's own fit (the shape check's evidence: independent of each other).
  auto fitBoth = [&](const std::vector<cv::Point2d>& pts, size_t n_left, bool& ok_l, bool& ok_r,
                     double* vl, double* vr, double* own_l, double* own_r) {
    double l = *vl, r = *vr, l2 = *vl, r2 = *vr;
    const double rms_l = ok_l ? fitEdge(pts, 0, n_left, false, &l, &r2) : 0;
    const double rms_r = ok_r ? fitEdge(pts, n_left, pts.size(), false, &l2, &r) : 0;
    ok_l = ok_l && !std::isnan(rms_l), ok_r = ok_r && !std::isnan(rms_r);
    if (ok_l) *vl = *own_l = l;
    if (ok_r) *vr = *own_r = r;
    if (ok_l && ok_r) {
      double jl = 0, jr = 0;
      const double rms = fitEdge(pts, 0, pts.size(), true, &jl, &jr);
      if (rms <= 2 * std::max(rms_l, rms_r) + 0.1) *vl = jl, *vr = jr;
    }
  };
  double vtl = box.topL, vtr = box.topR, vbl = box.botL, vbr = box.botR;
  std::vector<cv::Point2d> top_pts, bot_pts;
  // (TL and BR start at the template's corner; up close that can lie off the edge, past the
  // limb or on the curve 15-20 px away: then at the outermost hit column's own row.)
  bool ok_tl = track(box.xTL, box.topL, true, -1, box.top_black, box.top_white, top_pts) >= 3;
  if (!ok_tl && box.hxTL >= 0) {
    top_pts.clear();
    ok_tl = track(box.hxTL, box.htopL, true, -1, box.top_black, box.top_white, top_pts) >= 3;
  }
  // (Last, from the middle out to the silhouette: near the limb the edge can be lost in a
  // background as dark as the bar, where neither start lies on it.)
  if (!ok_tl && box.hxMid >= 0) {
    top_pts.clear();
    ok_tl = track(box.hxMid, box.htopMid, true, -1, box.top_black, box.top_white, top_pts) >= 3;
  }
  if (!ok_tl) top_pts.clear();
  const size_t n_tl = top_pts.size();
  bool ok_tr = track(box.xTR, box.topR, true, +1, box.top_black, box.top_white, top_pts) >= 3;
  if (!ok_tr) top_pts.resize(n_tl);
  bool ok_bl = track(box.xBL, box.botL, false, -1, box.bot_black, box.bot_white, bot_pts) >= 3;
  if (!ok_bl) bot_pts.clear();
  const size_t n_bl = bot_pts.size();
  bool ok_br = track(box.xBR, box.botR, false, +1, box.bot_black, box.bot_white, bot_pts) >= 3;
  if (!ok_br && box.hxBR >= 0) {
    bot_pts.resize(n_bl);
    ok_br = track(box.hxBR, box.hbotR, false, +1, box.bot_black, box.bot_white, bot_pts) >= 3;
  }
  if (!ok_br && box.hxMid >= 0) {
    bot_pts.resize(n_bl);
    ok_br = track(box.hxMid, box.hbotMid, false, +1, box.bot_black, box.bot_white, bot_pts) >= 3;
  }
  if (!ok_br) bot_pts.resize(n_bl);
  double own[4] = {vtl, vtr, vbl, vbr};
  fitBoth(top_pts, n_tl, ok_tl, ok_tr, &vtl, &vtr, &own[0], &own[1]);
  fitBoth(bot_pts, n_bl, ok_bl, ok_br, &vbl, &vbr, &own[2], &own[3]);
  box.own = {cv::Point2d{aL + bL * own[0], own[0]}, {aR + bR * own[1], own[1]},
             {aL + bL * own[2], own[2]}, {aR + bR * own[3], own[3]}};
  box.tl = {aL + bL * vtl, vtl};
  box.tr = {aR + bR * vtr, vtr};
  box.bl = {aL + bL * vbl, vbl};
  box.br = {aR + bR * vbr, vbr};
  box.has_tr = ok_tr;
  box.has_bl = ok_bl;
  return int(ok_tl) | int(ok_br) << 1;
}

double Detector::aspectError(double w, double h, double aspect) const {
  // Width / height of a box on the cylinder against the target's: the silhouettes are tangent
  // points nearer than the axis, so the image width shrinks by sqrt(1 - rho^2/(1+rho^2)).
  const double rho = std::clamp(w / (2 * cam_.lx), 0.0, 0.9);  // ~ R / d for the factor
  const double expected = aspect * cam_.lx / cam_.ly * std::sqrt(1 - rho * rho / (1 + rho * rho));
  return std::abs((w / h) / expected - 1);
}

bool Detector::aspectPossible(const int* edges_l, int xl, const int* edges_r, int xr, int bot,
                              double aspect, double tol) const {
  // Before the corner search: the corners move at most step + r across and r up or down.
  const int r = cfg_.ssd_search, step = std::max(1, cfg_.scan_step);
  // (The height at each side: a rolled or skewed view lifts one side of the box.)
  const double w = xr - xl + 1,
               h = 0.5 * ((edges_l[bot] - edges_l[0]) + (edges_r[bot] - edges_r[0]));
  if (!(w > 0) || !(h > 0)) return false;
  const double slack = 1.5 * (1 + tol) * (2.0 * (step + r) / w + 2.0 * r / h);
  return aspectError(w, h, aspect) <= tol + slack;
}

bool Detector::straightSide(const int* edges, int nbands, int x0, int dir,
                            double mid_margin) const {
  // Each band ends at the silhouette (the can's side is a straight line, slanted by the camera's
  // roll and pitch) or goes on past it (when the background has the band's grey level); at
  // least two must end on one line. Read on the grey image: a background that binarises like
  // the band still differs in grey.
  const cv::Mat& g = grey_;
  const int W = g.cols;
  if (x0 - dir < 0 || x0 - dir >= W) return false;
  const double height = edges[nbands] - edges[0];
  // How far out a band's end is looked for: a step and 4 px, and 12 % of the height more (a
  // slanted side puts some bands' ends past the outermost column that reads every band, and
  // on a shaded limb that column can stop short).
  const int reach = std::max(1, cfg_.scan_step) + 4 + static_cast<int>(std::lround(0.12 * height));
  // Each band is read in its middle row, but the middle band (V3, striped) in its top margin.
  // (A band whose row is off the image -- an end inferred past the border -- fails the side.)
  int rows[8];
  for (int b = 0; b < nbands; ++b) {
    rows[b] =
        b == nbands / 2
            ? edges[b] +
                  std::max(1, static_cast<int>(std::lround(mid_margin * (edges[b + 1] - edges[b]))))
            : (edges[b] + edges[b + 1]) / 2;
    if (rows[b] < 0 || rows[b] >= g.rows) return false;
  }
  double level[8] = {}, black = 0, white = 0;
  for (int b = 0; b < nbands; ++b) {
    const unsigned char* row = g.ptr<unsigned char>(rows[b]);
    level[b] = 0.5 * (row[x0] + row[x0 - dir]);
    (b % 2 ? white : black) += level[b];
  }
  const double contrast = white / (nbands / 2) - black / (nbands - nbands / 2);
  if (!(contrast >= contrast_)) return false;
  int n = 0, er[8], ex[8], eb[8];  // the bands that end: row, column, band
  for (int b = 0; b < nbands; ++b) {
    const unsigned char* row = g.ptr<unsigned char>(rows[b]);
    for (int s = 1; s <= reach; ++s) {
      const int x = x0 + dir * s;
      if (x < 0 || x >= W) break;
      if (std::abs(row[x] - level[b]) > cfg_.side_step * contrast) {
        er[n] = rows[b], eb[n] = b, ex[n++] = x;
        break;
      }
    }
  }
  // The line through two ends (slope at most 0.15) that the most ends fit. An end past the line
  // is a band that ran on into a background of its own grey up to an edge there: allowed for
  // the bands of one colour (a background can continue the white bands or the black ones, not
  // both: a zigzag of ends, as on a rotated checkerboard, is no side). One end may lie off the
  // line otherwise (a background edge crossing where the limb's mixed pixels are).
  const double tol = 2 + 0.02 * height;
  int best = 0, best_off = 8;
  for (int i = 0; i < n; ++i)
    for (int j = i + 1; j < n; ++j) {
      const double slope = double(ex[j] - ex[i]) / (er[j] - er[i]);
      if (!(std::abs(slope) <= 0.15)) continue;
      int fit = 0, inside = 0, past[2] = {0, 0};
      for (int k = 0; k < n; ++k) {
        const double off = dir * (ex[k] - (ex[i] + slope * (er[k] - er[i])));
        fit += std::abs(off) <= tol;
        inside += off < -tol;
        past[eb[k] % 2] += off > tol;
      }
      // Ends off the line that no background of one grey explains: those inside, and past it
      // the bands of the rarer colour (all of them when some end lies inside as well).
      const int off =
          inside + (inside > 0 ? past[0] + past[1] : std::min(past[0], past[1]));
      if (fit > best || (fit == best && off < best_off)) best = fit, best_off = off;
    }
  return best >= 2 && best_off <= 1;
}

bool Detector::farStripesAgree(const std::vector<ColumnHit>& hits, const std::vector<int>& members,
                               const ColumnHit& L, const ColumnHit& R, const TargetSpec& spec) {
  // V3 carries the ID's white stripes, a fraction (stripe_white_fraction, 35 %) of every period
  // around the can. Resolved or not, they lift V3's middle row off the print's black: in each
  // column between the sides (less the limb's mixed pixels), toward the white of V2 and V4 of
  // the same column, from the black of V1 and V5 (shading and highlights scale or add to a
  // column's bands alike), by the stripes' share or more (the sRGB curve raises a mix of black
  // and white above its linear share; blur at 2 m mixes the black margins in). The row's mean
  // must reach half that share. A solid black V3 -- a diagram's box, a grid's black cell, or
  // other bands that read as the code -- stays at black (outside sets' cans: 0.31 or more; the
  // opencv-doc diagrams that read as far codes: 0.002 or less).
  const int w = R.x - L.x + 1, trim = std::max(1, w / 25);
  if (w - 2 * trim < 2) return false;
  std::vector<int> mid[5];  // each band's middle row per column, interpolated between hits
  for (int b = 0; b < 5; ++b)
    columnProfile(
        hits, members, L.x, w, (L.edges[b] + L.edges[b + 1]) / 2,
        [b](const ColumnHit& c) { return (c.edges[b] + c.edges[b + 1]) / 2; },
        [](const ColumnHit&) { return true; }, mid[b]);
  double lifted = 0, contrast = 0;
  for (int i = trim; i < w - trim; ++i) {
    double g[5];
    for (int b = 0; b < 5; ++b)
      g[b] = grey_.at<unsigned char>(std::clamp(mid[b][i], 0, grey_.rows - 1), L.x + i);
    lifted += g[2] - 0.5 * (g[0] + g[4]);
    contrast += 0.5 * (g[1] + g[3]) - 0.5 * (g[0] + g[4]);
  }
  if (!(contrast > 0) || lifted < 0.5 * spec.stripe_white_fraction * contrast) return false;
  // Where they are wide enough to be seen (4 px at the can's middle), V3's middle row across the
  // can must show them at the ID's spacing: the stripe count estimated as the near features do
  // (a band code of V1..V5 read off a window grid or a rotated checkerboard has no such
  // stripes).
  const double stripe_px =
      0.5 * w * (2 * std::numbers::pi / spec.stripe_count) * spec.stripe_white_fraction;
  if (stripe_px < 4) return true;
  samples_.resize(w);
  for (int i = 0; i < w; ++i)
    samples_[i] = bin_.at<unsigned char>(std::clamp(mid[2][i], 0, bin_.rows - 1), L.x + i);
  runLengths(samples_.data(), w, 1, L.x, runs_);
  const std::vector<Run> stripes = stripeRuns(runs_, L.x + trim, R.x - trim);
  const double yc = 0.5 * (mid[2].front() + mid[2].back());
  std::vector<double> centres;
  for (const Run& r : stripes) centres.push_back(ideal({r.start + 0.5 * (r.length - 1), yc}).x);
  const double step = std::max(1, cfg_.scan_step);
  const double n = estimateStripeCount(centres, ideal({L.x - 0.5 * step, yc}).x,
                                       ideal({R.x + 0.5 * step, yc}).x, cam_.lx, cam_.cx);
  return std::abs(n / spec.stripe_count - 1) <= 2 * cfg_.stripe_count_tolerance;
}

void Detector::findFar(const std::vector<ColumnHit>& hits, Detection& out) {
  const auto clusters = clusterHits(hits, 0, 5);
  const int r = cfg_.ssd_search, step = std::max(1, cfg_.scan_step);
  const int W = bin_.cols, H = bin_.rows;
  struct Corner {
    int x, y, cluster, fam;
  };
  std::vector<Corner> tls, brs;
  auto reach = [&](Stage s) { out.far_stage = std::max(out.far_stage, s); };
  if (!hits.empty()) reach(Stage::Hits);
  for (int c = 0; c < static_cast<int>(clusters.size()); ++c) {
    const auto& cl = clusters[c];
    if (cl.count < cfg_.min_columns) continue;
    reach(Stage::Cluster);
    if (cl.left < 0 || cl.right < 0) continue;
    const ColumnHit& L = hits[cl.left];
    const ColumnHit& R = hits[cl.right];
    const int fam = L.family_index;
    if (cl.count * 2 < (R.k - L.k + 1)) continue;  // most columns across the can read the code
    // V3 is black between its stripes (65 % of their period): some columns read it solid. (Bands
    // that look like V1..V5 with V3 split by a full-width white band read as striped in every
    // column.)
    int solid = 0;
    for (int q : cl.members) solid += hits[q].solid_mid;
    if (solid * 5 < cl.count) continue;
    if (!aspectPossible(L.edges, L.x, R.edges, R.x, 5, cfg_.family.targets[fam].aspect(),
                        cfg_.aspect_tolerance))
      continue;
    if (cfg_.target_id >= 0 && cfg_.family.targets[fam].id != cfg_.target_id) continue;
    const TargetSpec& spec = cfg_.family.targets[fam];
    const double mid_margin = 0.5 * spec.stripe_margin / spec.bands[2];
    if (!straightSide(L.edges, 5, L.x, -1, mid_margin) ||
        !straightSide(R.edges, 5, R.x, +1, mid_margin))
      continue;
    if (!farStripesAgree(hits, cl.members, L, R, spec)) continue;
    reach(Stage::Sides);
    // SSD (3.1) around the scanned corner, then the thesis's code check from the corner.
    const auto t =
        bestCorner(bin_, L.x - step - r + 1, L.x + r, L.edges[0] - r, L.edges[0] + r, true);
    const auto b = bestCorner(bin_, R.x - r, R.x + step + r - 1, R.edges[5] - 1 - r,
                              R.edges[5] - 1 + r, false);
    auto codeFrom = [&](int x, int y, bool down) {
      // Reads the runs from (x, y) along the column, down or up, and tests the ratio.
      if (x < 0 || x >= W) return -1;
      for (int off : {1, 2, 3}) {
        const int xx = down ? x + off : x - off;
        if (xx < 0 || xx >= W) break;
        std::vector<Run> runs;
        const int y0 = down ? y : 0, n = down ? H - y : y + 1;
        runLengths(bin_.ptr<unsigned char>(y0) + xx, n, static_cast<int>(bin_.step[0]), y0, runs);
        if (!down) std::reverse(runs.begin(), runs.end());
        // The band edge may sit a pixel or two off the corner's row in the next columns.
        if (!runs.empty() && runs[0].white && runs[0].length <= 3) runs.erase(runs.begin());
        // runs[0] should be V1 (down) or V5 (up); V3 may carry a stripe.
        for (int span : {5, 7, 9}) {
          if (static_cast<int>(runs.size()) < span || runs[0].white) continue;
          std::array<double, 5> v;
          double mid = 0;
          for (int j = 2; j < span - 2; ++j) mid += runs[j].length;
          v = {double(runs[0].length), double(runs[1].length), mid, double(runs[span - 2].length),
               double(runs[span - 1].length)};
          if (!down) std::reverse(v.begin(), v.end());
          const int m = matchFarCode(v, down, cfg_.family, cfg_.code, nullptr, fam);
          if (m == fam) return m;
        }
      }
      return -1;
    };
    if (t[0] >= 0 && t[2] <= cfg_.ssd_max && codeFrom(t[0], t[1], true) == fam) {
      tls.push_back({t[0], t[1], c, fam});
      out.candidates.push_back(
          {Candidate::FarTopLeft, {double(t[0]), double(t[1])}, cfg_.family.targets[fam].id});
    }
    if (b[0] >= 0 && b[2] <= cfg_.ssd_max && codeFrom(b[0], b[1], false) == fam) {
      brs.push_back({b[0], b[1], c, fam});
      out.candidates.push_back(
          {Candidate::FarBottomRight, {double(b[0]), double(b[1])}, cfg_.family.targets[fam].id});
    }
  }
  // Of all TL/BR pairs within the aspect tolerance (3.3.1), the closest to the expected ratio
  // first; the first whose refined box is a can's is the target.
  std::vector<std::tuple<double, int, int>> pairs;
  for (int i = 0; i < static_cast<int>(tls.size()); ++i)
    for (int j = 0; j < static_cast<int>(brs.size()); ++j) {
      // One cluster of columns is one can: its own TL and BR make the pair.
      if (tls[i].cluster != brs[j].cluster) continue;
      // The height between TL and BR less the rise of the bands from the left column to the
      // right one (a rolled or skewed view lifts one side of the box).
      const auto& cl = clusters[tls[i].cluster];
      const int* el = hits[cl.left].edges;
      const int* er = hits[cl.right].edges;
      const double rise = 0.5 * ((er[0] - el[0]) + (er[5] - el[5]));
      const double w = brs[j].x - tls[i].x + 1, h = brs[j].y - tls[i].y + 1 - rise;
      const TargetSpec& s = cfg_.family.targets[tls[i].fam];
      // Farther than far_max_distance the bands are too thin to trust: not searched.
      const double dm = std::max(cfg_.far_max_distance, 1.5 * s.radius());
      if (w < cam_.lx * s.diameter / std::sqrt(dm * dm - s.radius() * s.radius()) ||
          h < cam_.ly * s.patternHeight() / dm)
        continue;
      const double err = aspectError(w, h, s.aspect());
      if (err <= cfg_.aspect_tolerance) pairs.emplace_back(err, i, j);
    }
  if (!tls.empty() && !brs.empty()) reach(Stage::Corners);
  std::sort(pairs.begin(), pairs.end());
  for (const auto& [err, bi, bj] : pairs) {
    const auto& L = hits[clusters[tls[bi].cluster].left];
    const auto& Rh = hits[clusters[brs[bj].cluster].right];
    Box box;
    box.uL = tls[bi].x - 0.5;
    box.uR = brs[bj].x + 0.5;
    box.topL = tls[bi].y - 0.5;
    box.botR = brs[bj].y + 0.5;
    const auto& Lr = L;   // the left side's bottom
    const auto& Rt = Rh;  // the right side's top
    box.topR = Rt.edges[0] - 0.5;
    box.botL = Lr.edges[5] - 0.5;
    box.xTL = tls[bi].x, box.xBR = brs[bj].x, box.xTR = Rt.x, box.xBL = Lr.x;
    box.hxTL = L.x, box.htopL = L.edges[0] - 0.5, box.hxBR = Rh.x, box.hbotR = Rh.edges[5] - 0.5;
    box.width = (box.botR - box.topL) * cfg_.family.targets[tls[bi].fam].aspect() * cam_.lx / cam_.ly;
    // The top edge: V1 (black) below it, V2 (white) below V1; the bottom: V5 above, V4 above.
    box.top_black = std::max(1, (L.edges[1] - L.edges[0]) / 2);
    box.top_white = (L.edges[1] - L.edges[0]) + std::max(1, (L.edges[2] - L.edges[1]) / 2);
    box.bot_black = -std::max(1, (Rh.edges[5] - Rh.edges[4]) / 2) - 1;
    box.bot_white =
        -(Rh.edges[5] - Rh.edges[4]) - std::max(1, (Rh.edges[4] - Rh.edges[3]) / 2) - 1;
    for (const ColumnHit* h : {&L, &Rh}) {
      std::vector<int>& rows = (h == &L) ? box.rowsL : box.rowsR;
      for (int band : {0, 1, 3, 4}) {
        const int y0 = h->edges[band], y1 = h->edges[band + 1];
        const int stride = std::max(1, (y1 - y0) / 6);
        for (int y = y0 + 1; y < y1 - 1; y += stride) rows.push_back(y);
      }
    }
    // A corner that could not be refined keeps its template position (all four when none was).
    const int refined = cfg_.subpixel ? refineBox(box) : 0;
    if (cfg_.subpixel && !canShaped(box, refined)) continue;
    if (!(refined & 1)) box.tl = ideal({double(tls[bi].x), double(tls[bi].y)});
    if (!(refined & 2)) box.br = ideal({double(brs[bj].x), double(brs[bj].y)});
    if (!refined) {
      box.tr = ideal({double(brs[bj].x), double(Rt.edges[0])});
      box.bl = ideal({double(tls[bi].x), double(Lr.edges[5] - 1)});
      box.has_tr = box.has_bl = true;
    }
    reach(Stage::Aspect);
    Features f;
    setFound(box, f);
    f.id = cfg_.family.targets[tls[bi].fam].id;
    f.aspect_error = err;
    const double code_err = std::max(L.error, Rh.error);
    f.confidence = std::clamp(
        1 - 0.5 * (err / cfg_.aspect_tolerance + code_err / cfg_.code.ratio), 0.0, 1.0);
    out.far = f;
    return;
  }
}

bool Detector::canShaped(const Box& box, int refined) const {
  // Every edge of the pattern was seen at both sides (a window grid or a diagram that reads as
  // the code rarely continues it at both), and the box is what a can shows: its two sides are
  // the silhouettes, at one distance from the camera, so of one length, and its top and bottom
  // are the images of two parallel circles seen alike, so they rise alike across it
  // (perspective changes either by a few per cent). Half the height (width) is the margin: a
  // box that misses it has a corner on another edge (15-40 px off on the outside sets).
  // (Not where the edge runs off the image: a corner within 4 px of its border.)
  const int W = grey_.cols, H = grey_.rows;
  auto border = [&](double u, double v) { return u < 4 || v < 4 || u > W - 5 || v > H - 5; };
  if (!((refined & 1) || border(box.uL, box.topL)) || !((refined & 2) || border(box.uR, box.botR)) ||
      !(box.has_tr || border(box.uR, box.topR)) || !(box.has_bl || border(box.uL, box.botL)))
    return false;
  if (refined != 3 || !box.has_tr || !box.has_bl) return true;
  const auto& [o_tl, o_tr, o_bl, o_br] = box.own;
  const double hL = std::hypot(o_bl.x - o_tl.x, o_bl.y - o_tl.y);
  const double hR = std::hypot(o_br.x - o_tr.x, o_br.y - o_tr.y);
  const double w = 0.5 * ((o_tr.x - o_tl.x) + (o_br.x - o_bl.x));
  if (!(w > 0) || !(hL + hR > 0)) return false;
  return std::abs(hL - hR) <= 0.5 * 0.5 * (hL + hR) &&
         std::abs((o_tr.y - o_tl.y) - (o_br.y - o_bl.y)) <= 0.5 * w;
}

Detector::NearEnds Detector::trimNearEnds(const std::vector<ColumnHit>& hits,
                                          const std::vector<int>& members, int left, int right) {
  // The bar's black margins (above and below the stripes) are the printed black out to the
  // limb; a background beside the can that binarises black too (a wall in shadow, a dark
  // object) continues the bar's columns past it, at its own grey. Along the margins' rows the
  // limb is a step: from each end inwards, the first column where the grey steps down by
  // `delta` (over 3 px) onto the bar's black (within delta of its middle's level; flat on within
  // delta / 2 from that column), with the whole way out to the end lighter by delta, ends the bar
  // there. The print's black is the darkest there (a background darker still is left as it
  // is). Shading falls off gradually (no step; a strong fall-off is no bar's black there, so no
  // cut); a highlight on the bar is lighter than the black beyond it; a stripe's end reaching
  // into a margin is a short bump (the way out is the bar's black again). A cut needs a member
  // column with the corner's edge in view within 3 scan steps of it; the corner is then searched
  // no farther out than the limb (lo, hi).
  const int xL = hits[left].x, xR = hits[right].x, w = xR - xL + 1;
  if (w < 16) return {left, right, INT_MIN, INT_MAX};
  const int H = grey_.rows;
  double frac = 1;  // the thinnest margin of the family, as a fraction of V3
  for (const TargetSpec& t : cfg_.family.targets)
    frac = std::min(frac, t.stripe_margin / t.bands[2]);
  auto edge = [](const ColumnHit& c, int e) { return c.edges[e] - e; };
  columnProfile(
      hits, members, xL, w, edge(hits[left], 0), [&](const ColumnHit& c) { return edge(c, 0); },
      [](const ColumnHit& c) { return !c.cut_top; }, rowTop_);
  columnProfile(
      hits, members, xL, w, edge(hits[right], 1), [&](const ColumnHit& c) { return edge(c, 1); },
      [](const ColumnHit& c) { return !c.cut_bottom; }, rowBot_);
  // Each margin's mean grey per column (NaN: out of view), the darker one's median over the
  // middle third the bar's black (a stripe's end reaching into a margin only lightens it), and
  // per column the margin nearer that black (a slanted limb leaves one margin on the can).
  profile_.assign(2 * w, std::nan(""));
  for (int i = 0; i < w; ++i) {
    const int t = rowTop_[i], b = rowBot_[i];
    const int mt = static_cast<int>(0.5 * frac * (b - t));  // (clear of the stripes' ends)
    if (mt < 2) continue;
    const int stride = std::max(1, mt / 4);
    for (int k = 0; k < 2; ++k) {
      const int y0 = k == 0 ? t + 2 : b - mt;
      double sum = 0;
      int n = 0;
      for (int y = y0; y < y0 + mt - 1; y += stride)
        if (y >= 0 && y < H) sum += grey_.at<unsigned char>(y, xL + i), ++n;
      if (n > 0) profile_[2 * i + k] = sum / n;
    }
  }
  samples_.clear();
  for (int i = w / 3; i < w - w / 3; ++i) {
    const double d = std::fmin(profile_[2 * i], profile_[2 * i + 1]);  // (fmin skips a NaN)
    if (!std::isnan(d)) samples_.push_back(static_cast<unsigned char>(d));
  }
  if (samples_.empty()) return {left, right, INT_MIN, INT_MAX};
  std::nth_element(samples_.begin(), samples_.begin() + samples_.size() / 2, samples_.end());
  const double ref = samples_[samples_.size() / 2];
  for (int i = 0; i < w; ++i) {
    const double t = profile_[2 * i], b = profile_[2 * i + 1];
    profile_[i] = std::isnan(t) || std::abs(b - ref) < std::abs(t - ref) ? b : t;
  }
  profile_.resize(w);
  const int ym = std::clamp(rowTop_[w / 2] + 2, 0, H - 1);
  // (6 grey levels, twice the image's median pixel step, or 8 % of the bar's contrast.)
  const double delta =
      std::max({6.0, noise_contrast_ / 4.0, 0.08 * (threshAt(xL + w / 2, ym) - ref)});
  auto mean3 = [&](int i) {  // profile_[i .. i + 2]
    double s = 0;
    for (int j = i; j < i + 3; ++j) {
      if (j < 0 || j >= w || std::isnan(profile_[j])) return std::nan("");
      s += profile_[j];
    }
    return s / 3;
  };
  // The median of profile_[lo, hi) (NaN: none).
  auto median = [&](int lo, int hi) {
    std::vector<double>& v = median_;
    v.clear();
    for (int j = lo; j < hi; ++j)
      if (!std::isnan(profile_[j])) v.push_back(profile_[j]);
    if (v.empty()) return std::nan("");
    std::nth_element(v.begin(), v.begin() + v.size() / 2, v.end());
    return v[v.size() / 2];
  };
  // A limb at i (the bar on the side of `on`): the step down onto the bar's black, the bar flat
  // on from column i, and the whole way out to the end (profile_[lo, hi)) lighter.
  auto limb = [&](int i, double in, double out, double on, int lo, int hi) {
    return std::abs(in - ref) < delta && std::abs(profile_[i] - on) < 0.5 * delta &&
           out - in >= delta && std::abs(on - in) < 0.5 * delta && median(lo, hi) - in >= delta;
  };
  const int step = std::max(1, cfg_.scan_step);
  int l = left, r = right, lo = INT_MIN, hi = INT_MAX;
  for (int i = 3; i < w / 2; ++i) {  // the bar from i on, the background before
    if (!limb(i, mean3(i), mean3(i - 3), mean3(i + 3), 0, i)) continue;
    // (The first member from there with its top in view, close to it: else no cut.)
    for (int q : members)
      if (hits[q].x >= xL + i && !hits[q].cut_top) {
        if (hits[q].x <= xL + i + 3 * step && q > l) l = q, lo = xL + i - 1;
        break;
      }
    break;
  }
  for (int i = w - 4; i > w / 2; --i) {  // the bar up to i, the background after
    if (!limb(i, mean3(i - 2), mean3(i + 1), mean3(i - 5), i + 1, w)) continue;
    for (auto it = members.rbegin(); it != members.rend(); ++it)
      if (hits[*it].x <= xL + i && !hits[*it].cut_bottom) {
        if (hits[*it].x >= xL + i - 3 * step && *it < r) r = *it, hi = xL + i + 1;
        break;
      }
    break;
  }
  if (hits[l].x >= hits[r].x) return {left, right, INT_MIN, INT_MAX};
  return {l, r, lo, hi};
}

void Detector::findNear(const std::vector<ColumnHit>& hits, Detection& out) {
  const auto clusters = clusterHits(hits, 0, 1);
  const int r = cfg_.ssd_search, step = std::max(1, cfg_.scan_step);
  const int H = bin_.rows;
  const TargetFamily& fam = cfg_.family;
  double best_err = cfg_.near_aspect_tolerance;
  Box best_box;
  // Near features serve up close only: narrower bars (farther than near_max_distance) are not
  // searched (their stripes are too fine to trust).
  double r_max = 0;
  for (const TargetSpec& t : fam.targets) r_max = std::max(r_max, t.radius());
  const double dmax = std::max(cfg_.near_max_distance, 1.5 * r_max);
  const int min_near_width =
      std::max(8, static_cast<int>(cam_.lx * 2 * r_max / std::sqrt(dmax * dmax - r_max * r_max)));
  int best_fam = -1, best_refined = 0;
  auto reach = [&](Stage s) { out.near_stage = std::max(out.near_stage, s); };
  if (!hits.empty()) reach(Stage::Hits);
  for (const auto& cl : clusters) {
    if (cl.count < std::max(3, cfg_.min_columns)) continue;
    reach(Stage::Cluster);
    reach(Stage::Sides);  // (no straight-side check for the bar)
    if (cl.left < 0 || cl.right < 0) continue;
    // (Too narrow a bar is too narrow trimmed.)
    if (hits[cl.right].x - hits[cl.left].x + 2 * (step + r) < min_near_width) continue;
    const NearEnds ends = trimNearEnds(hits, cl.members, cl.left, cl.right);
    const int left = ends.left, right = ends.right;
    const ColumnHit& L = hits[left];
    const ColumnHit& R = hits[right];
    bool possible = false;
    for (const TargetSpec& ts : fam.targets)
      possible |= aspectPossible(L.edges, L.x, R.edges, R.x, 1, ts.nearAspect(),
                                 cfg_.near_aspect_tolerance);
    if (!possible || R.x - L.x + 2 * (step + r) < min_near_width) continue;
    const auto t = bestCorner(bin_, std::max(L.x - step - r + 1, ends.lo), L.x + r,
                              L.edges[0] - r, L.edges[0] + r, true);
    const auto b = bestCorner(bin_, R.x - r, std::min(R.x + step + r - 1, ends.hi),
                              R.edges[1] - 1 - r, R.edges[1] - 1 + r, false);
    if (t[0] < 0 || b[0] < 0 || t[2] > cfg_.near_ssd_max || b[2] > cfg_.near_ssd_max) continue;
    const int uL = t[0], uR = b[0], vT = t[1], vB = b[1];
    const int w = uR - uL + 1, h = vB - vT + 1;
    if (w < min_near_width || h < cfg_.min_near_height) continue;
    // A bar that runs off the image has no end there (its limb is out of view).
    if (uL < step + 2 || uR > bin_.cols - 3 - step) continue;
    reach(Stage::Corners);
    out.candidates.push_back({Candidate::NearTopLeft, {double(uL), double(vT)}, -1});
    out.candidates.push_back({Candidate::NearBottomRight, {double(uR), double(vB)}, -1});
    // Three codes (up, centre, down) between the corners (3.3.2 step 1), each along the bar's
    // curved rows: at a fixed fraction of the bar's height in every column, from the column
    // hits' own top and bottom (interpolated between scanned columns; up close the bar's edges
    // curve by more than a short bar's margin, and a straight row then leaves the stripes).
    // The fractions lie inside the stripes of every family member (their margins at most
    // 30 % of V3).
    std::vector<Run> codes[3];
    const double fr[3] = {0.4, 0.5, 0.6};
    // (Trimmed by w/25 at each end: the limb's mixed pixels; a stripe touching the trimmed span
    // is dropped. A tenth dropped the outer stripes of an 8-stripe can up close, leaving one.)
    const int trim = std::max(1, w / 25);
    // (Columns with both edges seen.)
    auto seen = [](const ColumnHit& c) { return !c.cut_top && !c.cut_bottom; };
    columnProfile(
        hits, cl.members, uL, w, vT, [](const ColumnHit& c) { return c.edges[0]; }, seen, rowTop_);
    columnProfile(
        hits, cl.members, uL, w, vB, [](const ColumnHit& c) { return c.edges[1] - 1; }, seen,
        rowBot_);
    for (int c = 0; c < 3; ++c) {
      samples_.resize(w);
      for (int i = 0; i < w; ++i) {
        const int y = std::clamp(
            static_cast<int>(std::lround(rowTop_[i] + fr[c] * (rowBot_[i] - rowTop_[i]))), 0,
            H - 1);
        samples_[i] = bin_.at<unsigned char>(y, uL + i);
      }
      runLengths(samples_.data(), w, 1, uL, runs_);
      codes[c] = stripeRuns(runs_, uL + trim, uR - trim);
      dropHairlines(codes[c]);
    }
    const double tol = std::max(2.0, cfg_.near_code_tolerance * w);
    if (codes[1].size() < 2) continue;
    if (!nearCodesEqual(codes[0], codes[1], tol) && !nearCodesEqual(codes[2], codes[1], tol))
      continue;
    reach(Stage::Codes);
    // Stripe count -> ID; the stripes must be regular.
    // (Positions along the centre row, in the ideal image: the angles are a pinhole's.)
    const double yc = vT + std::lround(0.5 * (h - 1));
    auto idealU = [&](double u) { return ideal({u, yc}).x; };
    std::vector<double> centres;
    for (const Run& s : codes[1]) centres.push_back(idealU(s.start + 0.5 * (s.length - 1)));
    // The family member whose stripe count n is nearest (-1: none within `tol`).
    auto member = [&](double n, double tol) {
      int best = -1;
      double err = tol;
      for (int i = 0; i < static_cast<int>(fam.targets.size()); ++i) {
        const double e = std::abs(n / fam.targets[i].stripe_count - 1);
        if (e <= err) err = e, best = i;
      }
      return best;
    };
    double spread = 0;
    const double n_est = estimateStripeCount(centres, idealU(uL - 0.5), idealU(uR + 0.5), cam_.lx,
                                             cam_.cx, &spread);
    int fi = member(n_est, cfg_.stripe_count_tolerance);
    // The member column nearest the middle with both edges in view (the edge tracking's last
    // start).
    const ColumnHit* mid_hit = nullptr;
    for (int q : cl.members) {
      const ColumnHit& c = hits[q];
      if (!c.cut_top && !c.cut_bottom &&
          (!mid_hit || std::abs(c.x - (uL + uR) / 2) < std::abs(mid_hit->x - (uL + uR) / 2)))
        mid_hit = &c;
    }
    // The box of the bar for the family member sp (its bands' heights place the rows where the
    // silhouettes and edges are measured), the template's corners in tl, br, tr, bl (and kept
    // in tl0, br0, tr0, bl0).
    auto makeBox = [&](const TargetSpec& sp) {
      Box box;
      const int margin = static_cast<int>(std::floor(h * sp.stripe_margin / sp.bands[2]));
      const int v2 = static_cast<int>(h * sp.bands[1] / sp.bands[2]);
      const int v4 = static_cast<int>(h * sp.bands[3] / sp.bands[2]);
      box.uL = uL - 0.5;
      box.uR = uR + 0.5;
      box.topL = vT - 0.5;
      box.botR = vB + 0.5;
      box.topR = R.edges[0] - 0.5;
      box.botL = L.edges[1] - 0.5;
      box.xTL = uL, box.xBR = uR, box.xTR = R.x, box.xBL = L.x;
      box.hxTL = L.x, box.htopL = L.edges[0] - 0.5, box.hxBR = R.x, box.hbotR = R.edges[1] - 0.5;
      if (mid_hit) {
        box.hxMid = mid_hit->x;
        box.htopMid = mid_hit->edges[0] - 0.5, box.hbotMid = mid_hit->edges[1] - 0.5;
      }
      box.width = (box.botR - box.topL) * sp.nearAspect() * cam_.lx / cam_.ly;
      box.tl = {double(uL), double(vT)};
      box.br = {double(uR), double(vB)};
      box.tr = {double(uR), double(R.edges[0])};
      box.bl = {double(uL), double(L.edges[1] - 1)};
      box.tl0 = box.tl, box.br0 = box.br, box.tr0 = box.tr, box.bl0 = box.bl;
      const int gap = std::max(1, margin - 1);
      // V3's top: its black margin below, V2 (white) above; its bottom: margin above, V4 below.
      // (Sampled near the edge: up close V2 or V4 may leave the image.)
      box.top_black = std::clamp(margin / 2, 1, 6);
      box.top_white = -std::clamp(v2 / 2, 2, 6);
      box.bot_black = -std::clamp(margin / 2, 1, 6) - 1;
      box.bot_white = std::clamp(v4 / 2, 1, 6);
      // (The rows next to the corners are left out: the template's corner rows can be 2-3 px past
      // the true ones, where the bar's edge curves into the silhouette.)
      const int skip = std::clamp(gap / 4, 0, 3);
      for (std::vector<int>* rows : {&box.rowsL, &box.rowsR}) {
        for (int y = vT + 1 + skip; y < vT + gap; ++y) rows->push_back(y);
        for (int y = vB - gap + 1; y < vB - skip; ++y) rows->push_back(y);
        for (int y = vT - v2 + 2; y < vT - 1; y += std::max(1, v2 / 6)) rows->push_back(y);
        for (int y = vB + 2; y < vB + v4 - 1; y += std::max(1, v4 / 6)) rows->push_back(y);
      }
      return box;
    };
    // The count is read between the bar's limbs. The template's corners lie at the outermost
    // columns that read the bar, which can stop well inside the limb (a foreshortened stripe
    // or a dark background at the limb, up close): the refined silhouettes give the limbs at
    // the centre row too (boxed for the member nearest the template's count, then for the one
    // the limbs' count gives if that is taken and differs). Either can be wrong (a refined
    // line on a background edge): the refined limbs count when their count fits a member
    // within a third of the tolerance (between the true limbs the outside sets' counts read
    // within 2.3 %; the refined lines 25 px off the limb of the second set's near_b0_s00 read
    // 5 % off) and, with three stripes or more, the stripes lie at more equal angular spacings
    // between them than between the template's; with two, when the template's count fits no
    // member.
    Box box;
    int refined = 0;
    if (cfg_.subpixel) {
      const int first = fi >= 0 ? fi : member(n_est, HUGE_VAL);
      box = makeBox(fam.targets[first]);
      refined = refineBox(box);
      const double yi = ideal({0.5 * (uL + uR), yc}).y;
      const double limb_l = xAtRow(box.tl, box.bl, yi), limb_r = xAtRow(box.tr, box.br, yi);
      double spread_r = HUGE_VAL;
      const int fr =
          limb_r > limb_l
              ? member(estimateStripeCount(centres, limb_l, limb_r, cam_.lx, cam_.cx, &spread_r),
                       cfg_.stripe_count_tolerance / 3)
              : -1;
      if (fr >= 0 && (centres.size() >= 3 ? spread_r < spread : fi < 0)) fi = fr;
      if (fi >= 0 && fi != first) {
        box = makeBox(fam.targets[fi]);
        refined = refineBox(box);
      }
      // Both limbs must be seen: with one silhouette not found (the limb in deep shade beside a
      // dark background) the bar's end there is where its columns stopped reading, the count and
      // the corner on that side read against it (the own renders' side light: 6 wrong IDs, every
      // one so; the outside sets: 3 such boxes, each with a corner 14-21 px off).
      if (box.sides != 3) continue;
    }
    if (fi < 0) continue;
    if (cfg_.target_id >= 0 && fam.targets[fi].id != cfg_.target_id) continue;
    const TargetSpec& s = fam.targets[fi];
    // The black margins above and below the stripes: black in (nearly) every scanned column,
    // measured from that column's own bar edges (the edges curve up close).
    const int margin = static_cast<int>(std::floor(h * s.stripe_margin / s.bands[2]));
    const int v2 = static_cast<int>(h * s.bands[1] / s.bands[2]);  // V2, V4 at the bar's scale
    const int v4 = static_cast<int>(h * s.bands[3] / s.bands[2]);
    int checked = 0, black = 0;
    for (int q : cl.members) {
      const ColumnHit& c = hits[q];
      if (c.k < L.k || c.k > R.k || c.x < uL + trim || c.x > uR - trim) continue;
      if (std::abs(c.edges[0] - vT) > h / 3 || std::abs(c.edges[1] - 1 - vB) > h / 3) continue;
      // A bar cut by the image border has its margin there out of view: the other one counts,
      // its height from the corners.
      if (c.cut_top && c.cut_bottom) continue;
      const int hc = c.cut_top || c.cut_bottom ? h : c.edges[1] - c.edges[0];
      const int m = static_cast<int>(hc * s.stripe_margin / s.bands[2]);
      if (m < 2) continue;
      const int yt = c.edges[0] + m / 2, yb = c.edges[1] - 1 - m / 2;
      if ((!c.cut_top && (yt < 0 || yt >= H)) || (!c.cut_bottom && (yb < 0 || yb >= H))) continue;
      ++checked;
      black += (c.cut_top || bin_.at<unsigned char>(yt, c.x) == 0) &&
               (c.cut_bottom || bin_.at<unsigned char>(yb, c.x) == 0);
    }
    if (checked > 0 && black * 10 < checked * 9) continue;
    // The bar's ends are the same printed black as its middle (a dark background that
    // binarises black and continues the bar differs in grey): at each end column the top or
    // the bottom margin within a quarter of the way from the middle's black to white.
    {
      const ColumnHit* mid = nullptr;
      for (int q : cl.members)
        if (!mid || std::abs(hits[q].x - (uL + uR) / 2) < std::abs(mid->x - (uL + uR) / 2))
          mid = &hits[q];
      const int mm = std::max(1, margin / 2);
      const int ym = std::clamp(mid->edges[0] + mm, 0, H - 1);
      const double bk = grey_.at<unsigned char>(ym, mid->x);
      const double lim = bk + cfg_.near_end_black * (threshAt(mid->x, ym) - bk);
      const int pts[4][2] = {{L.x + 2, L.edges[0] + mm},  // (2 px in: the limb pixel mixes)
                             {R.x - 2, R.edges[0] + mm},
                             {L.x + 2, L.edges[1] - 1 - mm},
                             {R.x - 2, R.edges[1] - 1 - mm}};
      // (Under light falling across the can an end lit brighter than the middle has its black
      // lighter by as much as its paper: there the black the middle's scaled by the paper's
      // white of the end's column over the middle's, the brighter of V2's and V4's middle rows
      // in view. A dark background beside the can has no paper above or below it.)
      auto paperAt = [&](const ColumnHit& c, int x) {
        double w = 0;
        for (int y : {c.edges[0] - v2 / 2, c.edges[1] + v4 / 2})
          if (y >= 0 && y < H) w = std::max<double>(w, grey_.at<unsigned char>(y, x));
        return w;
      };
      const double w_mid = paperAt(*mid, mid->x);
      bool dark[4];
      for (int i = 0; i < 4; ++i) {
        const int x = pts[i][0], y = pts[i][1];
        if (y < 0 || y >= H) {
          dark[i] = false;
          continue;
        }
        double limit = lim;
        const double w_end = paperAt(i % 2 ? R : L, x);
        if (w_mid > bk && w_end > w_mid) {
          const double lit = bk * w_end / w_mid;
          limit = std::max(lim, lit + cfg_.near_end_black * (threshAt(x, y) - lit));
        }
        dark[i] = grey_.at<unsigned char>(y, x) <= limit;
      }
      const bool same = (dark[0] || dark[2]) && (dark[1] || dark[3]);  // each end, top or bottom
      if (!same) continue;
      // V2 and V4 are white paper across the bar, and the stripes are the same paper printed
      // inside V3's black margins: the median of V2's and V4's middle rows (where in view) is
      // white (min_contrast over the bar's black); at least half the stripes peak (along the
      // centre row) past halfway from the bar's black to the brightest of those rows over the
      // stripe's own columns (the same shading and highlight), and end up or down their column
      // (within the bar's height) in a margin as black as the bar's ends must be. Refused so:
      // text strokes and a histogram's bars without white bands around them (their median
      // 2 grey levels or less over the black), a grey grid line that runs on between black
      // cells where the margins would be (opencv-doc's MatBasicContainerOut1,
      // Histogram_Equalization, bitsextraction). The outside sets' cans: median 82 or more
      // over the black, 80 % of the stripes or more pass.
      auto paperRows = [&](int x, auto&& use) {
        for (int y : {rowTop_[x - uL] - v2 / 2, rowBot_[x - uL] + 1 + v4 / 2})
          if (y >= 0 && y < H) use(grey_.at<unsigned char>(y, x));
      };
      samples_.clear();
      for (int x = uL + trim; x <= uR - trim; ++x)
        paperRows(x, [&](unsigned char v) { samples_.push_back(v); });
      if (!samples_.empty()) {
        std::nth_element(samples_.begin(), samples_.begin() + samples_.size() / 2, samples_.end());
        if (samples_[samples_.size() / 2] - bk < cfg_.min_contrast) continue;
      }
      int judged = 0, white = 0;
      for (const Run& st : codes[1]) {
        double peak = -1, paper = -1;
        int xp = st.start, yp = 0;
        for (int x = st.start; x < st.end(); ++x) {
          const int i = x - uL;
          const int y = std::clamp(
              static_cast<int>(std::lround(rowTop_[i] + 0.5 * (rowBot_[i] - rowTop_[i]))), 0,
              H - 1);
          if (grey_.at<unsigned char>(y, x) > peak)
            peak = grey_.at<unsigned char>(y, x), xp = x, yp = y;
          paperRows(x, [&](unsigned char v) { paper = std::max<double>(paper, v); });
        }
        if (paper < 0) continue;  // V2 and V4 out of view
        ++judged;
        bool ends = false;  // up or down its column, within the bar's height
        for (int dir : {-1, 1})
          for (int y = yp, n = 0; !ends && n <= h && y >= 0 && y < H; y += dir, ++n)
            ends = grey_.at<unsigned char>(y, xp) <= lim;
        white += ends && peak - bk >= 0.5 * (paper - bk);
      }
      if (2 * white < judged) continue;
    }
    // Aspect ratio of the V3 box against the expected one (3.3.2 step 2).
    // (Less the rise of the bar from its left end to its right: a rolled or skewed view.)
    const double rise = 0.5 * ((R.edges[0] - L.edges[0]) + (R.edges[1] - L.edges[1]));
    const double err = aspectError(w, h - rise, s.nearAspect());
    if (err > best_err) continue;
    reach(Stage::Aspect);
    best_err = err;
    best_fam = fi;
    if (!cfg_.subpixel) box = makeBox(s);
    best_box = box;
    best_refined = refined;
  }
  if (best_fam < 0) return;
  Box box = best_box;
  // A corner that could not be refined keeps its template position (all four when none was).
  const int refined = best_refined;
  if (!(refined & 1)) box.tl = ideal(box.tl0);
  if (!(refined & 2)) box.br = ideal(box.br0);
  if (!refined) {
    box.tr = ideal(box.tr0), box.bl = ideal(box.bl0);
    box.has_tr = box.has_bl = true;
  }
  Features f;
  setFound(box, f);
  f.id = fam.targets[best_fam].id;
  f.aspect_error = best_err;
  f.confidence = std::clamp(1 - best_err / cfg_.near_aspect_tolerance, 0.0, 1.0);
  out.near = f;
}

void Detector::toInput(Features& f) const {
  if (!f.found) return;
  for (cv::Point2d* p : {&f.tl, &f.br, &f.tr, &f.bl, &f.raw_tl, &f.raw_br, &f.raw_tr, &f.raw_bl}) {
    p->x = (p->x + 0.5) * scale_ - 0.5;
    p->y = (p->y + 0.5) * scale_ - 0.5;
  }
  const TargetSpec* s = cfg_.family.find(f.id);
  const double R = s ? s->radius() : 0.035;
  CameraModel cam = cfg_.camera;
  if (cam.width > 0 && cam.width != static_cast<int>(std::lround(grey_.cols * scale_))) {
    const double k = grey_.cols * scale_ / cam.width;
    cam.lx *= k, cam.ly *= k;
    cam.cx = (cam.cx + 0.5) * k - 0.5;
    cam.cy = (cam.cy + 0.5) * k - 0.5;
  }
  // Per-point depth (thesis 3.4 / its simulation 2): the top pair gives TL's, the bottom BR's.
  const bool thesis = cfg_.depth_model == DepthModel::Thesis;
  const PairDepth top =
      thesis ? silhouetteDepth(f.tl.x, f.tr.x, R, cam.lx, cam.cx, DepthModel::Thesis)
             : silhouetteDepth(f.tl, f.tr, R, cam, cfg_.camera_pitch, cfg_.camera_roll);
  const PairDepth bot =
      thesis ? silhouetteDepth(f.bl.x, f.br.x, R, cam.lx, cam.cx, DepthModel::Thesis)
             : silhouetteDepth(f.bl, f.br, R, cam, cfg_.camera_pitch, cfg_.camera_roll);
  f.depth_tl = top.left;
  f.depth_br = bot.right;
  if (cfg_.depth_model == DepthModel::Thesis) {
    f.depth = silhouetteDepth(f.tl.x, f.br.x, R, cam.lx, cam.cx, DepthModel::Thesis).left;  // (3.2)
  } else {
    f.depth = 0.5 * (f.depth_tl + f.depth_br);
  }
}

Detection Detector::detect(const cv::Mat& grey8) {
  Detection out;
  if (grey8.empty()) {
    out.status = DetectStatus::BadInput;
    out.message = "empty image";
    return out;
  }
  if (grey8.type() != CV_8UC1) {
    out.status = DetectStatus::BadInput;
    out.message =
        "image type must be 8-bit single channel (CV_8UC1), got " + cv::typeToString(grey8.type());
    return out;
  }
  if (grey8.cols < 16 || grey8.rows < 16) {
    out.status = DetectStatus::BadInput;
    out.message = "image too small (" + std::to_string(grey8.cols) + "x" +
                  std::to_string(grey8.rows) + ", need at least 16x16)";
    return out;
  }
  cam_ = cfg_.camera;
  if (cfg_.camera.width > 0 && cfg_.camera.width != grey8.cols) {
    // camera model given at another resolution: scale it to this image
    const double s = double(grey8.cols) / cfg_.camera.width;
    cam_.lx *= s, cam_.ly *= s;
    cam_.cx = (cam_.cx + 0.5) * s - 0.5;
    cam_.cy = (cam_.cy + 0.5) * s - 0.5;
  }
  scale_ = 1.0;
  if (cfg_.mode == Mode::Thesis && grey8.cols > cfg_.thesis_width) {
    scale_ = double(grey8.cols) / cfg_.thesis_width;
    const int h = std::max(16, static_cast<int>(std::lround(grey8.rows / scale_)));
    cv::resize(grey8, small_, cv::Size(cfg_.thesis_width, h), 0, 0, cv::INTER_AREA);
    grey_ = small_;
    cam_.lx /= scale_, cam_.ly /= scale_;
    cam_.cx = (cam_.cx + 0.5) / scale_ - 0.5;
    cam_.cy = (cam_.cy + 0.5) / scale_ - 0.5;
  } else {
    grey_ = grey8;
  }
  tile_ = std::max(2, static_cast<int>(std::lround(cfg_.tile_size / scale_)));
  binarise(grey_);
  contrast_ = cfg_.min_contrast;
  far_hits_.clear();
  near_hits_.clear();
  scanColumns(far_hits_, near_hits_);
  findFar(far_hits_, out);
  // With the far features found, the bar lies between the far box's silhouettes (its left side
  // tl-bl and right side tr-br, at the bar's row): beside the can a background as dark as the
  // bar (a wall in shadow) reads as the bar too and carries its columns, and then its refined
  // ends, past the limb. Hits beyond the sides by 2 scan steps and 2 px are not the bar's, and
  // a bar whose corners end up beyond them by 4 % of the box's width more (the far corners' own
  // error) is not the can's.
  const Features& f = out.far;
  bool sides = f.found && f.has_tr && f.has_bl;
  const double m = 2 * std::max(1, cfg_.scan_step) + 2, m_corner = m + 0.04 * (f.br.x - f.tl.x);
  auto outside = [&](cv::Point2d p, double by) {  // (in the ideal image: the sides are straight)
    return p.x < xAtRow(f.tl, f.bl, p.y) - by || p.x > xAtRow(f.tr, f.br, p.y) + by;
  };
  if (sides)
    std::erase_if(near_hits_, [&](const ColumnHit& h) {
      return outside(ideal({double(h.x), 0.5 * (h.edges[0] + h.edges[1])}), m);
    });
  findNear(near_hits_, out);
  auto nearOutside = [&] {
    return sides && out.near.found &&
           (outside(out.near.tl, m_corner) || outside(out.near.br, m_corner) ||
            (out.near.has_tr && outside(out.near.tr, m_corner)) ||
            (out.near.has_bl && outside(out.near.bl, m_corner)));
  };
  if (nearOutside()) out.near = Features{};
  // Where the bar was found, the whole pattern is in view when its bands above and below the
  // bar (at the bar's scale) lie inside the image: the far pattern is looked for again then too
  // (the own renders' side light, 0.3-0.5 m: the bar read, the far pattern not in the first
  // look).
  auto patternInView = [&] {
    const Features& n = out.near;
    const TargetSpec* sp = cfg_.family.find(n.id);
    if (!n.found || !sp) return false;
    const double px_per_m = (n.br.y - n.tl.y) / sp->bands[2];
    return n.tl.y - (sp->bands[0] + sp->bands[1]) * px_per_m >= 0 &&
           n.br.y + (sp->bands[3] + sp->bands[4]) * px_per_m <= grey_.rows - 1;
  };
  if (cfg_.second_look && !out.far.found && (!out.near.found || patternInView()) &&
      cfg_.threshold == Threshold::Adaptive) {
    // Nothing found (or the bar alone): a second look for the far pattern with the column
    // neighbourhood first (thresholdTiles), for a can lit from one side, and with half the
    // contrast (the shaded half of a can lit from the side, ambient 0.1-0.25, is white 25-35
    // over black 8-10; not below the image's noise, 8 x its median step). Near codes are read
    // only in the first (their stripes run across the light's gradient). A second look is a
    // second chance for a texture to read as the code: it must read it within one tolerance,
    // the code's and the aspect's errors together (confidence >= 0.5). The window shows the
    // binary image the features came from. The first two passes scan only the columns near the
    // first look's far hits (the lit half read the code there): each hit's column, out to 1.5
    // widths of the can its height gives, each side; the last (each column's valleys) scans
    // every column.
    const int step = std::max(1, cfg_.scan_step);
    second_cols_.assign((grey_.cols + step - 1) / step, 0);
    for (const ColumnHit& h : far_hits_) {
      const double w = (h.edges[5] - h.edges[0]) *
                       cfg_.family.targets[size_t(h.family_index)].aspect() * cam_.lx / cam_.ly;
      const int reach = static_cast<int>(std::lround(1.5 * w)) + 8;
      const int k0 = std::max(0, (h.x - reach) / step);
      const int k1 = std::min(int(second_cols_.size()) - 1, (h.x + reach) / step);
      std::fill(second_cols_.begin() + k0, second_cols_.begin() + k1 + 1, 1);
    }
    const bool hits = !far_hits_.empty();
    std::swap(bin_, bin_first_);
    contrast_ = min_contrast_ = std::max(cfg_.min_contrast / 2, noise_contrast_);
    // Where the first look's columns read the code: the tiles' column neighbourhoods first,
    // then (still nothing) each pixel's own column (thresholdColumns); then, over the whole
    // image, each column's valleys (thresholdEdges).
    for (int pass = hits ? 0 : 2; pass < 3 && !out.far.found; ++pass) {
      if (pass == 0) thresholdTiles(grey_, true);
      if (pass == 1) thresholdColumns(grey_, second_cols_);
      if (pass == 2) thresholdEdges(grey_);
      far_hits_.clear();
      near_hits_.clear();
      scanColumns(far_hits_, near_hits_, pass < 2 ? &second_cols_ : nullptr);
      findFar(far_hits_, out);
      if (out.far.found && out.far.confidence < 0.5) out.far = Features{};
    }
    if (!out.far.found) std::swap(bin_, bin_first_);
    sides = out.far.found && out.far.has_tr && out.far.has_bl;
    if (nearOutside()) out.near = Features{};
  }
  toInput(out.far);
  toInput(out.near);
  for (Candidate& c : out.candidates) {
    c.p.x = (c.p.x + 0.5) * scale_ - 0.5;
    c.p.y = (c.p.y + 0.5) * scale_ - 0.5;
  }
  out.found = out.far.found || out.near.found;
  const Features& used = out.far.found ? out.far : out.near;
  if (out.found) {
    out.id = used.id;
    out.depth_m = used.depth;
    out.confidence = used.confidence;
  }
  return out;
}

}  // namespace visgrasp::vision
