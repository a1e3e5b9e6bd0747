#pragma once
// Test frames whose content says which frame they are (a disk whose x position encodes the
// index), real videos written with cv::VideoWriter, and small file helpers.
#include <gtest/gtest.h>

#include <QByteArray>
#include <QFile>
#include <QString>
#include <cmath>
#include <filesystem>
#include <opencv2/imgproc.hpp>
#include <opencv2/videoio.hpp>
#include <string>

namespace visgrasp::runtime::test {

inline const cv::Size kSize(160, 120);

// Disk centre x for frame i: 20 + 4 (i mod 25) px, so frames stay distinguishable for 25 frames.
inline double diskX(long i) {
  return 20.0 + 4.0 * static_cast<double>(i % 25);
}

// Frame i: grey 50 background, a horizontal ramp band at the top, a disk of grey 220 at
// (diskX(i), 70), radius 10.
inline cv::Mat patternFrame(long i, cv::Size size = kSize) {
  cv::Mat m(size, CV_8UC1, cv::Scalar(50));
  for (int x = 0; x < size.width; ++x)
    m(cv::Rect(x, 0, 1, 20)).setTo(cv::Scalar(x * 255 / (size.width - 1)));
  cv::circle(m, cv::Point(static_cast<int>(diskX(i)), 70), 10, cv::Scalar(220), -1, cv::LINE_8);
  return m;
}

// x centroid of the bright pixels below the ramp band (the disk), px.
inline double diskCentroidX(const cv::Mat& grey) {
  cv::Mat bright;
  cv::threshold(grey(cv::Rect(0, 25, grey.cols, grey.rows - 25)), bright, 135, 255,
                cv::THRESH_BINARY);
  const cv::Moments mo = cv::moments(bright, true);
  return mo.m00 > 0 ? mo.m10 / mo.m00 : NAN;
}

inline double meanAbsDiff(const cv::Mat& a, const cv::Mat& b) {
  cv::Mat d;
  cv::absdiff(a, b, d);
  return cv::mean(d)[0];
}

// Writes n pattern frames as an MJPG AVI (colour frames when `colour`, to exercise conversion).
inline void writeVideo(const std::string& path, int n, double fps, bool colour = true) {
  cv::VideoWriter w(path, cv::CAP_FFMPEG, cv::VideoWriter::fourcc('M', 'J', 'P', 'G'), fps, kSize,
                    colour);
  ASSERT_TRUE(w.isOpened()) << path;
  for (int i = 0; i < n; ++i) {
    cv::Mat f = patternFrame(i);
    if (colour) cv::cvtColor(f, f, cv::COLOR_GRAY2BGR);
    w.write(f);
  }
}

inline void writeBytes(const QString& path, const QByteArray& bytes) {
  QFile f(path);
  ASSERT_TRUE(f.open(QIODevice::WriteOnly | QIODevice::Truncate)) << path.toStdString();
  ASSERT_EQ(f.write(bytes), bytes.size());
}

// Deterministic non-media bytes.
inline QByteArray garbage(int n) {
  QByteArray b(n, '\0');
  for (int i = 0; i < n; ++i) b[i] = static_cast<char>((i * 7919 + 13) % 251);
  return b;
}

inline void truncateFile(const QString& path, double fraction) {
  const auto size = std::filesystem::file_size(path.toStdString());
  std::filesystem::resize_file(path.toStdString(), static_cast<std::uintmax_t>(size * fraction));
}

}  // namespace visgrasp::runtime::test
