#include "sim/render.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <array>
#include <bit>
#include <cmath>
#include <cstring>
#include <limits>
#include <map>
#include <mutex>
#include <numbers>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>
#if defined(__SSE2__)
#include <emmintrin.h>
#endif

namespace visgrasp {

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

// What a ray hit.
enum : uint8_t { kSky, kFloor, kWall, kBox, kSide, kCap, kInside };

// One ray's result. Planes keep texture coordinates (in checker squares) for box filtering.
struct Sample {
  uint8_t id = kSky;
  float albedo = 0;       // planes: before the texture; side: the printed albedo
  float shade = 1;        // lighting factor
  float radiance = 0;     // albedo * shade (+ gloss) (planes: without the texture)
  float gloss = 0;        // side: the highlight's radiance (Gloss)
  double s = 0, t = 0;    // planes: texture coordinates; side: s = h
  double Ts = 0, Tt = 0;  // side: the hit's plan position (x, z) in {T}
  int face = -1;          // box: 6 * box index + face
  double phi = kNaN;      // side: the angle on the can (target_spec.h), once computed
};

// floor(x) for |x| < 2^51, exactly, without libm or a conversion (vectorises on any x86-64).
[[gnu::always_inline]] inline double floorSmall(double x) {
  constexpr double kRound = 6755399441055744.0;  // 1.5 * 2^52: (x + kRound) - kRound rounds x
  const double r = (x + kRound) - kRound;
  return r > x ? r - 1 : r;
}
// x mod 2 in [0, 2) for |x| < 1e12 (texture coordinates are clamped to that).
[[gnu::always_inline]] inline double mod2(double x) {
  return x - 2 * floorSmall(0.5 * x);
}
// Square wave of period 2 (+1 on [0,1)) and its integral (a triangle wave).
[[gnu::always_inline]] inline double squareWave(double x) {
  return mod2(x) < 1 ? 1.0 : -1.0;
}
inline double triangleWave(double x) {
  const double m = mod2(x);
  return m < 1 ? m : 2 - m;
}
constexpr double kMaxTexture = 1e12;  // texture coordinates beyond this are clamped
// Average of the square wave over [x0, x1].
inline double squareAverage(double x0, double x1) {
  const double w = x1 - x0;
  return w > 1e-9 ? (triangleWave(x1) - triangleWave(x0)) / w : squareWave(x0);
}

// atan2(y, x) within 2e-8 rad, without libm and with one division: reduced to |z| <= tan(pi/8)
// (atan r = pi/4 + atan((r - 1) / (r + 1))), then the Taylor series to z^15 (remainder below
// z^17 / 17 < 2e-8).
[[gnu::always_inline]] inline double roughAtan2(double y, double x) {
  constexpr double kPi = std::numbers::pi;
  const double ax = std::abs(x), ay = std::abs(y);
  const double hi = std::max(ax, ay), lo = std::min(ax, ay);
  const bool big = lo > 0.41421356237309503 * hi;  // r = lo / hi > tan(pi/8)
  const double z = (big ? lo - hi : lo) / (big ? lo + hi : hi > 0 ? hi : 1.0), q = z * z;
  double a =
      z * (1 + q * (-1.0 / 3 +
                    q * (1.0 / 5 +
                         q * (-1.0 / 7 +
                              q * (1.0 / 9 + q * (-1.0 / 11 + q * (1.0 / 13 - q * (1.0 / 15))))))));
  a = big ? a + kPi / 4 : a;  // selects, not branches: rows of rays vectorise
  a = ay > ax ? kPi / 2 - a : a;
  a = x < 0 ? kPi - a : a;
  return y < 0 ? -a : a;
}

// Inverse of the standard normal CDF (Acklam's rational approximation, one Halley step).
double normalQuantile(double p) {
  static const double a[] = {-3.969683028665376e+01, 2.209460984245205e+02,  -2.759285104469687e+02,
                             1.383577518672690e+02,  -3.066479806614716e+01, 2.506628277459239e+00};
  static const double b[] = {-5.447609879822406e+01, 1.615858368580409e+02, -1.556989798598866e+02,
                             6.680131188771972e+01, -1.328068155288572e+01};
  static const double c[] = {-7.784894002430293e-03, -3.223964580411365e-01, -2.400758277161838e+00,
                             -2.549732539343734e+00, 4.374664141464968e+00,  2.938163982698783e+00};
  static const double d[] = {7.784695709041462e-03, 3.224671290700398e-01, 2.445134137142996e+00,
                             3.754408661907416e+00};
  double x;
  if (p < 0.02425) {
    const double q = std::sqrt(-2 * std::log(p));
    x = (((((c[0] * q + c[1]) * q + c[2]) * q + c[3]) * q + c[4]) * q + c[5]) /
        ((((d[0] * q + d[1]) * q + d[2]) * q + d[3]) * q + 1);
  } else if (p > 1 - 0.02425) {
    const double q = std::sqrt(-2 * std::log(1 - p));
    x = -(((((c[0] * q + c[1]) * q + c[2]) * q + c[3]) * q + c[4]) * q + c[5]) /
        ((((d[0] * q + d[1]) * q + d[2]) * q + d[3]) * q + 1);
  } else {
    const double q = p - 0.5, r = q * q;
    x = (((((a[0] * r + a[1]) * r + a[2]) * r + a[3]) * r + a[4]) * r + a[5]) * q /
        (((((b[0] * r + b[1]) * r + b[2]) * r + b[3]) * r + b[4]) * r + 1);
  }
  const double e = 0.5 * std::erfc(-x / std::numbers::sqrt2) - p;
  const double u = e * std::sqrt(2 * std::numbers::pi) * std::exp(0.5 * x * x);
  return x - u / (1 + 0.5 * x * u);
}

// 2^16 equiprobable standard normal values: one 16-bit draw gives one Gaussian sample.
const std::array<float, 65536>& gaussianTable() {
  static const std::array<float, 65536> table = [] {
    std::array<float, 65536> t{};
    for (int k = 0; k < 65536; ++k) t[k] = float(normalQuantile((k + 0.5) / 65536.0));
    return t;
  }();
  return table;
}

// Image-space bounding box of pixels (inclusive corner indices) where something may appear.
struct Range {
  int i0 = 1, i1 = 0, j0 = 1, j1 = 0;  // empty by default
  std::vector<int> row_i0, row_i1;     // per corner row j0..j1, tighter (empty: i0..i1)
  bool contains(int i, int j) const { return i >= i0 && i <= i1 && j >= j0 && j <= j1; }
  // The corners [a, b] of row j that may see the object (a > b: none).
  void span(int j, int& a, int& b) const {
    a = 1, b = 0;
    if (j < j0 || j > j1) return;
    a = row_i0.empty() ? i0 : row_i0[j - j0];
    b = row_i1.empty() ? i1 : row_i1[j - j0];
  }
};

// Per-row spans of a convex polygon's image (the corners within 2 px of it) on rows r.j0..r.j1.
void polygonSpans(const std::vector<Eigen::Vector2d>& hull, int width, Range& r) {
  const size_t n = hull.size();
  for (int j = r.j0; j <= r.j1; ++j) {
    const double ya = j - 2.5, yb = j + 1.5;  // corner j sits at y = j - 0.5; 2 px either side
    double x0 = kInf, x1 = -kInf;
    for (size_t k = 0; k < n; ++k) {
      const Eigen::Vector2d &p = hull[k], &q = hull[(k + 1) % n];
      if (p.y() >= ya && p.y() <= yb) x0 = std::min(x0, p.x()), x1 = std::max(x1, p.x());
      for (double y : {ya, yb})
        if ((p.y() - y) * (q.y() - y) < 0) {
          const double x = p.x() + (y - p.y()) / (q.y() - p.y()) * (q.x() - p.x());
          x0 = std::min(x0, x);
          x1 = std::max(x1, x);
        }
    }
    const bool empty = !(x0 <= x1);
    r.row_i0.push_back(empty ? 1 : int(std::clamp(std::floor(x0 - 1.5), 0.0, double(width))));
    r.row_i1.push_back(empty ? 0 : int(std::clamp(std::ceil(x1 + 2.5), 0.0, double(width))));
  }
}

// Convex hull of points (Andrew's monotone chain), counter-clockwise.
std::vector<Eigen::Vector2d> convexHull(std::vector<Eigen::Vector2d> p) {
  std::sort(p.begin(), p.end(), [](const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
    return a.x() < b.x() || (a.x() == b.x() && a.y() < b.y());
  });
  auto cross = [](const Eigen::Vector2d& o, const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
    return (a.x() - o.x()) * (b.y() - o.y()) - (a.y() - o.y()) * (b.x() - o.x());
  };
  std::vector<Eigen::Vector2d> h(2 * p.size());
  size_t k = 0;
  for (size_t i = 0; i < p.size(); ++i) {
    while (k >= 2 && cross(h[k - 2], h[k - 1], p[i]) <= 0) --k;
    h[k++] = p[i];
  }
  for (size_t i = p.size() - 1, t = k + 1; i-- > 0;) {
    while (k >= t && cross(h[k - 2], h[k - 1], p[i]) <= 0) --k;
    h[k++] = p[i];
  }
  h.resize(k > 1 ? k - 1 : k);
  return h;
}

// The pixel corners near the image of a box: the projection of its part in front of the camera
// plane (the corners in front and the points where its edges cross z = kNear), 2 px margin.
Range projectBox(const Eigen::Vector3d& lo, const Eigen::Vector3d& hi, const Pose& cMw,
                 const CameraModel& cam) {
  constexpr double kNear = 1e-6;  // m
  std::array<Eigen::Vector3d, 8> pc;
  for (int k = 0; k < 8; ++k)
    pc[k] = cMw * Eigen::Vector3d(k & 1 ? hi.x() : lo.x(), k & 2 ? hi.y() : lo.y(),
                                  k & 4 ? hi.z() : lo.z());
  double u0 = kInf, u1 = -kInf, v0 = kInf, v1 = -kInf;
  auto add = [&](const Eigen::Vector3d& p) {
    const double u = cam.cx + cam.lx * p.x() / p.z(), v = cam.cy + cam.ly * p.y() / p.z();
    u0 = std::min(u0, u);
    u1 = std::max(u1, u);
    v0 = std::min(v0, v);
    v1 = std::max(v1, v);
  };
  for (int k = 0; k < 8; ++k) {
    if (pc[k].z() > kNear) add(pc[k]);
    for (int bit = 1; bit < 8; bit <<= 1) {  // the edges from corner k to a corner with that bit
      if (k & bit) continue;
      const Eigen::Vector3d &a = pc[k], &b = pc[k | bit];
      if ((a.z() > kNear) != (b.z() > kNear)) add(a + (kNear - a.z()) / (b.z() - a.z()) * (b - a));
    }
  }
  if (!(u0 <= u1) || !(v0 <= v1)) return Range{};  // wholly behind the camera
  if (u1 < -2 || u0 > cam.width + 1 || v1 < -2 || v0 > cam.height + 1) return Range{};
  // Corner (i, j) sits at pixel coordinates (i - 0.5, j - 0.5); keep a margin of 2 px.
  auto clampi = [](double x, int lo_i, int hi_i) {
    return int(std::clamp(x, double(lo_i), double(hi_i)));
  };
  Range r;
  r.i0 = clampi(std::floor(u0 - 1.5), 0, cam.width);
  r.i1 = clampi(std::ceil(u1 + 2.5), 0, cam.width);
  r.j0 = clampi(std::floor(v0 - 1.5), 0, cam.height);
  r.j1 = clampi(std::ceil(v1 + 2.5), 0, cam.height);
  // Wholly in front (not too near: bounded image): rows get the spans of the projected hull.
  if (std::all_of(pc.begin(), pc.end(), [](const Eigen::Vector3d& p) { return p.z() > 1e-3; })) {
    std::vector<Eigen::Vector2d> pts;
    for (const auto& p : pc)
      pts.emplace_back(cam.cx + cam.lx * p.x() / p.z(), cam.cy + cam.ly * p.y() / p.z());
    polygonSpans(convexHull(pts), cam.width, r);
  }
  return r;
}

// p[0..n) = v, in blocks of 8 that the compiler vectorises at -O2 (std::fill is not).
template <class T>
void fillRun(T* __restrict p, int n, T v) {
  int i = 0;
  for (; i + 8 <= n; i += 8)
    for (int q = 0; q < 8; ++q) p[i + q] = v;
  for (; i < n; ++i) p[i] = v;
}

// The per-frame constants of the ray cast as plain doubles, so that loops over rays vectorise (a
// local copy stays in registers). {T}: the target's frame (plan coordinates x, z).
struct RayFrame {
  double ox = 0, oy = 0, oz = 0;  // camera centre in {W}
  // Floor and wall. floor_num: floor_y - o.y with the camera above the floor, else +inf; wall:
  // unit normal and the camera's distance in front of it (+inf: no wall faces the camera).
  double floor_num = kInf;
  double wall_nx = 0, wall_ny = 0, wall_nz = 0, wall_side = kInf;
  double wall_tx = 0, wall_tz = 0;               // the wall's horizontal texture axis
  double inv_floor_tile = 1, inv_wall_tile = 1;  // texture coordinates per metre
  double floor_contrast = 0, wall_contrast = 0;
  float floor_rad = 0, wall_rad = 0, cap_rad = 0, sky_rad = 0;  // radiance before texture
  // The can.
  double cyaw = 1, syaw = 0;         // yaw of {T}
  double otx = 0, oty = 0, otz = 0;  // camera centre in {T}
  double cc = 0;                     // otx^2 + otz^2 - radius^2 (> 0: outside the cylinder)
  double half_h = 0, top = 0, bottom = 0, radius2 = 0, inv_radius = 1;  // y in {T} of lid, bottom
  double ambient = 1, diffuse = 0, lx = 0, ly = 0, lz = 0;  // light (its direction in {W})
  // Highlights on the side (Gloss): on when glossy; strength x diffuse and shininess of the
  // printed sheet (h in [paper_top, paper_bottom]) and of the aluminium.
  bool glossy = false;
  double paper_top = 0, paper_bottom = 0, print_ks = 0, print_n = 1, metal_ks = 0, metal_n = 1;
  double inv_period = 1, period = 1, half_white = 0;  // V3 stripes (angle)
  double stripes_from = 0, stripes_to = 0;            // h of the stripe rows
  // The print's albedo off the stripes: piece[k] between cut[k] and cut[k + 1] (NaN on the stripe
  // rows; cuts ascending, unused ones +inf).
  std::array<double, 12> cut{};
  std::array<double, 11> piece{};
};

// The floor and the wall along a ray (dX, dY, dZ): the distance to the nearer (+inf: neither)
// and which (kSky: neither; the floor wins a tie, as it is tested first).
struct PlaneHit {
  double t;
  int id;
};
[[gnu::always_inline]] inline double wallDot(const RayFrame& f, double dX, double dY, double dZ) {
  return (f.wall_nx * dX + f.wall_ny * dY) + f.wall_nz * dZ;
}
[[gnu::always_inline]] inline PlaneHit planeHit(const RayFrame& f, double dX, double dY,
                                                double dZ) {
  const double tf = dY > 0 ? f.floor_num / dY : kInf;
  const double nd = wallDot(f, dX, dY, dZ);
  const double tw = nd < 0 ? -f.wall_side / nd : kInf;
  return tw < tf ? PlaneHit{tw, kWall} : PlaneHit{tf, tf < kInf ? kFloor : kSky};
}
// Texture coordinates (in checker squares, clamped) where a ray meets the floor or the wall at
// distance t; the wall's texture axis is horizontal.
[[gnu::always_inline]] inline double texCoord(double x, double inv_tile) {
  return std::clamp(x * inv_tile, -kMaxTexture, kMaxTexture);
}
[[gnu::always_inline]] inline void floorCoords(const RayFrame& f, double t, double dX, double dZ,
                                               double& s, double& u) {
  s = texCoord(f.ox + t * dX, f.inv_floor_tile);
  u = texCoord(f.oz + t * dZ, f.inv_floor_tile);
}
[[gnu::always_inline]] inline void wallCoords(const RayFrame& f, double t, double dX, double dY,
                                              double dZ, double& s, double& u) {
  s = texCoord(f.wall_tx * (f.ox + t * dX) + f.wall_tz * (f.oz + t * dZ), f.inv_wall_tile);
  u = texCoord(f.oy + t * dY, f.inv_wall_tile);
}
// Point-sampled radiance of a checker texture (radiance before the texture, its contrast).
[[gnu::always_inline]] inline double checker(float radiance, double contrast, double s, double u) {
  return radiance * (1 + contrast * squareWave(s) * squareWave(u));
}

// A box as plain doubles: its faces relative to the camera (min - o, max - o per axis), where a
// ray parallel to a pair of faces enters their slab (-inf with the camera between them, +inf
// outside: it never does), and the radiance of each face (-x, +x, -y, +y, -z, +z).
struct BoxFrame {
  double lx = 0, ly = 0, lz = 0, hx = 0, hy = 0, hz = 0;  // scalars: loops over rays vectorise
  double px = 0, py = 0, pz = 0;
  double r0 = 0, r1 = 0, r2 = 0, r3 = 0, r4 = 0, r5 = 0;
  // The radiance of face f.
  [[gnu::always_inline]] double rad(double f) const {
    return f == 0 ? r0 : f == 1 ? r1 : f == 2 ? r2 : f == 3 ? r3 : f == 4 ? r4 : r5;
  }
};
// Where a ray enters a box: the distance (+inf if it misses, or if the camera is inside the box)
// and the face (0..5; a double, as the rest, so that loops over rays vectorise).
struct BoxHit {
  double t, face;
};
// One slab of the box test: the ray's distances to the planes lo and hi of axis a (inv: the
// inverse of its direction's component there; par: where it enters if parallel to them) narrow
// the stretch [enter, exit] of the ray inside the slabs so far; face: the one it enters through.
[[gnu::always_inline]] inline void slab(double lo, double hi, double par, double inv, int a,
                                        double& enter, double& exit, double& face) {
  const double t0 = lo * inv, t1 = hi * inv;
  const bool flip = t0 > t1;                      // entering through the max face (+axis normal)
  const bool parallel = !(std::abs(inv) < kInf);  // the direction's component is +-0
  const double tn = parallel ? par : flip ? t1 : t0, tx = parallel ? -par : flip ? t0 : t1;
  face = tn > enter ? (flip ? 2 * a + 1.0 : 2 * a + 0.0) : face;
  enter = tn > enter ? tn : enter;
  exit = tx < exit ? tx : exit;
}
// The box test of a ray (ix, iy, iz: its direction's componentwise inverse).
[[gnu::always_inline]] inline BoxHit boxEntry(const BoxFrame& b, double ix, double iy, double iz) {
  double enter = 0, exit = kInf, face = -1;
  slab(b.lx, b.hx, b.px, ix, 0, enter, exit, face);
  slab(b.ly, b.hy, b.py, iy, 1, enter, exit, face);
  slab(b.lz, b.hz, b.pz, iz, 2, enter, exit, face);
  const double t = face >= 0 ? enter : kInf;  // two selects: (a & b) ? : does not vectorise
  return {enter > exit ? kInf : t, face};
}

struct SideRay {
  bool meets;
  double t, y, px, pz;
};
[[gnu::always_inline]] inline SideRay sideRay(const RayFrame& f, double dX, double dY, double dZ) {
  const double dtx = f.cyaw * dX - f.syaw * dZ, dtz = f.syaw * dX + f.cyaw * dZ;  // d in {T}
  const double a = dtx * dtx + dtz * dtz, b = f.otx * dtx + f.otz * dtz;
  const double disc = b * b - a * f.cc;
  const bool meets = !(disc < 0) & !(b >= 0);
  const double t = meets ? (-b - std::sqrt(meets ? disc : 0.0)) / a : 0.0;
  return {meets, t, f.oty + t * dY, f.otx + t * dtx, f.otz + t * dtz};
}
// Where a ray meets the can's lid from above, within its radius: the distance, else +inf.
[[gnu::always_inline]] inline double lidHit(const RayFrame& f, double dX, double dY, double dZ) {
  const double dtx = f.cyaw * dX - f.syaw * dZ, dtz = f.syaw * dX + f.cyaw * dZ;  // d in {T}
  const double t = (f.top - f.oty) / dY;
  const double px = f.otx + t * dtx, pz = f.otz + t * dtz;
  return (f.oty < f.top) & (dY > 0) & (px * px + pz * pz <= f.radius2) ? t : kInf;
}
// Whether the y of a cylinder entry is on the can's side (between the lid and the bottom).
[[gnu::always_inline]] inline bool onSide(const RayFrame& f, double y) {
  return (y >= f.top) & (y <= f.bottom);
}
// True when neither the floor nor the wall is met along the ray before t (no division).
[[gnu::always_inline]] inline bool beforePlanes(const RayFrame& f, double dX, double dY, double dZ,
                                                double t) {
  const double nd = wallDot(f, dX, dY, dZ);
  return (!(dY > 0) | (t * dY < f.floor_num)) & (!(nd < 0) | (t * -nd < f.wall_side));
}
// Lighting of the can's side at plan point (px, pz) in {T}.
[[gnu::always_inline]] inline float sideShade(const RayFrame& f, double px, double pz) {
  const double nx = px * f.inv_radius, nz = pz * f.inv_radius;  // outward normal in {T}
  const double nwx = f.cyaw * nx + f.syaw * nz, nwz = -f.syaw * nx + f.cyaw * nz;  // to {W}
  const double l = nwx * f.lx + nwz * f.lz;
  return float(f.ambient + f.diffuse * (l > 0 ? l : 0.0));
}
// x^n for a whole number 0 <= n < 256 (a double), by squaring: branch-free, so rows vectorise.
[[gnu::always_inline]] inline double wholePower(double x, double n) {
  double r = 1;
#pragma GCC unroll 8
  for (int k = 0; k < 8; ++k) {
    const double half = floorSmall(0.5 * n);
    r = n - 2 * half > 0 ? r * x : r;
    x *= x;
    n = half;
  }
  return r;
}
// The highlight (Blinn-Phong) at the side's plan point (px, pz) in {T}, at height h, seen along
// the ray (dX, dY, dZ): strength x max(0, n.h)^shininess where the light is in front of the
// surface, the sheet's or the aluminium's by the height.
[[gnu::always_inline]] inline float sideGloss(const RayFrame& f, double px, double pz, double h,
                                              double dX, double dY, double dZ) {
  const double nx = px * f.inv_radius, nz = pz * f.inv_radius;
  const double nwx = f.cyaw * nx + f.syaw * nz, nwz = -f.syaw * nx + f.cyaw * nz;  // to {W}
  const double inv_d = 1 / std::sqrt((dX * dX + dY * dY) + dZ * dZ);
  const double hx = f.lx - dX * inv_d, hy = f.ly - dY * inv_d, hz = f.lz - dZ * inv_d;
  const double hh = (hx * hx + hy * hy) + hz * hz;
  const double c = (nwx * hx + nwz * hz) / std::sqrt(hh > 1e-300 ? hh : 1e-300);
  const bool paper = (h >= f.paper_top) & (h <= f.paper_bottom);
  const bool lit = (nwx * f.lx + nwz * f.lz > 0) & (c > 0);
  const double g = wholePower(c > 0 ? c : 0.0, paper ? f.print_n : f.metal_n);
  return float(lit ? (paper ? f.print_ks : f.metal_ks) * g : 0.0);
}
// The print's albedo at height h strictly between two cuts (NaN on a cut, on the stripe rows and
// off the can).
[[gnu::always_inline]] inline double pieceAlbedo(const RayFrame& f, double h) {
  // The cuts ascend, so h is above cut[0..c) and no other: the piece below h is piece[c - 1],
  // strictly between its cuts unless h is on cut[c] (the next one).
  double albedo = kNaN, next = f.cut[0];
#pragma GCC unroll 11
  for (size_t k = 0; k < f.piece.size(); ++k) {
    const bool above = h > f.cut[k];
    albedo = above ? f.piece[k] : albedo;
    next = above ? f.cut[k + 1] : next;
  }
  return h < next ? albedo : kNaN;
}
// Whether height h is on the stripe rows of V3 (as targetAlbedo's).
[[gnu::always_inline]] inline bool onStripes(const RayFrame& f, double h) {
  return (h >= f.stripes_from) & (h < f.stripes_to);
}
// The stripe rows' albedo from the stripe margin m: white inside a stripe, black between, NaN
// within 1e-6 rad of an edge (where the rough angle cannot tell).
[[gnu::always_inline]] inline double stripeAlbedo(double m) {
  return m < -1e-6 ? 1.0 : m > 1e-6 ? 0.0 : kNaN;
}

// How far (rad, roughly: roughAtan2) the angle of plan point (px, pz) is from the edge of the
// nearest V3 stripe, negative inside it.
[[gnu::always_inline]] inline double stripeMargin(const RayFrame& f, double px, double pz) {
  const double turns = roughAtan2(px, -pz) * f.inv_period;  // in stripe periods
  const double whole = double(int(turns)), down = whole > turns ? whole - 1 : whole;  // floor
  return std::abs(turns - down - 0.5) * f.period - f.half_white;
}

// The key of a corner on the can's side whose print has that albedo (Tracer::canStretch).
[[gnu::always_inline]] inline uint64_t sideKey(float albedo) {
  return kSide | uint64_t(std::bit_cast<uint32_t>(albedo)) << 3;
}

// One row of pixel corners: the full sample where a ray was traced, and every corner's key and
// plain value (Tracer::cornerKey).
struct CornerRow {
  std::vector<uint8_t> traced;  // full[i] holds corner i's sample
  std::vector<Sample> full;
  std::vector<uint64_t> what;  // what the corner's ray is tested against: box bits, can bit 32
  std::vector<uint64_t> key;
  std::vector<float> value;
  int lo = 0, hi = -1;  // what is zero outside [lo, hi]
  // Tracer::canStretch's side geometry per corner: height, stripe margin, plan point, distance.
  std::vector<double> h, margin, px, pz, t, albedo;
  std::vector<float> shade, gloss;
  // n corners, what all zero (kept, with the vectors' memory, while n is).
  void resize(int n) {
    if (what.size() == size_t(n)) return;
    traced.assign(size_t(n), 0);
    full.resize(size_t(n));
    what.assign(size_t(n), 0);
    lo = 0, hi = -1;
    key.resize(size_t(n));
    value.resize(size_t(n));
    shade.resize(size_t(n));
    gloss.resize(size_t(n));
    for (auto* v : {&h, &margin, &px, &pz, &t, &albedo}) v->resize(size_t(n));
  }
};

// The can's side seen by the corners [a, b) of a row (rays (base + x dx) + y dy, x = i - 0.5,
// summed as Tracer::ray sums them): row.t (the distance, -1 where the side is not what the ray
// meets first among the side, the floor and the wall), h, px, pz, shade, the print's albedo (NaN
// where only Tracer::sideAlbedo can tell: on a cut, or within 1e-6 rad of a stripe's edge), and
// the stripe margin where the row reaches the stripe rows (Tracer::sideAlbedo's rule), and the
// corners' keys and values as Tracer::canStretch gives a side corner's (sideKey). Branch-free
// loops, vectorised, compiled for AVX-512, AVX2 and baseline x86-64 (chosen at load time); plain
// IEEE arithmetic (no contraction), so every version gives trace()'s values.
[[gnu::target_clones("avx512f", "avx2", "default")]] void sideRow(const RayFrame& frame,
                                                                  const double* base,
                                                                  const double* dx,
                                                                  const double* dy, double y, int a,
                                                                  int b, CornerRow& row) {
  const RayFrame f = frame;  // in registers
  double *__restrict H = row.h.data(), *__restrict PX = row.px.data(),
         *__restrict PZ = row.pz.data(), *__restrict T = row.t.data(),
         *__restrict A = row.albedo.data();
  float* __restrict S = row.shade.data();
  const double bx = base[0], by = base[1], bz = base[2], ax = dx[0], ay = dx[1], az = dx[2],
               cx = dy[0], cy = dy[1], cz = dy[2];
  int stripes = 0;
#pragma omp simd reduction(| : stripes)
  for (int i = a; i < b; ++i) {
    const double x = i - 0.5;
    const double dX = (bx + x * ax) + y * cx, dY = (by + x * ay) + y * cy,
                 dZ = (bz + x * az) + y * cz;
    const SideRay r = sideRay(f, dX, dY, dZ);
    T[i] = r.meets & onSide(f, r.y) & beforePlanes(f, dX, dY, dZ, r.t) ? r.t : -1.0;
    H[i] = r.y + f.half_h;
    PX[i] = r.px;
    PZ[i] = r.pz;
    S[i] = sideShade(f, r.px, r.pz);
    A[i] = pieceAlbedo(f, H[i]);
    stripes |= int(onStripes(f, H[i]));
  }
  if (stripes) {  // the margin is only read on the stripe rows
    double* __restrict M = row.margin.data();
#pragma omp simd
    for (int i = a; i < b; ++i) {
      M[i] = stripeMargin(f, PX[i], PZ[i]);
      A[i] = onStripes(f, H[i]) ? stripeAlbedo(M[i]) : A[i];
    }
  }
  uint64_t* __restrict K = row.key.data();
  float* __restrict V = row.value.data();
#pragma omp simd
  for (int i = a; i < b; ++i) {
    const float albedo = float(A[i]);
    K[i] = sideKey(albedo);
    V[i] = albedo * S[i];
  }
  if (f.glossy) {
    float* __restrict G = row.gloss.data();
#pragma omp simd
    for (int i = a; i < b; ++i) {
      const double x = i - 0.5;
      const double dX = (bx + x * ax) + y * cx, dY = (by + x * ay) + y * cy,
                   dZ = (bz + x * az) + y * cz;
      G[i] = sideGloss(f, PX[i], PZ[i], H[i], dX, dY, dZ);
      V[i] += G[i];
    }
  }
}

// The supersamples of edge pixels cast together: up to kPixels pixels of a row that test the
// same boxes (and the can, or not), their rays (the pixel pattern's, in its order), what each ray
// meets first and its point-sampled radiance (the planes' checker texture at the hit).
struct RayBatch {
  static constexpr int kPixels = 16;
  int pixels = 0, rays = 0;
  uint32_t boxes = 0;
  bool with_can = false;
  std::array<int, kPixels> column{};
  // Per ray: direction, its inverse, distance to the nearest plane or box, what it meets
  // (kSky...), a box's radiance, on the can's side h, plan point, shade, albedo and stripe
  // margin, and the radiance.
  std::vector<double> dX, dY, dZ, iX, iY, iZ, t, id, box_rad, h, px, pz, shade, albedo, margin,
      gloss, value;
  // Room for kPixels pixels of per_pixel rays (kept while per_pixel is).
  void resize(size_t per_pixel) {
    for (auto* v : {&dX, &dY, &dZ, &iX, &iY, &iZ, &t, &id, &box_rad, &h, &px, &pz, &shade, &albedo,
                    &margin, &gloss, &value})
      v->resize(kPixels * per_pixel);
  }
};

// What the rays of batch b see (Tracer::trace's tests in the same order) and their radiance, the
// camera inside the can or not: branch-free loops over the rays, vectorised and cloned as sideRow
// is. Side rays whose albedo only Tracer::sideAlbedo can tell get NaN albedo and value.
[[gnu::target_clones("avx512f", "avx2", "default")]] void castBatch(const RayFrame& frame,
                                                                    const BoxFrame* box_frames,
                                                                    bool inside_can, RayBatch& b) {
  const RayFrame f = frame;  // in registers
  const int n = b.rays;
  const double* __restrict X = b.dX.data(), * __restrict Y = b.dY.data(), * __restrict Z = b.dZ.data();
  double* __restrict T = b.t.data(), * __restrict ID = b.id.data(), * __restrict R = b.box_rad.data();
#pragma omp simd
  for (int i = 0; i < n; ++i) {
    const PlaneHit p = planeHit(f, X[i], Y[i], Z[i]);
    T[i] = p.t;
    ID[i] = p.id;
  }
  if (b.boxes) {
    double* __restrict IX = b.iX.data(), * __restrict IY = b.iY.data(), * __restrict IZ = b.iZ.data();
#pragma omp simd
    for (int i = 0; i < n; ++i) {
      IX[i] = 1 / X[i];
      IY[i] = 1 / Y[i];
      IZ[i] = 1 / Z[i];
    }
    for (uint32_t rest = b.boxes; rest; rest &= rest - 1) {
      const BoxFrame& bx = box_frames[std::countr_zero(rest)];
#pragma omp simd
      for (int i = 0; i < n; ++i) {
        const BoxHit e = boxEntry(bx, IX[i], IY[i], IZ[i]);
        const double t = e.t, face = e.face;
        const double rad = bx.rad(face);
        const bool hit = t < T[i];
        T[i] = hit ? t : T[i];
        ID[i] = hit ? double(kBox) : ID[i];
        R[i] = hit ? rad : R[i];
      }
    }
  }
  double *__restrict H = b.h.data(), *__restrict PX = b.px.data(), *__restrict PZ = b.pz.data(),
         *__restrict S = b.shade.data(), *__restrict A = b.albedo.data();
  if (b.with_can && inside_can) {
    std::fill(ID, ID + n, double(kInside));
  } else if (b.with_can) {
    int stripes = 0;
#pragma omp simd reduction(| : stripes)
    for (int i = 0; i < n; ++i) {
      const SideRay r = sideRay(f, X[i], Y[i], Z[i]);  // as Tracer::canHit
      const bool outside = f.cc > 0, ahead = r.meets & (r.t < T[i]);
      const bool side = outside & ahead & onSide(f, r.y);
      const bool lid_seen = (!outside) | (ahead & !side & !(r.y > f.top));
      const bool cap = !side & lid_seen & (lidHit(f, X[i], Y[i], Z[i]) < T[i]);
      ID[i] = side ? double(kSide) : cap ? double(kCap) : ID[i];
      H[i] = r.y + f.half_h;
      PX[i] = r.px;
      PZ[i] = r.pz;
      S[i] = sideShade(f, r.px, r.pz);
      A[i] = pieceAlbedo(f, H[i]);
      stripes |= int(side & onStripes(f, H[i]));
    }
    if (stripes) {
      double* __restrict M = b.margin.data();
#pragma omp simd
      for (int i = 0; i < n; ++i) {
        M[i] = stripeMargin(f, PX[i], PZ[i]);
        A[i] = onStripes(f, H[i]) ? stripeAlbedo(M[i]) : A[i];
      }
    }
  }
  double* __restrict G = b.gloss.data();
  if (f.glossy && b.with_can && !inside_can) {
#pragma omp simd
    for (int i = 0; i < n; ++i) G[i] = sideGloss(f, PX[i], PZ[i], H[i], X[i], Y[i], Z[i]);
  } else {
    std::fill(G, G + n, 0.0);
  }
  double* __restrict V = b.value.data();
#pragma omp simd
  for (int i = 0; i < n; ++i) {
    double s, u, sw, uw;
    floorCoords(f, T[i], X[i], Z[i], s, u);
    wallCoords(f, T[i], X[i], Y[i], Z[i], sw, uw);
    const double id = ID[i];
    const double side = double(float(A[i]) * float(S[i]) + float(G[i]));  // as a Sample's
    V[i] = id == double(kFloor)  ? checker(f.floor_rad, f.floor_contrast, s, u)
           : id == double(kWall) ? checker(f.wall_rad, f.wall_contrast, sw, uw)
           : id == double(kBox)  ? R[i]
           : id == double(kSide) ? side
           : id == double(kCap)  ? double(f.cap_rad)
           : id == double(kSky)  ? double(f.sky_rad)
                                 : 0.0;  // inside the can
  }
}

// Per-frame constants and the ray cast itself. Rays: d_w(x, y) = base + x * dx + y * dy.
class Tracer {
 public:
  // aa: the edge pixels' samples per side (their photo texture is filtered over 1/aa px).
  Tracer(const RenderScene& sc, const CameraModel& cam, const Pose& wMc, int aa)
      : sc_(sc), spec_(sc.target), o_(wMc.t) {
    dx_ = wMc.R.col(0) / cam.lx;
    dy_ = wMc.R.col(1) / cam.ly;
    base_ = wMc.R.col(2) - cam.cx * dx_ - cam.cy * dy_;
    const Eigen::Vector3d l = sc.light.towards_light_w.normalized();
    auto lambert = [&](const Eigen::Vector3d& n) {
      return float(sc.light.ambient + sc.light.diffuse * std::max(0.0, n.dot(l)));
    };
    RayFrame& f = frame_;
    f.ox = o_.x(), f.oy = o_.y(), f.oz = o_.z();
    // Floor and wall.
    cap_shade_ = lambert({0, -1, 0});  // the lid faces up, as the floor
    f.floor_rad = float(sc.floor.albedo) * cap_shade_;
    f.floor_num = o_.y() < sc.floor_y ? sc.floor_y - o_.y() : kInf;
    f.inv_floor_tile = 1.0 / sc.floor.tile, f.floor_contrast = sc.floor.contrast;
    // A photo: texture coordinates in its texels, the checker's contrast off (castBatch's
    // point samples are then the plain radiance, which cast() multiplies by the photo).
    floor_photo_ = sc.floor.photo.get(), wall_photo_ = sc.wall.look.photo.get();
    if (floor_photo_)
      f.inv_floor_tile = floor_photo_->width() / sc.floor.photo_width, f.floor_contrast = 0;
    Eigen::Vector3d wall_n = Eigen::Vector3d::Zero();
    double wall_side = 0;
    float wall_shade = 1;
    if (sc.wall.enabled) {
      wall_n = sc.wall.normal_w.normalized();
      wall_side = wall_n.dot(o_ - sc.wall.point_w);
      wall_shade = lambert(wall_n);
    }
    f.wall_nx = wall_n.x(), f.wall_ny = wall_n.y(), f.wall_nz = wall_n.z();
    f.wall_side = wall_side > 0 ? wall_side : kInf;
    f.wall_tx = wall_n.z(), f.wall_tz = -wall_n.x();
    f.wall_rad = float(sc.wall.look.albedo) * wall_shade;
    f.inv_wall_tile = 1.0 / sc.wall.look.tile, f.wall_contrast = sc.wall.look.contrast;
    if (wall_photo_)
      f.inv_wall_tile = wall_photo_->width() / sc.wall.look.photo_width, f.wall_contrast = 0;
    sample_size_ = 1.0 / (cam.lx * std::max(aa, 1));
    f.cap_rad = float(sc.cap_albedo) * cap_shade_, f.sky_rad = float(sc.background_albedo);
    // The can, in its frame {T}: rotation about y by the yaw.
    f.cyaw = std::cos(sc.placement.yaw);
    f.syaw = std::sin(sc.placement.yaw);
    const Eigen::Vector3d rel = o_ - sc.placement.center_w;
    f.otx = f.cyaw * rel.x() - f.syaw * rel.z(), f.oty = rel.y();
    f.otz = f.syaw * rel.x() + f.cyaw * rel.z();
    const double radius = spec_.radius();
    f.radius2 = radius * radius, f.inv_radius = 1 / radius;
    f.half_h = 0.5 * spec_.patternHeight();
    f.top = -f.half_h - spec_.pattern_top;  // y in {T}
    f.bottom = f.top + spec_.can_height;
    f.cc = f.otx * f.otx + f.otz * f.otz - radius * radius;
    inside_can_ = f.cc <= 0 && f.oty >= f.top && f.oty <= f.bottom;
    f.ambient = sc.light.ambient, f.diffuse = sc.light.diffuse;
    f.lx = l.x(), f.ly = l.y(), f.lz = l.z();
    f.glossy = (sc.metal_gloss.strength > 0 || sc.print_gloss.strength > 0) && sc.light.diffuse > 0;
    f.paper_top = -spec_.quiet, f.paper_bottom = spec_.patternHeight() + spec_.quiet;
    f.print_ks = sc.light.diffuse * sc.print_gloss.strength;
    f.print_n = std::clamp(sc.print_gloss.shininess, 1, 255);
    f.metal_ks = sc.light.diffuse * sc.metal_gloss.strength;
    f.metal_n = std::clamp(sc.metal_gloss.shininess, 1, 255);
    // The print: the stripes, and the heights where its albedo changes (as targetAlbedoBox cuts)
    // with the albedo between them off the stripes (NaN on the stripe rows).
    f.period = 2 * std::numbers::pi / spec_.stripe_count;  // as inStripe
    f.inv_period = 1 / f.period;
    f.half_white = 0.5 * spec_.stripe_white_fraction * f.period;
    f.stripes_from = spec_.bandTop(2) + spec_.stripe_margin;  // as targetAlbedo's stripe rows
    f.stripes_to = spec_.bandBottom(2) - spec_.stripe_margin;
    const double stripe_top = f.stripes_from - 1e-9, stripe_bottom = f.stripes_to + 1e-9;
    cuts_ = albedoBreakpoints(spec_);
    h_cuts_.assign(cuts_.begin(), cuts_.end());
    h_cuts_.erase(std::unique(h_cuts_.begin(), h_cuts_.end()), h_cuts_.end());
    for (size_t k = 0; k + 1 < h_cuts_.size(); ++k) {
      const double mid = 0.5 * (h_cuts_[k] + h_cuts_[k + 1]);
      h_albedo_.push_back(
          mid >= stripe_top && mid <= stripe_bottom ? kNaN : targetAlbedo(spec_, mid, 0.0));
    }
    f.cut.fill(kInf);
    f.piece.fill(kNaN);
    for (size_t k = 0; k < h_cuts_.size() && k < f.cut.size(); ++k) f.cut[k] = h_cuts_[k];
    for (size_t k = 0; k < h_albedo_.size() && k < f.piece.size(); ++k) f.piece[k] = h_albedo_[k];
    // The boxes.
    for (size_t k = 0; k < sc.boxes.size(); ++k) {
      std::array<float, 6> shades;  // faces -x, +x, -y, +y, -z, +z
      for (int a = 0; a < 3; ++a)
        for (int sgn = 0; sgn < 2; ++sgn) {
          Eigen::Vector3d n = Eigen::Vector3d::Zero();
          n[a] = sgn ? 1.0 : -1.0;
          shades[2 * a + sgn] = lambert(n);
        }
      BoxFrame& bf = box_frames_.emplace_back();
      const Eigen::Vector3d lo = sc.boxes[k].min_w - o_, hi = sc.boxes[k].max_w - o_;
      bf.lx = lo.x(), bf.ly = lo.y(), bf.lz = lo.z(), bf.hx = hi.x(), bf.hy = hi.y(),
      bf.hz = hi.z();
      auto parallel = [](double l, double h) { return l > 0 || h < 0 ? kInf : -kInf; };
      bf.px = parallel(bf.lx, bf.hx), bf.py = parallel(bf.ly, bf.hy),
      bf.pz = parallel(bf.lz, bf.hz);
      const float albedo = float(sc.boxes[k].albedo);
      bf.r0 = albedo * shades[0], bf.r1 = albedo * shades[1], bf.r2 = albedo * shades[2];
      bf.r3 = albedo * shades[3], bf.r4 = albedo * shades[4], bf.r5 = albedo * shades[5];
    }
    // Image regions where the can and the boxes may appear.
    const Pose cMw = wMc.inverse();
    const Eigen::Vector3d& c = sc.placement.center_w;
    const Eigen::Vector3d can_lo(c.x() - radius, c.y() + f.top, c.z() - radius);
    const Eigen::Vector3d can_hi(c.x() + radius, c.y() + f.bottom, c.z() + radius);
    can_range_ = projectBox(can_lo, can_hi, cMw, cam);
    for (const auto& b : sc.boxes) box_ranges_.push_back(projectBox(b.min_w, b.max_w, cMw, cam));
    // The boxes that may stand between the camera and the can's side: not those with the camera
    // and the can's whole bounding box beyond one of their faces (a table the can stands on,
    // seen from above, and its legs).
    for (size_t k = 0; k < sc.boxes.size() && k < 32; ++k) {
      const BoxSpec& bx = sc.boxes[k];
      bool apart = false;
      for (int a = 0; a < 3; ++a)
        apart = apart || (o_[a] < bx.min_w[a] && can_hi[a] <= bx.min_w[a]) ||
                (o_[a] > bx.max_w[a] && can_lo[a] >= bx.max_w[a]);
      if (!apart) side_boxes_ |= uint32_t(1) << k;
    }
  }

  Eigen::Vector3d ray(double x, double y) const { return base_ + x * dx_ + y * dy_; }

  // Narrows the corners [a, b] of corner row j that may see the can to those (2 corners of
  // margin) whose rays meet its infinite cylinder: the discriminant of canHit is a quadratic in
  // the column, b(x)^2 - cc a(x) = A x^2 + B x + C; left as is unless A < 0 and it has roots.
  void canColumns(int j, int& a, int& b) const {
    const RayFrame& f = frame_;
    if (!(f.cc > 0) || a > b) return;
    const Eigen::Vector3d r0 = base_ + (j - 0.5) * dy_;  // ray(x, j - 0.5) = r0 + x dx
    const double p0 = f.cyaw * r0.x() - f.syaw * r0.z(), p1 = f.cyaw * dx_.x() - f.syaw * dx_.z();
    const double q0 = f.syaw * r0.x() + f.cyaw * r0.z(), q1 = f.syaw * dx_.x() + f.cyaw * dx_.z();
    const double b0 = f.otx * p0 + f.otz * q0, b1 = f.otx * p1 + f.otz * q1;
    const double A = b1 * b1 - f.cc * (p1 * p1 + q1 * q1);
    const double B = 2 * (b0 * b1 - f.cc * (p0 * p1 + q0 * q1));
    const double C = b0 * b0 - f.cc * (p0 * p0 + q0 * q0);
    const double D = B * B - 4 * A * C;
    if (!(A < 0) || !(D >= 0)) return;
    const double r = std::sqrt(D), x0 = (-B + r) / (2 * A), x1 = (-B - r) / (2 * A);  // x0 <= x1
    // Corner i sits at x = i - 0.5.
    a = std::max(a, int(std::clamp(std::floor(x0 + 0.5) - 2, -1.0, 1e8)));
    b = std::min(b, int(std::clamp(std::ceil(x1 + 0.5) + 2, -1.0, 1e8)));
  }
  const Range& canRange() const { return can_range_; }
  const std::vector<Range>& boxRanges() const { return box_ranges_; }

  // Casts one ray (d need not be unit length), testing the can if asked and the boxes whose bit
  // is set in `boxes`.
  Sample trace(const Eigen::Vector3d& d, bool test_can, uint32_t boxes) const {
    const PlaneHit plane = planeHit(frame_, d.x(), d.y(), d.z());
    double best = plane.t;
    int box_face = -1;
    if (boxes) {
      const double ix = 1 / d.x(), iy = 1 / d.y(), iz = 1 / d.z();
      for (uint32_t rest = boxes; rest; rest &= rest - 1) {
        const int k = std::countr_zero(rest);
        const BoxHit e = boxEntry(box_frames_[size_t(k)], ix, iy, iz);
        if (e.t < best) {
          best = e.t;
          box_face = k * 6 + int(e.face);
        }
      }
    }
    Sample s;
    if (test_can) {
      if (inside_can_) {
        s.id = kInside;
        s.albedo = 0;
        s.shade = 0;
        return s;
      }
      if (canHit(d, best, s)) {
        s.radiance = s.albedo * s.shade + s.gloss;
        return s;
      }
    }
    if (box_face < 0) return planeSample(plane, d.x(), d.y(), d.z());
    s.id = kBox;
    s.face = box_face;
    s.albedo = float(sc_.boxes[size_t(box_face / 6)].albedo);
    s.radiance = float(box_frames_[size_t(box_face / 6)].rad(box_face % 6));
    return s;
  }

  // The sample of a ray (dX, dY, dZ) whose first hit is the plane hit p.
  Sample planeSample(const PlaneHit& p, double dX, double dY, double dZ) const {
    Sample s;
    s.id = uint8_t(p.id);
    if (p.id == kFloor) {
      s.albedo = float(sc_.floor.albedo);
      s.radiance = frame_.floor_rad;
      floorCoords(frame_, p.t, dX, dZ, s.s, s.t);
    } else if (p.id == kWall) {
      s.albedo = float(sc_.wall.look.albedo);
      s.radiance = frame_.wall_rad;
      wallCoords(frame_, p.t, dX, dY, dZ, s.s, s.t);
    } else {
      s.albedo = s.radiance = frame_.sky_rad;
    }
    return s;
  }

  // Adds pixel (i, j)'s rays to batch b (b.boxes and b.with_can set by the caller).
  void addPixel(const std::vector<Eigen::Vector2d>& pattern, int i, int j, RayBatch& b) const {
    b.column[size_t(b.pixels++)] = i;
    for (const auto& off : pattern) {
      const Eigen::Vector3d d = ray(i + off.x(), j + off.y());
      b.dX[size_t(b.rays)] = d.x(), b.dY[size_t(b.rays)] = d.y(), b.dZ[size_t(b.rays)] = d.z();
      ++b.rays;
    }
  }
  // Each ray's radiance in b.value: castBatch, then the side albedos it left to sideAlbedo, and
  // the photo textures (filtered over the sample's share of the pixel).
  void cast(RayBatch& b) const {
    castBatch(frame_, box_frames_.data(), inside_can_, b);
    for (int k = 0; k < b.rays; ++k) {
      const size_t q = size_t(k);
      const double id = b.id[q];
      if (id == double(kSide) && b.albedo[q] != b.albedo[q]) {
        const float albedo = float(sideAlbedo(b.h[q], b.margin[q], b.px[q], b.pz[q]));
        b.value[q] = double(albedo * float(b.shade[q]) + float(b.gloss[q]));
      } else if ((id == double(kFloor) && floor_photo_) || (id == double(kWall) && wall_photo_)) {
        Sample p = planeSample({b.t[q], int(id)}, b.dX[q], b.dY[q], b.dZ[q]);
        // The ray's footprint: t is its depth (the ray has unit z in {C}).
        const double w = 0.5 * b.t[q] * sample_size_ *
                         (id == double(kFloor) ? frame_.inv_floor_tile : frame_.inv_wall_tile);
        b.value[q] = p.radiance * photoOf(p)->box(p.s - w, p.s + w, p.t - w, p.t + w);
      }
    }
  }
  const PhotoTexture* photoOf(const Sample& q) const {
    return q.id == kFloor ? floor_photo_ : q.id == kWall ? wall_photo_ : nullptr;
  }

  // True when no box of the mask meets the segment from the camera to p: for each box, both ends
  // lie beyond one of its faces (the segment stays in that half-space). Cheap, and exact enough:
  // false only means "trace it".
  bool clearOfBoxes(const Eigen::Vector3d& p, uint32_t boxes) const {
    for (uint32_t rest = boxes; rest; rest &= rest - 1) {
      const BoxSpec& bx = sc_.boxes[size_t(std::countr_zero(rest))];
      bool clear = false;
      for (int k = 0; k < 3 && !clear; ++k)
        clear = (o_[k] < bx.min_w[k] && p[k] < bx.min_w[k]) ||
                (o_[k] > bx.max_w[k] && p[k] > bx.max_w[k]);
      if (!clear) return false;
    }
    return true;
  }

  // Keys and values of the corners [a, b) of corner row j whose rays may meet the can and the
  // boxes of mask `boxes`. A corner on the can's side gets the key of its print's albedo (kSide
  // and the albedo's bits) and its radiance as value, computed here without a Sample: a pixel
  // whose four corners share that key is the mean of their radiances (as the pixel loop shades it
  // from the samples). Any other corner, or one whose ray may pass through a box before it meets
  // the side, is traced; a side corner is traced again if its pixel needs its sample.
  void canStretch(int j, int a, int b, uint32_t boxes, CornerRow& row) const {
    const double y = j - 0.5;
    const uint32_t hiding = boxes & side_boxes_;
    const double *H = row.h.data(), *M = row.margin.data(), *PX = row.px.data(),
                 *PZ = row.pz.data(), *T = row.t.data(), *A = row.albedo.data();
    const float* S = row.shade.data();
    if (!inside_can_ && frame_.cc > 0)
      sideRow(frame_, base_.data(), dx_.data(), dy_.data(), y, a, b, row);
    else
      std::fill(row.t.begin() + a, row.t.begin() + b, -1.0);
    for (int i = a; i < b; ++i) {
      if (T[i] >= 0 && (!hiding || clearOfBoxes(o_ + T[i] * ray(i - 0.5, y), hiding))) {
        if (A[i] != A[i]) {  // sideRow's key and value hold unless the albedo was left to us
          const float albedo = float(sideAlbedo(H[i], M[i], PX[i], PZ[i]));
          row.key[i] = sideKey(albedo);
          row.value[i] = albedo * S[i];
          if (frame_.glossy) row.value[i] += row.gloss[i];
        }
        continue;
      }
      row.full[i] = trace(ray(i - 0.5, y), true, boxes);
      row.traced[i] = 1;
      cornerKey(row.full[i], i, j, row.key[i], row.value[i]);
    }
  }

  // What the ray through pixel coordinates (x, y) meets where only the floor, wall and background
  // can appear: the same result as trace(ray(x, y), false, 0), lean.
  Sample background(double x, double y) const {
    // Summed as ray(x, y) would be for the row first (base + y dy) + x dx, as the rows were.
    const double dX = (base_.x() + y * dy_.x()) + x * dx_.x();
    const double dY = (base_.y() + y * dy_.y()) + x * dx_.y();
    const double dZ = (base_.z() + y * dy_.z()) + x * dx_.z();
    return planeSample(planeHit(frame_, dX, dY, dZ), dX, dY, dZ);
  }

  // The key and plain value of sample q at corner (i, j): corners on the same floor or wall
  // checker square share a key (a pixel with four such corners is that square's plain value), so
  // do sky corners; any other corner gets a key no other corner of its pixels has (bit 63, its
  // column and row parity).
  void cornerKey(const Sample& q, int i, int j, uint64_t& key, float& value) const {
    constexpr double kCellLimit = double(1 << 28);  // |cell index| < 2^28: 29 bits hold it
    constexpr uint64_t m29 = (uint64_t(1) << 29) - 1;
    key = (uint64_t(1) << 63) | (uint64_t(i) << 1) | uint64_t(j & 1);
    value = 0;
    if (q.id == kSky || q.id == kCap || q.id == kBox) {  // flat shaded: sky, lid, a box face
      key = (uint64_t(std::max(q.face, 0)) << 3) | q.id;
      value = q.radiance;
      return;
    }
    if ((q.id != kFloor && q.id != kWall) || photoOf(q) || !(std::abs(q.s) < kCellLimit) ||
        !(std::abs(q.t) < kCellLimit))
      return;  // a photo: each corner its own key (its pixels are filtered from their corners)
    int64_t cs = int64_t(q.s), ct = int64_t(q.t);  // floor(s), floor(t)
    cs -= double(cs) > q.s;
    ct -= double(ct) > q.t;
    key = uint64_t(q.id) | (uint64_t(cs) & m29) << 3 | (uint64_t(ct) & m29) << 32;
    // squareWave(s) * squareWave(t): +1 when floor(s) and floor(t) have the same parity.
    const float c = float(q.id == kFloor ? sc_.floor.contrast : sc_.wall.look.contrast);
    value = q.radiance * (1 + (((cs ^ ct) & 1) ? -c : c));
  }

  // Keys and values of the corners [a, b) of corner row j that see only the floor, wall and
  // background, and at most one box (bit `box` of the box mask, 0: none). Along a row the floor
  // (or the wall, or a face of the box) is seen first on one interval (the rays meeting a convex
  // face, nearer than a plane, form a convex set), where its texture coordinates are monotonic
  // (ratios of linear functions of the column): two corners on the same checker square (the same
  // box face) have every corner between them on it. So the row is walked in strides, filling runs
  // between equal keys and bisecting where the key changes. The stride doubles while the key
  // holds (large checker squares far away) and starts again at kStride where it changed.
  // The samples it casts are kept in the row (the pixel loop needs those of the corners with a
  // key of their own: a photo's).
  void stretchKeys(int j, int a, int b, uint32_t box, CornerRow& row) const {
    constexpr int kStride = 16, kMaxStride = 512;
    const double y = j - 0.5;
    uint64_t* key = row.key.data();
    float* value = row.value.data();
    auto at = [&](int i) {
      const Sample q = box ? trace(ray(i - 0.5, y), false, box) : background(i - 0.5, y);
      cornerKey(q, i, j, key[i], value[i]);
      if (key[i] >> 63) row.full[i] = q, row.traced[i] = 1;
    };
    // With a box, only its faces' runs (a box in front may hide parts of a plane's run).
    auto fills = [box](uint64_t k) {
      return !(k >> 63) && (box ? (k & 7) == kBox : (k & 7) == kFloor || (k & 7) == kWall);
    };
    if (a >= b) return;
    at(a);
    int i = a, stride = kStride;
    while (i + 1 < b) {
      const int e = std::min(i + stride, b - 1);
      const uint64_t k = key[i];
      if (!fills(k)) {  // corner by corner
        at(++i);
        continue;
      }
      at(e);
      // key k holds on [i, m), not at m: m = e + 1 or found in (i, e] by bisection; fill [i, m).
      int hi = e + 1;
      stride = std::min(2 * stride, kMaxStride);
      if (key[e] != k) {
        stride = kStride;
        int lo = i;  // key(lo) == k, key(hi) != k
        hi = e;
        while (hi - lo > 1) {
          const int mid = (lo + hi) / 2;
          at(mid);
          (key[mid] == k ? lo : hi) = mid;
        }
      }
      fillRun(key + i + 1, hi - i - 1, k);
      fillRun(value + i + 1, hi - i - 1, value[i]);
      i = std::min(hi, e);  // key[e] (and key[hi]) are known
    }
  }

  // targetAlbedoBox(spec, h0, h1, .) when [h0, h1] (h0 < h1) misses the stripe rows (the same
  // pieces summed in the same order), else NaN.
  double plainBox(double h0, double h1) const {
    if (!(h1 > h0)) return kNaN;
    double sum = 0;
    for (size_t k = 0; k + 1 < h_cuts_.size(); ++k) {
      const double lo = std::max(h_cuts_[k], h0), hi = std::min(h_cuts_[k + 1], h1);
      if (!(hi > lo)) continue;
      if (std::isnan(h_albedo_[k])) return kNaN;
      sum += (hi - lo) * h_albedo_[k];
    }
    return sum / (h1 - h0);
  }

  // The angle on the can of a side sample.
  static double phiOf(const Sample& q) {
    return std::isnan(q.phi) ? std::atan2(q.Ts, -q.Tt) : q.phi;
  }

  // Radiance of a pixel whose four corners are on the can's side: the print box-filtered over
  // the footprint's bounds in (h, phi), times the mean lighting.
  double sideFiltered(Sample& a, Sample& b, Sample& c, Sample& d) const {
    const double plain = plainBox(std::min(std::min(a.s, b.s), std::min(c.s, d.s)),
                                  std::max(std::max(a.s, b.s), std::max(c.s, d.s)));
    const double gloss = frame_.glossy ? 0.25 * (a.gloss + b.gloss + c.gloss + d.gloss) : 0.0;
    if (!std::isnan(plain)) return plain * 0.25 * (a.shade + b.shade + c.shade + d.shade) + gloss;
    for (Sample* q : {&a, &b, &c, &d}) q->phi = phiOf(*q);  // once per corner
    const double phi_a = phiOf(a);
    double h0 = a.s, h1 = a.s, p0 = phi_a, p1 = phi_a;
    for (const Sample* q : {&b, &c, &d}) {
      h0 = std::min(h0, q->s);
      h1 = std::max(h1, q->s);
      const double phi = phi_a + std::remainder(phiOf(*q) - phi_a, 2 * std::numbers::pi);
      p0 = std::min(p0, phi);
      p1 = std::max(p1, phi);
    }
    return targetAlbedoBox(spec_, h0, h1, p0, p1, &cuts_) * 0.25 *
               (a.shade + b.shade + c.shade + d.shade) +
           gloss;
  }

  // Radiance of a textured plane (checker or photo) box-filtered over the texture-space bounds
  // of four samples.
  double filtered(const Sample& a, const Sample& b, const Sample& c, const Sample& d) const {
    const PhotoTexture* photo = photoOf(a);
    const double contrast = a.id == kFloor ? sc_.floor.contrast : sc_.wall.look.contrast;
    if (contrast == 0 && !photo) return a.radiance;
    // Texture-space bounds of the pixel's footprint (branch-free min / max).
    const double s0 = std::min(std::min(a.s, b.s), std::min(c.s, d.s));
    const double s1 = std::max(std::max(a.s, b.s), std::max(c.s, d.s));
    const double t0 = std::min(std::min(a.t, b.t), std::min(c.t, d.t));
    const double t1 = std::max(std::max(a.t, b.t), std::max(c.t, d.t));
    if (photo) return a.radiance * photo->box(s0, s1, t0, t1);
    return a.radiance * (1 + contrast * squareAverage(s0, s1) * squareAverage(t0, t1));
  }

 private:
  // targetAlbedo(spec, h, atan2(px, -pz)), m = stripeMargin(px, pz): between two cuts off the
  // stripe rows, the piece's albedo; on the stripe rows the rough angle tells a stripe from a gap
  // unless within 1e-6 rad of a stripe's edge; there, on a cut and off the can, targetAlbedo with
  // the exact angle decides (atan2 is the dearest step; the angle only matters on the stripes).
  double sideAlbedo(double h, double m, double px, double pz) const {
    const double albedo = onStripes(frame_, h) ? stripeAlbedo(m) : pieceAlbedo(frame_, h);
    return albedo == albedo ? albedo : targetAlbedo(spec_, h, std::atan2(px, -pz));
  }

  // The can: side (outside only) and top lid. Fills s and returns true when nearer than best.
  bool canHit(const Eigen::Vector3d& d, double best, Sample& s) const {
    if (frame_.cc > 0) {
      const SideRay r = sideRay(frame_, d.x(), d.y(), d.z());
      if (!r.meets || r.t >= best) return false;
      if (onSide(frame_, r.y)) {
        s.id = kSide;
        s.s = r.y + frame_.half_h;  // h: down from the top of V1
        s.Ts = r.px;                // plan position in {T}, for phi (target_spec.h) when needed
        s.Tt = r.pz;
        s.albedo = float(sideAlbedo(s.s, stripeMargin(frame_, r.px, r.pz), r.px, r.pz));
        s.shade = sideShade(frame_, r.px, r.pz);
        s.gloss = frame_.glossy ? sideGloss(frame_, r.px, r.pz, s.s, d.x(), d.y(), d.z()) : 0.f;
        return true;
      }
      if (r.y > frame_.top) return false;  // enters below the lid level: under the can or past it
    }
    if (!(lidHit(frame_, d.x(), d.y(), d.z()) < best)) return false;
    s.id = kCap;
    s.albedo = float(sc_.cap_albedo);
    s.shade = cap_shade_;
    return true;
  }

  const RenderScene& sc_;
  const TargetSpec& spec_;
  Eigen::Vector3d o_, dx_, dy_, base_;
  RayFrame frame_;
  uint32_t side_boxes_ = 0;        // boxes that may hide part of the can's side (canStretch)
  std::array<double, 12> cuts_{};  // albedoBreakpoints
  std::vector<double> h_cuts_, h_albedo_;  // the print's cuts and pieces (plainBox, frame_)
  bool inside_can_ = false;
  float cap_shade_ = 1;
  const PhotoTexture *floor_photo_ = nullptr, *wall_photo_ = nullptr;
  double sample_size_ = 0;  // an edge pixel's sample spacing at depth 1, m
  std::vector<BoxFrame> box_frames_;
  Range can_range_;
  std::vector<Range> box_ranges_;
};

// Sample offsets from the pixel centre: an aa x aa n-rooks pattern (aa^2 distinct columns and
// rows, so an axis-aligned edge is located to 1 / aa^2 px).
std::vector<Eigen::Vector2d> pixelPattern(int aa) {
  std::vector<Eigen::Vector2d> pts;
  for (int i = 0; i < aa; ++i)
    for (int j = 0; j < aa; ++j)
      pts.emplace_back((i + (j + 0.5) / aa) / aa - 0.5, (j + (i + 0.5) / aa) / aa - 0.5);
  return pts;
}

// out[0..n) += v, in blocks the compiler vectorises at -O2.
void addConstant(float* __restrict out, int n, float v) {
  int i = 0;
  for (; i + 8 <= n; i += 8)
    for (int q = 0; q < 8; ++q) out[i + q] += v;
  for (; i < n; ++i) out[i] += v;
}

// The sample of corner i of a row that Tracer::canStretch keyed as on the can's side, from what
// it kept: the same sample as Tracer::trace (sideSample) gives.
Sample sideCorner(const CornerRow& row, int i) {
  Sample s;
  s.id = kSide;
  s.albedo = std::bit_cast<float>(uint32_t(row.key[size_t(i)] >> 3));
  s.shade = row.shade[size_t(i)];
  s.radiance = row.value[size_t(i)];
  s.gloss = row.gloss[size_t(i)];  // read only when the frame is glossy
  s.s = row.h[size_t(i)];
  s.Ts = row.px[size_t(i)];
  s.Tt = row.pz[size_t(i)];
  return s;
}

// out[q] += weight * the mean of the four corners of pixel q, for q in [i, e) (corner values vt of
// the top row, vb of the bottom one): summed as the pixel loop sums four samples' radiances.
void addSideMeans(const float* vt, const float* vb, int i, int e, double weight,
                  float* __restrict out) {
#pragma omp simd  // -O2's cheap cost model leaves it scalar (runtime alias checks)
  for (int q = i; q < e; ++q)
    out[q] += float(weight * (0.25 * (vt[q] + vt[q + 1] + vb[q] + vb[q + 1])));
}

// The first e' >= e where corner e' + 1 of the top or bottom row (keys kt, kb, corners 0..W) has
// not the key k, or W (kt = kb: of one row).
inline int runEnd(const uint64_t* kt, const uint64_t* kb, int e, int W, uint64_t k) {
#if defined(__SSE2__)
  const __m128i kk = _mm_set1_epi64x(int64_t(k));  // four corners at a time
  auto same = [&](const uint64_t* p) {
    const __m128i a = _mm_cmpeq_epi32(_mm_loadu_si128(reinterpret_cast<const __m128i*>(p)), kk);
    const __m128i b = _mm_cmpeq_epi32(_mm_loadu_si128(reinterpret_cast<const __m128i*>(p + 2)), kk);
    return _mm_and_si128(a, b);
  };
  while (e + 4 <= W &&
         _mm_movemask_epi8(_mm_and_si128(same(kt + e + 1), same(kb + e + 1))) == 0xffff)
    e += 4;
#endif
  while (e < W && ((kt[e + 1] ^ k) | (kb[e + 1] ^ k)) == 0) ++e;
  return e;
}

// Adds weight * radiance of one frame to acc (CV_32FC1). Corner samples sit at pixel corners;
// a pixel whose corners agree is shaded from them (planes: texture box-filtered over their
// footprint), a pixel with an edge inside gets the n-rooks supersamples.
void accumulateFrame(const Tracer& tr, const std::vector<Eigen::Vector2d>& pattern, double weight,
                     CornerRow& top, CornerRow& bottom, RayBatch& batch, cv::Mat& acc) {
  const int W = acc.cols, H = acc.rows;
  top.resize(W + 1);
  bottom.resize(W + 1);
  const Range& can = tr.canRange();
  const std::vector<Range>& boxes = tr.boxRanges();
  auto cornerRow = [&](int j, CornerRow& row) {
    const double y = j - 0.5;
    std::fill(row.traced.begin(), row.traced.end(), 0);
    for (int i = row.lo; i <= row.hi; ++i) row.what[i] = 0;
    // Where the can or a box may be, cast the full ray (testing only what may be there).
    row.lo = W + 1, row.hi = -1;
    auto mark = [&](const Range& r, uint64_t bit) {
      int a, b;
      r.span(j, a, b);
      if (bit >> 32) tr.canColumns(j, a, b);
      a = std::max(a, 0);
      b = std::min(b, W);
      uint64_t* __restrict what = row.what.data();
#pragma omp simd
      for (int i = a; i <= b; ++i) what[i] |= bit;
      if (a <= b) row.lo = std::min(row.lo, a), row.hi = std::max(row.hi, b);
    };
    mark(can, uint64_t(1) << 32);
    for (size_t k = 0; k < boxes.size() && k < 32; ++k) mark(boxes[k], uint64_t(1) << k);
    // Stretches of corners with the same tests: none or one box (stretchKeys), else ray by ray.
    for (int a = 0; a <= W;) {
      const uint64_t what = row.what[a];
      int b = a + 1;
      if (a > row.hi)
        b = W + 1;
      else if (a < row.lo)
        b = row.lo;
      else
        b = runEnd(row.what.data(), row.what.data(), a, row.hi, what) + 1;
      if (std::popcount(what) <= 1 && !(what >> 32)) {
        tr.stretchKeys(j, a, b, uint32_t(what), row);
      } else if (what >> 32) {
        tr.canStretch(j, a, b, uint32_t(what), row);
      } else {
        for (int i = a; i < b; ++i) {
          row.full[i] = tr.trace(tr.ray(i - 0.5, y), what >> 32, uint32_t(what));
          row.traced[i] = 1;
          tr.cornerKey(row.full[i], i, j, row.key[i], row.value[i]);
        }
      }
      a = b;
    }
  };
  cornerRow(0, top);
  const double inv_n = 1.0 / double(pattern.size());
  // Edge pixels: the mean of their supersamples, cast in batches.
  batch.resize(pattern.size());
  auto flush = [&](float* out) {
    if (!batch.pixels) return;
    tr.cast(batch);
    for (int p = 0, k = 0; p < batch.pixels; ++p) {
      double v = 0;
      for (size_t q = 0; q < pattern.size(); ++q) v += batch.value[size_t(k++)];
      out[batch.column[size_t(p)]] += float(weight * (v * inv_n));
    }
    batch.pixels = batch.rays = 0;
  };
  const float fweight = float(weight);
  for (int j = 0; j < H; ++j) {
    cornerRow(j + 1, bottom);
    float* out = acc.ptr<float>(j);
    const uint64_t *kt = top.key.data(), *kb = bottom.key.data();
    for (int i = 0; i < W; ++i) {
      // Four corners with one key (a checker square, a box face, the lid, the background): its
      // plain value, along the whole run of such pixels.
      const uint64_t k = kt[i];
      if (k == kt[i + 1] && k == kb[i] && k == kb[i + 1]) {
        const int e = runEnd(kt, kb, i + 1, W, k);  // the run is the pixels [i, e)
        if ((k & 7) == kSide)  // the can's side, one albedo: the mean of the corners' radiances
          addSideMeans(top.value.data(), bottom.value.data(), i, e, weight, out);
        else
          addConstant(out + i, e - i, fweight * top.value[i]);
        i = e - 1;
        continue;
      }
      // The corners' samples: cast when first needed (box stretch, background), or made from
      // the side's row kernel (what trace() would give), then kept.
      auto corner = [&](CornerRow& row, int ci, int cj) -> Sample& {
        if (!row.traced[ci]) {
          const uint64_t what = row.what[ci], key = row.key[ci];
          if (!(key >> 63) && (key & 7) == kSide)
            row.full[ci] = sideCorner(row, ci);
          else
            row.full[ci] = what ? tr.trace(tr.ray(ci - 0.5, cj - 0.5), what >> 32, uint32_t(what))
                                : tr.background(ci - 0.5, cj - 0.5);
          row.traced[ci] = 1;
        }
        return row.full[ci];
      };
      Sample &a = corner(top, i, j), &b = corner(top, i + 1, j), &c = corner(bottom, i, j + 1),
             &d = corner(bottom, i + 1, j + 1);
      double v;
      const bool same = a.id == b.id && a.id == c.id && a.id == d.id;
      if (same && (a.id == kFloor || a.id == kWall)) {
        v = tr.filtered(a, b, c, d);
      } else if (same &&
                 std::max(std::max(a.albedo, b.albedo), std::max(c.albedo, d.albedo)) -
                         std::min(std::min(a.albedo, b.albedo), std::min(c.albedo, d.albedo)) <
                     0.02f) {
        v = 0.25 * (a.radiance + b.radiance + c.radiance + d.radiance);
      } else if (same && a.id == kSide) {
        v = tr.sideFiltered(a, b, c, d);
      } else {
        // Only what may be there: the ranges hold a margin of 2 px around each object.
        uint32_t mask = 0;
        for (size_t k = 0; k < boxes.size() && k < 32; ++k)
          mask |= uint32_t(boxes[k].contains(i, j) || boxes[k].contains(i + 1, j + 1)) << k;
        const bool with_can = can.contains(i, j) || can.contains(i + 1, j + 1);
        if (batch.pixels == RayBatch::kPixels ||
            (batch.pixels && (mask != batch.boxes || with_can != batch.with_can)))
          flush(out);
        batch.boxes = mask;
        batch.with_can = with_can;
        tr.addPixel(pattern, i, j, batch);
        continue;  // shaded when the batch is cast
      }
      out[i] += float(weight * v);
    }
    flush(out);
    std::swap(top, bottom);
  }
}

// 8-bit grey level of a radiance: rounded, clamped to 0..255.
inline uint8_t quantise(float v) {
  return uint8_t(std::min(std::max(v, 0.f), 255.f) + 0.5f);
}
constexpr int kQuantBlock = 16;
// out[q] = quantise(in[q]) for one block (SSE2: the same float operations, 16 at a time; -O2
// does not vectorise the clamp without -ffast-math).
void quantiseBlock(const float* in, uint8_t* out) {
#if defined(__SSE2__)
  static_assert(kQuantBlock == 16);
  const __m128 lo = _mm_setzero_ps(), hi = _mm_set1_ps(255.f), half = _mm_set1_ps(0.5f);
  __m128i r[4];
  for (int k = 0; k < 4; ++k) {
    const __m128 v = _mm_loadu_ps(in + 4 * k);
    r[k] = _mm_cvttps_epi32(_mm_add_ps(_mm_min_ps(_mm_max_ps(v, lo), hi), half));  // 0..255
  }
  const __m128i packed = _mm_packus_epi16(_mm_packs_epi32(r[0], r[1]), _mm_packs_epi32(r[2], r[3]));
  _mm_storeu_si128(reinterpret_cast<__m128i*>(out), packed);
#else
  for (int q = 0; q < kQuantBlock; ++q) out[q] = quantise(in[q]);
#endif
}

// splitmix64's output for the state s (the stream adds kGolden before each draw).
constexpr uint64_t kGolden = 0x9e3779b97f4a7c15ULL;
[[gnu::always_inline]] inline uint64_t splitmix(uint64_t z) {
  z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
  z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
  return z ^ (z >> 31);
}

// One row of the 8-bit frame with noise: pixels 4k .. 4k + 3 take the four 16-bit fields of the
// stream's draw k (low bits first) as indices into `table` (sigma x the Gaussian table); the
// stream advances by the row's ceil(n / 4) draws. The draws are independent (draw k uses
// state + (k + 1) kGolden): a block of them is one vector loop, and read as 16-bit words (x86 is
// little-endian) they are the pixels' indices in order, so the pixels are a second, contiguous
// vector loop. Cloned for AVX-512, AVX2 and baseline x86-64, the same integer and float
// operations in each.
[[gnu::target_clones("avx512f", "avx2", "default")]] void noisyRow(const float* __restrict in,
                                                                   const float* __restrict table,
                                                                   int n, uint64_t& state,
                                                                   uint8_t* __restrict out) {
  static_assert(std::endian::native == std::endian::little);
  constexpr int kBlock = 256;  // draws
  const uint64_t s0 = state;
  const int draws = (n + 3) / 4;
  for (int c = 0; c < draws; c += kBlock) {
    uint64_t bits[kBlock];
    uint16_t index[4 * kBlock];
    const int m = std::min(kBlock, draws - c), p0 = 4 * c, np = std::min(4 * m, n - p0);
#pragma omp simd
    for (int k = 0; k < m; ++k) bits[k] = splitmix(s0 + uint64_t(c + k + 1) * kGolden);
    std::memcpy(index, bits, sizeof(uint64_t) * size_t(m));
#pragma omp simd
    for (int p = 0; p < np; ++p) out[p0 + p] = quantise(in[p0 + p] + table[index[p]]);
  }
  state = s0 + uint64_t(draws) * kGolden;
}

bool validPose(const Pose& p) {
  if (!p.R.allFinite() || !p.t.allFinite()) return false;
  return (p.R.transpose() * p.R - Eigen::Matrix3d::Identity()).cwiseAbs().maxCoeff() < 1e-6 &&
         p.R.determinant() > 0;
}

bool validCamera(const CameraModel& c) {
  return std::isfinite(c.lx) && std::isfinite(c.ly) && std::isfinite(c.cx) && std::isfinite(c.cy) &&
         c.lx > 0 && c.ly > 0;
}

bool validSize(const CameraModel& c) {
  return c.width > 0 && c.height > 0 && c.width <= 16384 && c.height <= 16384;
}

Pose interpolate(const Pose& a, const Pose& b, double s) {
  const Eigen::Quaterniond qa(a.R), qb(b.R);
  return {qa.slerp(s, qb).toRotationMatrix(), (1 - s) * a.t + s * b.t};
}

}  // namespace

PhotoTexture::PhotoTexture(const cv::Mat& grey, std::string path) : path_(std::move(path)) {
  if (grey.type() != CV_8UC1 || grey.cols < 2 || grey.rows < 2)
    throw ConfigError("photo texture: needs an 8-bit grey image of at least 2 x 2 pixels");
  const double mean = cv::mean(grey)[0];
  if (!(mean > 0)) throw ConfigError("photo texture: the image is all black");
  w_ = grey.cols, h_ = grey.rows;
  sat_.assign(size_t(w_ + 1) * size_t(h_ + 1), 0.0);
  texel_.resize(size_t(w_) * size_t(h_));
  for (int j = 0; j < h_; ++j) {
    const uint8_t* row = grey.ptr<uint8_t>(j);
    double run = 0;
    for (int i = 0; i < w_; ++i) {
      texel_[size_t(j) * size_t(w_) + size_t(i)] = row[i] / mean;
      run += row[i] / mean;
      sat_[size_t(j + 1) * size_t(w_ + 1) + size_t(i + 1)] =
          sat_[size_t(j) * size_t(w_ + 1) + size_t(i + 1)] + run;
    }
  }
}

std::shared_ptr<const PhotoTexture> PhotoTexture::load(const std::string& path,
                                                       const std::string& key) {
  static std::mutex mutex;
  static std::map<std::string, std::shared_ptr<const PhotoTexture>> loaded;
  const std::lock_guard lock(mutex);
  if (auto it = loaded.find(path); it != loaded.end()) return it->second;
  cv::Mat grey;
  try {
    grey = cv::imread(path, cv::IMREAD_GRAYSCALE);
  } catch (const cv::Exception&) {
    grey.release();
  }
  if (grey.empty())
    throw ConfigError(key + ": cannot read the image '" + path +
                      "' (missing, or not an image OpenCV reads)");
  // At most 1024 texels a side (memory: the table holds a double per texel).
  const double shrink = 1024.0 / std::max(grey.cols, grey.rows);
  if (shrink < 1) cv::resize(grey, grey, cv::Size(), shrink, shrink, cv::INTER_AREA);
  try {
    auto photo = std::make_shared<const PhotoTexture>(grey, path);
    loaded[path] = photo;
    return photo;
  } catch (const ConfigError& e) {
    throw ConfigError(key + ": '" + path + "': " + e.what());
  }
}

double PhotoTexture::integral(double s, double t) const {
  // The table is exact at texel corners and bilinear in between (each texel is constant).
  const int i = std::min(int(s), w_ - 1), j = std::min(int(t), h_ - 1);
  const double fs = s - i, ft = t - j;
  const size_t stride = size_t(w_ + 1), k = size_t(j) * stride + size_t(i);
  const double a = sat_[k], b = sat_[k + 1], c = sat_[k + stride], d = sat_[k + stride + 1];
  return (a + (b - a) * fs) * (1 - ft) + (c + (d - c) * fs) * ft;
}

double PhotoTexture::box(double s0, double s1, double t0, double t1) const {
  if (!(std::abs(s0) < 1e15 && std::abs(s1) < 1e15 && std::abs(t0) < 1e15 && std::abs(t1) < 1e15))
    return 1.0;  // beyond any useful detail: the mean
  const double W = w_, H = h_;
  if (s1 - s0 <= 1 && t1 - t0 <= 1) {
    // Both widened to one texel: the bilinear interpolation between the texel centres around
    // the box's middle (what the table gives, from four texels).
    const double x = 0.5 * (s0 + s1) - 0.5, y = 0.5 * (t0 + t1) - 0.5;
    const double fx = std::floor(x), fy = std::floor(y);
    const double ax = x - fx, ay = y - fy;
    const double wx = fx - std::floor(fx / W) * W, wy = fy - std::floor(fy / H) * H;
    const int i0 = std::min(int(wx), w_ - 1), j0 = std::min(int(wy), h_ - 1);
    const int i1 = i0 + 1 == w_ ? 0 : i0 + 1, j1 = j0 + 1 == h_ ? 0 : j0 + 1;
    const float* r0 = texel_.data() + size_t(j0) * size_t(w_);
    const float* r1 = texel_.data() + size_t(j1) * size_t(w_);
    return (r0[i0] + (r0[i1] - r0[i0]) * ax) * (1 - ay) + (r1[i0] + (r1[i1] - r1[i0]) * ax) * ay;
  }
  auto widen = [](double& lo, double& hi) {
    if (hi - lo < 1) {
      const double mid = 0.5 * (lo + hi);
      lo = mid - 0.5, hi = mid + 0.5;
    }
  };
  widen(s0, s1);
  widen(t0, t1);
  // Start both ranges in the first period: F(s, t), the integral from the period's origin, is
  // q_s q_t total + q_s column(t') + q_t row(s') + integral(s', t') for s = q_s w + s'.
  const double ps = std::floor(s0 / W) * W, pt = std::floor(t0 / H) * H;
  s0 -= ps, s1 -= ps, t0 -= pt, t1 -= pt;
  auto F = [&](double s, double t) {
    if (s <= W && t <= H) return integral(s, t);  // within the first period: most boxes
    const double total = sat_.back();
    const double qs = std::floor(s / W), qt = std::floor(t / H);
    const double rs = std::clamp(s - qs * W, 0.0, W), rt = std::clamp(t - qt * H, 0.0, H);
    return qs * qt * total + qs * integral(W, rt) + qt * integral(rs, H) + integral(rs, rt);
  };
  const double sum = F(s1, t1) - F(s0, t1) - F(s1, t0) + F(s0, t0);
  return sum / ((s1 - s0) * (t1 - t0));
}

WallSpec wallBehind(const TargetPlacement& place, const Eigen::Vector3d& viewer_w, double distance,
                    const SurfaceLook& look) {
  Eigen::Vector3d dir(place.center_w.x() - viewer_w.x(), 0, place.center_w.z() - viewer_w.z());
  if (!(dir.norm() > 1e-9)) dir = {0, 0, 1};
  dir.normalize();
  WallSpec w;
  w.enabled = true;
  w.point_w = place.center_w + distance * dir;
  w.normal_w = -dir;
  w.look = look;
  return w;
}

std::vector<BoxSpec> tableBoxes(double x, double z, double top_y, double floor_y, double half,
                                double thickness, double albedo) {
  std::vector<BoxSpec> boxes;
  boxes.push_back({{x - half, top_y, z - half}, {x + half, top_y + thickness, z + half}, albedo});
  const double leg = std::min(0.04, half * 0.3), under = top_y + thickness;
  if (floor_y > under) {
    for (int sx : {-1, 1})
      for (int sz : {-1, 1}) {
        const double lx = x + sx * (half - 0.5 * leg), lz = z + sz * (half - 0.5 * leg);
        boxes.push_back({{lx - 0.5 * leg, under, lz - 0.5 * leg},
                         {lx + 0.5 * leg, floor_y, lz + 0.5 * leg},
                         albedo * 0.8});
      }
  }
  return boxes;
}

RenderScene makeRenderScene(const ParamSet& p, const TargetSpec& spec, double x, double z,
                            double yaw, double support_y, const Eigen::Vector3d& viewer_w) {
  RenderScene sc;
  sc.target = spec;
  sc.placement = placeOnSupport(spec, x, z, support_y, yaw);
  sc.support_y = support_y;
  sc.floor_y = p.get("robot.shoulder_height");
  // A surface's look: its checker, or the photo its texture key names.
  auto look = [&](const std::string& surface) {
    SurfaceLook l{p.get("render." + surface + "_albedo"), p.get("render." + surface + "_contrast"),
                  p.get("render." + surface + "_tile")};
    const std::string key = "render." + surface + "_texture";
    if (const std::string& path = p.getText(key); !path.empty()) {
      l.photo = PhotoTexture::load(path, key);
      l.photo_width = p.get(key + "_width");
    }
    return l;
  };
  sc.floor = look("floor");
  if (p.getBool("render.wall"))
    sc.wall = wallBehind(sc.placement, viewer_w, p.get("render.wall_distance"), look("wall"));
  if (support_y < sc.floor_y - 1e-6)
    sc.boxes = tableBoxes(x, z, support_y, sc.floor_y, p.get("render.table_half_size"),
                          p.get("render.table_thickness"), p.get("render.table_albedo"));
  const double az = p.get("render.light_azimuth"), el = p.get("render.light_elevation");
  sc.light.towards_light_w = {std::sin(az) * std::cos(el), -std::sin(el),
                              -std::cos(az) * std::cos(el)};
  sc.light.ambient = p.get("render.light_ambient");
  sc.light.diffuse = p.get("render.light_diffuse");
  sc.metal_gloss = {p.get("render.gloss_metal"), p.getInt("render.shininess_metal")};
  sc.print_gloss = {p.get("render.gloss_print"), p.getInt("render.shininess_print")};
  sc.cap_albedo = p.get("render.cap_albedo");
  sc.background_albedo = p.get("render.background_albedo");
  return sc;
}

std::string checkScene(const RenderScene& sc) {
  try {
    validateTargetSpec(sc.target, "scene.target");
  } catch (const ConfigError& e) {
    return e.what();
  }
  if (!sc.placement.center_w.allFinite() || !std::isfinite(sc.placement.yaw))
    return "scene.placement: center_w or yaw is not finite";
  if (!std::isfinite(sc.floor_y) || !std::isfinite(sc.support_y))
    return "scene: floor_y or support_y is not finite";
  if (sc.support_y > sc.floor_y + 1e-9) return "scene: support_y is below the floor (y down)";
  auto badLook = [](const SurfaceLook& l) {
    return !(l.albedo >= 0 && l.albedo <= 1 && l.contrast >= 0 && l.contrast <= 1 && l.tile > 0 &&
             std::isfinite(l.tile) && l.photo_width > 0 && std::isfinite(l.photo_width));
  };
  if (badLook(sc.floor))
    return "scene.floor: albedo/contrast must be 0..1, tile and photo_width > 0";
  if (sc.wall.enabled) {
    if (badLook(sc.wall.look))
      return "scene.wall: albedo/contrast must be 0..1, tile and photo_width > 0";
    const Eigen::Vector3d& n = sc.wall.normal_w;
    if (!sc.wall.point_w.allFinite() || !n.allFinite() || std::abs(n.y()) > 1e-9 ||
        std::hypot(n.x(), n.z()) < 1e-9)
      return "scene.wall: point_w must be finite and normal_w finite, horizontal, non-zero";
  }
  if (sc.boxes.size() > 32) return "scene.boxes: at most 32 boxes";
  for (const auto& b : sc.boxes)
    if (!b.min_w.allFinite() || !b.max_w.allFinite() || (b.max_w - b.min_w).minCoeff() < 0 ||
        !(b.albedo >= 0 && b.albedo <= 1))
      return "scene.boxes: a box is not finite, has min > max, or albedo outside 0..1";
  const LightSpec& l = sc.light;
  if (!l.towards_light_w.allFinite() || l.towards_light_w.norm() < 1e-9 ||
      !(l.ambient >= 0 && l.diffuse >= 0 && std::isfinite(l.ambient + l.diffuse)))
    return "scene.light: direction must be finite and non-zero, ambient/diffuse >= 0";
  for (const Gloss* g : {&sc.metal_gloss, &sc.print_gloss})
    if (!(g->strength >= 0 && std::isfinite(g->strength)) || g->shininess < 1 ||
        g->shininess > 255)
      return "scene: gloss strength must be >= 0 and shininess 1..255";
  if (!(sc.cap_albedo >= 0 && sc.cap_albedo <= 1 && sc.background_albedo >= 0 &&
        sc.background_albedo <= 1))
    return "scene: cap_albedo and background_albedo must be 0..1";
  return {};
}

RenderOptions RenderOptions::fromParams(const ParamSet& p) {
  RenderOptions o;
  o.gain = p.get("render.gain");
  o.offset = p.get("render.offset");
  o.noise_sigma = p.get("render.noise_sigma");
  o.blur_samples = p.getInt("render.motion_blur_samples");
  o.exposure_fraction = p.get("render.exposure_fraction");
  o.aa = p.getInt("render.aa");
  return o;
}

const char* renderStatusText(RenderStatus s) {
  switch (s) {
    case RenderStatus::Ok:
      return "ok";
    case RenderStatus::BadPose:
      return "camera pose is not finite or not a rotation";
    case RenderStatus::BadCamera:
      return "camera model is not finite, or lx, ly, width or height not positive";
    case RenderStatus::BadScene:
      return "scene is invalid (see checkScene)";
  }
  return "unknown";
}

// What accumulateFrame works in, kept from frame to frame (allocating it for every frame cost
// page faults and heap trims, about 5 % of a rendered run).
struct Renderer::FrameBuffers {
  CornerRow top, bottom;
  RayBatch batch;
};

Renderer::Renderer() = default;
Renderer::~Renderer() = default;
Renderer::Renderer(Renderer&&) noexcept = default;
Renderer& Renderer::operator=(Renderer&&) noexcept = default;

RenderStatus Renderer::renderRadiance(const RenderScene& scene, const CameraModel& cam,
                                      const Pose& wMc, const RenderOptions& opt, cv::Mat& out,
                                      const Pose* wMc_prev) {
  if (!validSize(cam)) {
    out.release();
    return RenderStatus::BadCamera;
  }
  out.create(cam.height, cam.width, CV_32FC1);
  const float black = std::isfinite(opt.offset) ? float(std::clamp(opt.offset, 0.0, 255.0)) : 0.f;
  RenderStatus status = RenderStatus::Ok;
  if (!validCamera(cam))
    status = RenderStatus::BadCamera;
  else if (!validPose(wMc) || (wMc_prev && !validPose(*wMc_prev)))
    status = RenderStatus::BadPose;
  else if (!checkScene(scene).empty() || !std::isfinite(opt.gain) || !std::isfinite(opt.offset))
    status = RenderStatus::BadScene;
  out.setTo(status == RenderStatus::Ok ? black : 0.f);  // the sub-frames add up on the black level
  if (status != RenderStatus::Ok) return status;
  const int aa = std::clamp(opt.aa, 1, 16);
  const auto pattern = pixelPattern(aa);
  const int frames = wMc_prev ? std::clamp(opt.blur_samples, 1, 64) : 1;
  const double exposure =
      std::isfinite(opt.exposure_fraction) ? std::clamp(opt.exposure_fraction, 0.0, 1.0) : 0.0;
  if (!buffers_) buffers_ = std::make_unique<FrameBuffers>();  // also after a move from this
  for (int k = 0; k < frames; ++k) {
    // Sub-frame k at the middle of its 1/frames slice of the exposure, which ends at wMc.
    const double s = 1 - exposure + exposure * (k + 0.5) / frames;
    const Pose pose = frames == 1 ? wMc : interpolate(*wMc_prev, wMc, s);
    accumulateFrame(Tracer(scene, cam, pose, aa), pattern, opt.gain / frames, buffers_->top,
                    buffers_->bottom, buffers_->batch, out);
  }
  return RenderStatus::Ok;
}

RenderStatus Renderer::render(const RenderScene& scene, const CameraModel& cam, const Pose& wMc,
                              const RenderOptions& opt, std::mt19937& rng, cv::Mat& out,
                              const Pose* wMc_prev) {
  RenderOptions radiance_opt = opt;
  radiance_opt.noise_sigma = 0;
  const bool same_view = last_ && last_->wMc == wMc && last_->prev.has_value() == bool(wMc_prev) &&
                         (!wMc_prev || *last_->prev == *wMc_prev) && last_->opt == radiance_opt &&
                         last_->cam == cam && last_->scene == scene;
  RenderStatus st = RenderStatus::Ok;
  if (!same_view) {
    st = renderRadiance(scene, cam, wMc, opt, accum_, wMc_prev);
    if (st == RenderStatus::Ok) {
      if (!last_) last_.emplace();
      last_->scene = scene;  // assigned, so that the vectors' memory is kept
      last_->cam = cam;
      last_->wMc = wMc;
      last_->prev = wMc_prev ? std::optional<Pose>(*wMc_prev) : std::nullopt;
      last_->opt = radiance_opt;
    } else {
      last_.reset();
    }
  }
  if (accum_.empty()) {
    out.release();
    return st;
  }
  out.create(accum_.size(), CV_8UC1);
  if (st != RenderStatus::Ok) {
    out.setTo(0);
    return st;
  }
  const double sigma = std::isfinite(opt.noise_sigma) ? std::max(0.0, opt.noise_sigma) : 0.0;
  const float fsigma = float(sigma);
  if (!(noise_sigma_ == fsigma)) {  // the Gaussian table times sigma, kept while sigma is
    const auto& gauss = gaussianTable();
    noise_table_.resize(gauss.size());
    for (size_t k = 0; k < gauss.size(); ++k) noise_table_[k] = fsigma * gauss[k];
    noise_sigma_ = fsigma;
  }
  const float* gauss = noise_table_.data();
  // The caller's generator seeds a fast per-frame stream (splitmix64: four 16-bit Gaussian
  // samples per draw), so a seed still fixes every frame.
  uint64_t state = (uint64_t(rng()) << 32) | uint64_t(rng());
  for (int j = 0; j < accum_.rows; ++j) {
    const float* in = accum_.ptr<float>(j);
    uint8_t* o = out.ptr<uint8_t>(j);
    if (fsigma > 0) {
      noisyRow(in, gauss, accum_.cols, state, o);
      continue;
    }
    int i = 0;
    for (; i + kQuantBlock <= accum_.cols; i += kQuantBlock) quantiseBlock(in + i, o + i);
    for (; i < accum_.cols; ++i) o[i] = quantise(in[i]);
  }
  return RenderStatus::Ok;
}

}  // namespace visgrasp
