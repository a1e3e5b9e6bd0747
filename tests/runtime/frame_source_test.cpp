// Frame sources against real files, folders, pipelines and (absent) devices.
#include "runtime/frame_source.h"

#include <gtest/gtest.h>

#include <QDir>
#include <QFileInfo>
#include <QTemporaryDir>
#include <opencv2/imgcodecs.hpp>

#include "runtime_fixture.h"

namespace visgrasp::runtime {
namespace {

using test::diskCentroidX;
using test::diskX;
using test::patternFrame;

std::unique_ptr<FrameSource> openSource(const QString& uri, QString* error) {
  auto s = makeFrameSource(uri, error);
  if (s && !s->open(error)) return nullptr;
  return s;
}

TEST(FileSource, ReadsEveryFrameInOrderAsGrey) {
  QTemporaryDir tmp;
  const QString path = tmp.filePath("clip.avi");
  test::writeVideo(path.toStdString(), 20, 25.0, /*colour=*/true);
  QString error;
  auto s = openSource("file:" + path, &error);
  ASSERT_TRUE(s) << error.toStdString();
  EXPECT_FALSE(s->live());
  EXPECT_EQ(s->frameCount(), 20);
  EXPECT_DOUBLE_EQ(s->frameRate(), 25.0);
  for (long i = 0; i < 20; ++i) {
    auto f = s->read(&error);
    ASSERT_TRUE(f) << "frame " << i << ": " << error.toStdString();
    EXPECT_EQ(f->grey.type(), CV_8UC1);
    EXPECT_EQ(f->grey.size(), test::kSize);
    EXPECT_EQ(f->index, i);
    EXPECT_NEAR(f->stamp, i / 25.0, 1e-3);
    EXPECT_NEAR(diskCentroidX(f->grey), diskX(i), 1.0) << "frame " << i;
    EXPECT_LT(test::meanAbsDiff(f->grey, patternFrame(i)), 3.0) << "frame " << i;
  }
  EXPECT_FALSE(s->read(&error));
  EXPECT_TRUE(error.isEmpty()) << error.toStdString();
}

TEST(FileSource, SeeksToAFrame) {
  QTemporaryDir tmp;
  const QString path = tmp.filePath("clip.avi");
  test::writeVideo(path.toStdString(), 20, 25.0);
  QString error;
  auto s = openSource("file:" + path, &error);
  ASSERT_TRUE(s) << error.toStdString();
  ASSERT_TRUE(s->seek(13));
  auto f = s->read(&error);
  ASSERT_TRUE(f) << error.toStdString();
  EXPECT_EQ(f->index, 13);
  EXPECT_NEAR(diskCentroidX(f->grey), diskX(13), 1.0);
  EXPECT_FALSE(s->seek(20));
  EXPECT_FALSE(s->seek(-1));
}

TEST(FileSource, RefusesMissingFileNamingIt) {
  QTemporaryDir tmp;
  const QString path = tmp.filePath("nothere.avi");
  QString error;
  EXPECT_FALSE(openSource("file:" + path, &error));
  EXPECT_TRUE(error.contains(path)) << error.toStdString();
  EXPECT_TRUE(error.contains("no such file")) << error.toStdString();
}

TEST(FileSource, RefusesGarbageAsUnopenable) {
  QTemporaryDir tmp;
  const QString path = tmp.filePath("garbage.avi");
  test::writeBytes(path, test::garbage(20000));
  QString error;
  EXPECT_FALSE(openSource("file:" + path, &error));
  EXPECT_TRUE(error.contains(path)) << error.toStdString();
  EXPECT_TRUE(error.contains("cannot open")) << error.toStdString();
}

TEST(FileSource, RefusesVideoWithoutFrames) {
  QTemporaryDir tmp;
  const QString path = tmp.filePath("empty.avi");
  test::writeVideo(path.toStdString(), 0, 25.0);
  QString error;
  EXPECT_FALSE(openSource("file:" + path, &error));
  EXPECT_TRUE(error.contains(path)) << error.toStdString();
  EXPECT_TRUE(error.contains("no frames") || error.contains("cannot open")) << error.toStdString();
}

TEST(FileSource, ReportsDecodeFailureOfTruncatedVideo) {
  QTemporaryDir tmp;
  const QString path = tmp.filePath("cut.avi");
  test::writeVideo(path.toStdString(), 20, 25.0);
  test::truncateFile(path, 0.5);
  QString error;
  auto s = openSource("file:" + path, &error);
  ASSERT_TRUE(s) << error.toStdString();  // the header and the first frames are intact
  long n = 0;
  while (s->read(&error)) ++n;
  EXPECT_GT(n, 0);
  EXPECT_LT(n, 20);
  EXPECT_TRUE(error.contains(path)) << error.toStdString();
  EXPECT_TRUE(error.contains(QString("decode failure at frame %1 of 20").arg(n)))
      << error.toStdString();
}

TEST(ImagesSource, ReadsNaturalOrderAndSkipsUnreadableByName) {
  QTemporaryDir tmp;
  const QDir d(tmp.path());
  ASSERT_TRUE(cv::imwrite(d.filePath("img1.png").toStdString(), patternFrame(1)));
  cv::Mat colour;
  cv::cvtColor(patternFrame(2), colour, cv::COLOR_GRAY2BGR);
  ASSERT_TRUE(cv::imwrite(d.filePath("img2.png").toStdString(), colour));
  ASSERT_TRUE(cv::imwrite(d.filePath("img10.png").toStdString(), patternFrame(10)));
  test::writeBytes(d.filePath("img3.png"), test::garbage(500));  // not a PNG at all
  ASSERT_TRUE(cv::imwrite(d.filePath("img4.png").toStdString(), patternFrame(4)));
  test::truncateFile(d.filePath("img4.png"), 0.3);  // a PNG signature, then cut short
  test::writeBytes(d.filePath("notes.txt"), "not an image");

  QString error;
  auto s = openSource("images:" + tmp.path() + "?fps=10", &error);
  ASSERT_TRUE(s) << error.toStdString();
  EXPECT_EQ(s->frameCount(), 4);  // img1 img2 img4 img10; img3 refused by its signature
  EXPECT_DOUBLE_EQ(s->frameRate(), 10.0);
  QStringList warnings = s->takeWarnings();
  ASSERT_EQ(warnings.size(), 1);
  EXPECT_TRUE(warnings[0].contains("img3.png")) << warnings[0].toStdString();

  const long expect_index[] = {0, 1, 3};
  const long expect_pattern[] = {1, 2, 10};
  for (int k = 0; k < 3; ++k) {
    auto f = s->read(&error);
    ASSERT_TRUE(f) << error.toStdString();
    EXPECT_EQ(f->index, expect_index[k]);
    EXPECT_DOUBLE_EQ(f->stamp, expect_index[k] / 10.0);
    EXPECT_EQ(f->grey.type(), CV_8UC1);
    EXPECT_EQ(test::meanAbsDiff(f->grey, patternFrame(expect_pattern[k])), 0.0);
  }
  EXPECT_FALSE(s->read(&error));
  EXPECT_TRUE(error.isEmpty());
  warnings = s->takeWarnings();
  ASSERT_EQ(warnings.size(), 1);
  EXPECT_TRUE(warnings[0].contains("img4.png")) << warnings[0].toStdString();

  ASSERT_TRUE(s->seek(3));
  auto f = s->read(&error);
  ASSERT_TRUE(f);
  EXPECT_EQ(f->index, 3);
}

TEST(ImagesSource, RefusesMissingOrEmptyFolder) {
  QTemporaryDir tmp;
  QString error;
  EXPECT_FALSE(openSource("images:" + tmp.filePath("nope"), &error));
  EXPECT_TRUE(error.contains("no such folder")) << error.toStdString();
  test::writeBytes(tmp.filePath("readme.txt"), "x");
  EXPECT_FALSE(openSource("images:" + tmp.path(), &error));
  EXPECT_TRUE(error.contains(tmp.path()) && error.contains("no image files"))
      << error.toStdString();
  EXPECT_FALSE(makeFrameSource("images:" + tmp.path() + "?fps=-3", &error));
  EXPECT_TRUE(error.contains("fps")) << error.toStdString();
}

TEST(CameraSource, ReportsAbsentDeviceClearly) {
  if (QFileInfo::exists("/dev/video0")) GTEST_SKIP() << "/dev/video0 exists on this machine";
  QString error;
  auto s = makeFrameSource("camera:0", &error);
  ASSERT_TRUE(s) << error.toStdString();
  EXPECT_TRUE(s->live());
  EXPECT_FALSE(s->open(&error));
  EXPECT_TRUE(error.contains("camera:0") && error.contains("/dev/video0")) << error.toStdString();
  EXPECT_FALSE(s->read(&error));
  EXPECT_FALSE(error.isEmpty());
}

TEST(CameraSource, RejectsNonNumericIndex) {
  QString error;
  EXPECT_FALSE(makeFrameSource("camera:front", &error));
  EXPECT_TRUE(error.contains("integer")) << error.toStdString();
}

TEST(GstSource, ReadsVideoTestSrcUntilThePipelineEnds) {
  QString error;
  auto s = makeFrameSource(
      "gst:videotestsrc num-buffers=12 ! video/x-raw,width=160,height=120 ! videoconvert ! "
      "appsink",
      &error);
  ASSERT_TRUE(s) << error.toStdString();
  EXPECT_TRUE(s->live());
  if (!openCvHasGStreamer()) {
    EXPECT_FALSE(s->open(&error));
    EXPECT_TRUE(error.contains("without GStreamer")) << error.toStdString();
    return;
  }
  ASSERT_TRUE(s->open(&error)) << error.toStdString();
  double last = -1.0;
  for (long i = 0; i < 12; ++i) {
    auto f = s->read(&error);
    ASSERT_TRUE(f) << "frame " << i << ": " << error.toStdString();
    EXPECT_EQ(f->grey.type(), CV_8UC1);
    EXPECT_EQ(f->grey.size(), cv::Size(160, 120));
    EXPECT_EQ(f->index, i);
    EXPECT_GE(f->stamp, last);
    last = f->stamp;
  }
  EXPECT_FALSE(s->read(&error));
  EXPECT_TRUE(error.contains("after 12 frames")) << error.toStdString();
  EXPECT_FALSE(s->read(&error));  // stays failed, no crash
  EXPECT_FALSE(error.isEmpty());
}

TEST(GstSource, RefusesBrokenPipelines) {
  if (!openCvHasGStreamer()) GTEST_SKIP() << "OpenCV without GStreamer (covered above)";
  QString error;
  EXPECT_FALSE(openSource("gst:nosuchelement_xyz ! appsink", &error));
  EXPECT_TRUE(error.contains("could not start")) << error.toStdString();
  EXPECT_FALSE(openSource("gst:videotestsrc ! fakesink", &error));
  EXPECT_TRUE(error.contains("appsink")) << error.toStdString();
}

TEST(MakeFrameSource, ListsValidSchemesForUnknownOne) {
  QString error;
  EXPECT_FALSE(makeFrameSource("ftp:x", &error));
  for (const char* s : {"file:", "images:", "camera:", "gst:", "run:", "sim:"})
    EXPECT_TRUE(error.contains(s)) << error.toStdString();
  EXPECT_FALSE(makeFrameSource("/tmp/clip.avi", &error));
  EXPECT_TRUE(error.contains("no scheme")) << error.toStdString();
  EXPECT_FALSE(makeFrameSource("file:", &error));
  EXPECT_TRUE(error.contains("nothing after")) << error.toStdString();
}

TEST(MakeFrameSource, LeavesSimToTheEngine) {
  QString error;
  EXPECT_FALSE(makeFrameSource("sim:grasp_basic", &error));
  EXPECT_EQ(error, "sim: sources are opened by the engine");
}

}  // namespace
}  // namespace visgrasp::runtime
