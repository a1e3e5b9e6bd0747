// Scoring of an outside image set (images, truth.json and camera files in one folder, the
// format of the first outside set's README): the one scorer of the DevSet and SecondSet tests
// and of OutsideSet.DISABLED_ScoreFolder (docs/vision.md). A positive image tests the box of its
// kind (far or near): detected when reported with the right ID and on the can (the midpoint of
// its TL and BR inside the true far corners' bounding box, grown by 10 % of its height, as the
// outside set's scorer evaluate.py); corner errors of TL and BR against the truth's undistorted
// position ("ideal", the detector's tl/br) and, separately, of the raw ones against "px"; a
// negative image with any box is a false positive.
#pragma once

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <map>
#include <opencv2/core.hpp>
#include <opencv2/imgcodecs.hpp>
#include <regex>
#include <string>
#include <vector>

#include "config/params.h"
#include "vision/detector.h"

namespace visgrasp::outside {

namespace fs = std::filesystem;

inline vision::DetectorConfig configFor(const fs::path& camera_file) {
  ParamSet p;
  p.loadFile(camera_file.string(), {"camera."});
  return vision::DetectorConfig::fromParams(p);
}

inline cv::Point2d point(const cv::FileNode& n) {
  return {static_cast<double>(n[0]), static_cast<double>(n[1])};
}

inline double quantile(std::vector<double> v, double q) {
  if (v.empty()) return NAN;
  std::sort(v.begin(), v.end());
  return v[static_cast<size_t>(std::lround(q * (v.size() - 1)))];
}

// One scored positive image.
struct Row {
  std::string file, kind, condition;
  double bin_lo = 0, bin_hi = 0;
  bool detected = false, gross = false;
  std::vector<double> err;  // TL and BR, undistorted, px (detected only)
  double depth_err = NAN;   // % (detected only)
};

struct Count {
  int n = 0, detected = 0;
  std::vector<double> err;  // TL and BR of the detected boxes, px
};

struct SetScore {
  Count far, near;
  std::vector<double> raw_err;  // TL and BR of the detected boxes, raw against "px"
  int wrong_id = 0, negatives = 0, false_pos = 0, off_can = 0, gross = 0;
  std::vector<Row> rows;
  std::vector<std::string> missed, false_pos_files;

  std::vector<double> allErrors() const {
    std::vector<double> all = far.err;
    all.insert(all.end(), near.err.begin(), near.err.end());
    return all;
  }
};

// Runs the detector (the folder's camera file of each image) on every image of truth.json.
// Returns false (with *error) when the truth or an image cannot be read.
inline bool scoreSet(const fs::path& folder, SetScore* s, std::string* error) {
  // truth.json is a list with nulls (the outside sets, as their evaluate.py reads it) or
  // {"images": [...]} without them (the committed subsets); OpenCV's JSON reader wants a map at
  // the top and takes no null, so a list is wrapped and its nulls (fields not scored) quoted.
  std::ifstream in(folder / "truth.json");
  std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  if (text.empty()) return *error = "cannot read " + (folder / "truth.json").string(), false;
  if (text[text.find_first_not_of(" \t\r\n")] == '[') text = "{\"images\": " + text + "}";
  text = std::regex_replace(text, std::regex(":\\s*null"), ": \"null\"");
  cv::FileStorage fs(
      text, cv::FileStorage::READ | cv::FileStorage::MEMORY | cv::FileStorage::FORMAT_JSON);
  const cv::FileNode list = fs["images"];
  std::map<std::string, vision::Detector> detectors;
  for (const cv::FileNode& r : list) {
    const std::string file = r["file"], kind = r["kind"], camera = r["camera_file"];
    const int tid = r["tid"];
    if (!detectors.count(camera))
      detectors.emplace(camera, vision::Detector(configFor(folder / camera)));
    const cv::Mat g = cv::imread((folder / file).string(), cv::IMREAD_GRAYSCALE);
    if (g.empty()) return *error = "cannot read " + (folder / file).string(), false;
    const vision::Detection d = detectors.at(camera).detect(g);
    if (static_cast<int>(r["positive"]) == 0) {
      ++s->negatives;
      if (d.far.found || d.near.found) ++s->false_pos, s->false_pos_files.push_back(file);
      continue;
    }
    for (const vision::Features* f : {&d.far, &d.near}) s->wrong_id += f->found && f->id != tid;
    double x0 = 1e9, x1 = -1e9, y0 = 1e9, y1 = -1e9;
    for (const char* c : {"tl", "tr", "bl", "br"}) {
      const cv::Point2d p = point(r["far"][c]["px"]);
      x0 = std::min(x0, p.x), x1 = std::max(x1, p.x), y0 = std::min(y0, p.y),
      y1 = std::max(y1, p.y);
    }
    const double grow = 0.1 * (y1 - y0);
    auto onCan = [&](const vision::Features& f) {
      const cv::Point2d m = 0.5 * (f.raw_tl + f.raw_br);
      return m.x >= x0 - grow && m.x <= x1 + grow && m.y >= y0 - grow && m.y <= y1 + grow;
    };
    for (const vision::Features* f : {&d.far, &d.near}) s->off_can += f->found && !onCan(*f);
    const vision::Features& f = kind == "far" ? d.far : d.near;
    Count& c = kind == "far" ? s->far : s->near;
    Row row;
    row.file = file, row.kind = kind, row.condition = static_cast<std::string>(r["condition"]);
    row.bin_lo = r["bin"][0], row.bin_hi = r["bin"][1];
    ++c.n;
    if (!f.found || f.id != tid || !onCan(f)) {
      s->missed.push_back(file);
      s->rows.push_back(row);
      continue;
    }
    ++c.detected;
    row.detected = true;
    const cv::FileNode t = r[kind];
    row.err = {cv::norm(f.tl - point(t["tl"]["ideal"])), cv::norm(f.br - point(t["br"]["ideal"]))};
    c.err.insert(c.err.end(), row.err.begin(), row.err.end());
    s->raw_err.push_back(cv::norm(f.raw_tl - point(t["tl"]["px"])));
    s->raw_err.push_back(cv::norm(f.raw_br - point(t["br"]["px"])));
    // gross: TL or BR farther than max(8 px, 10 % of the box's height TL-BL), as evaluate.py
    const double height = std::abs(point(t["bl"]["px"]).y - point(t["tl"]["px"]).y);
    row.gross = std::max(row.err[0], row.err[1]) > std::max(8.0, 0.1 * height);
    s->gross += row.gross;
    row.depth_err = 100 * std::abs(f.depth / static_cast<double>(t["depth"]) - 1);
    s->rows.push_back(row);
  }
  return true;
}

inline void printHeadline(const char* name, const SetScore& s) {
  const std::vector<double> all = s.allErrors();
  std::printf(
      "%s: far %d/%d, near %d/%d, corner error median %.2f px p90 %.2f px (raw median %.2f px "
      "p90 %.2f px, gross %d), wrong IDs %d, off-can boxes %d, false positives %d/%d\n",
      name, s.far.detected, s.far.n, s.near.detected, s.near.n, quantile(all, 0.5),
      quantile(all, 0.9), quantile(s.raw_err, 0.5), quantile(s.raw_err, 0.9), s.gross, s.wrong_id,
      s.off_can, s.false_pos, s.negatives);
}

// Markdown tables, one per kind: condition x distance bin, each cell "detected/n, corner error
// median / p90 px, depth error median %".
inline void printTable(const SetScore& s) {
  const std::vector<std::string> conds = {"clean",  "noise",     "jpeg",      "blur",
                                          "uneven", "highlight", "distortion"};
  for (const std::string kind : {"far", "near"}) {
    std::vector<std::pair<double, double>> bins;
    for (const Row& r : s.rows)
      if (r.kind == kind &&
          std::find(bins.begin(), bins.end(), std::make_pair(r.bin_lo, r.bin_hi)) == bins.end())
        bins.emplace_back(r.bin_lo, r.bin_hi);
    std::sort(bins.begin(), bins.end());
    std::printf("\n| %s |", kind.c_str());
    for (const auto& b : bins) std::printf(" %.2f-%.2f m |", b.first, b.second);
    std::printf(" all |\n|---|");
    for (size_t i = 0; i <= bins.size(); ++i) std::printf("---|");
    std::printf("\n");
    for (size_t c = 0; c <= conds.size(); ++c) {
      std::printf("| %s |", c < conds.size() ? conds[c].c_str() : "all");
      for (size_t b = 0; b <= bins.size(); ++b) {
        int n = 0, det = 0;
        std::vector<double> err, depth;
        for (const Row& r : s.rows) {
          if (r.kind != kind || (c < conds.size() && r.condition != conds[c])) continue;
          if (b < bins.size() && (r.bin_lo != bins[b].first || r.bin_hi != bins[b].second))
            continue;
          ++n;
          if (!r.detected) continue;
          ++det;
          err.insert(err.end(), r.err.begin(), r.err.end());
          depth.push_back(r.depth_err);
        }
        if (n == 0)
          std::printf(" |");
        else if (det == 0)
          std::printf(" 0/%d |", n);
        else
          std::printf(" %d/%d, %.2f / %.1f px, %.1f %% |", det, n, quantile(err, 0.5),
                      quantile(err, 0.9), quantile(depth, 0.5));
      }
      std::printf("\n");
    }
  }
}

// Scores the committed subset in `folder` and holds its pinned figures: at least `far` and
// `near` boxes detected, corner error median and p90 at most those given, no wrong ID, no box
// off the can, no false positive (and enough images of each kind to mean something).
inline void expectSubsetHolds(const char* name, const fs::path& folder, int far, int near,
                              double median, double p90) {
  SetScore s;
  std::string error;
  ASSERT_TRUE(scoreSet(folder, &s, &error)) << error;
  for (const std::string& f : s.missed) std::printf("  missed: %s\n", f.c_str());
  printHeadline(name, s);
  const std::vector<double> all = s.allErrors();
  ASSERT_GE(s.far.n, 15);
  ASSERT_GE(s.near.n, 10);
  ASSERT_GE(s.negatives, 4);
  EXPECT_GE(s.far.detected, far);
  EXPECT_GE(s.near.detected, near);
  EXPECT_LE(quantile(all, 0.5), median);
  EXPECT_LE(quantile(all, 0.9), p90);
  EXPECT_EQ(s.wrong_id, 0);
  EXPECT_EQ(s.off_can, 0);
  EXPECT_EQ(s.false_pos, 0);
}

}  // namespace visgrasp::outside
