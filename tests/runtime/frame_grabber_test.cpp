// The grabber keeps only the newest frame and counts what it overwrote, with the slot driven
// directly (exact accounting) and with a real GStreamer source on the grabbing thread.
#include "runtime/frame_grabber.h"

#include <gtest/gtest.h>

#include <QCoreApplication>
#include <QEventLoop>
#include <QTemporaryDir>
#include <QTimer>

#include "runtime_fixture.h"

namespace visgrasp::runtime {
namespace {

Frame frameNo(long i) {
  return Frame{test::patternFrame(i), i, i * 0.01};
}

std::unique_ptr<FrameSource> openedSource(const QString& uri) {
  QString error;
  auto s = makeFrameSource(uri, &error);
  EXPECT_TRUE(s) << error.toStdString();
  if (s && !s->open(&error)) {
    ADD_FAILURE() << error.toStdString();
    return nullptr;
  }
  return s;
}

const char* const kFinitePipeline =
    "gst:videotestsrc num-buffers=30 ! video/x-raw,width=160,height=120 ! videoconvert ! appsink";

TEST(FrameGrabber, NewestFrameWinsAndOverwrittenFramesCountAsDropped) {
  FrameGrabber g(nullptr);
  int ready = 0;
  QObject::connect(&g, &FrameGrabber::frameReady, [&] { ++ready; });  // same thread: direct

  EXPECT_FALSE(g.takeNewest());
  g.offer(frameNo(0));
  g.offer(frameNo(1));
  g.offer(frameNo(2));
  EXPECT_EQ(ready, 1);  // one notification for a slot that went from empty to full
  auto f = g.takeNewest();
  ASSERT_TRUE(f);
  EXPECT_EQ(f->index, 2);
  EXPECT_EQ(test::meanAbsDiff(f->grey, test::patternFrame(2)), 0.0);
  EXPECT_EQ(g.dropped(), 2);
  EXPECT_EQ(g.delivered(), 3);
  EXPECT_FALSE(g.takeNewest());  // each frame is handed out once

  g.offer(frameNo(3));
  EXPECT_EQ(ready, 2);
  EXPECT_EQ(g.takeNewest()->index, 3);
  EXPECT_EQ(g.dropped(), 2);  // taken in time: not dropped
  for (long i = 4; i < 10; ++i) g.offer(frameNo(i));
  EXPECT_EQ(g.takeNewest()->index, 9);
  EXPECT_EQ(g.dropped(), 7);
  EXPECT_EQ(g.delivered(), 10);
  EXPECT_EQ(ready, 3);
}

TEST(FrameGrabber, RefusesNonLiveSources) {
  QTemporaryDir tmp;
  const QString path = tmp.filePath("clip.avi");
  test::writeVideo(path.toStdString(), 3, 25.0);
  FrameGrabber g(openedSource("file:" + path));
  QString error;
  EXPECT_FALSE(g.start(&error));
  EXPECT_TRUE(error.contains("not a live source")) << error.toStdString();
  FrameGrabber none(nullptr);
  EXPECT_FALSE(none.start(&error));
}

// Watches a grabber's finished() (connect before start(): the signal is queued to this
// thread); wait() runs the event loop until it arrives, or 20 s pass (a failure).
class FinishWatch {
 public:
  explicit FinishWatch(FrameGrabber& g) {
    QObject::connect(&g, &FrameGrabber::finished, &loop_, [this] {
      done_ = true;
      loop_.quit();
    });
  }
  bool wait() {
    if (!done_) {
      QTimer::singleShot(20000, &loop_, &QEventLoop::quit);
      loop_.exec();
    }
    return done_;
  }

 private:
  QEventLoop loop_;
  bool done_ = false;
};

TEST(FrameGrabber, ConsumerThatNeverKeepsUpGetsOnlyTheLastFrame) {
  if (!openCvHasGStreamer()) GTEST_SKIP() << "OpenCV without GStreamer";
  FrameGrabber g(openedSource(kFinitePipeline));
  QString source_error;
  QObject::connect(&g, &FrameGrabber::sourceError, [&](const QString& e) { source_error = e; });
  FinishWatch watch(g);
  QString error;
  ASSERT_TRUE(g.start(&error)) << error.toStdString();
  ASSERT_TRUE(watch.wait());
  EXPECT_FALSE(g.running());
  EXPECT_TRUE(source_error.contains("after 30 frames")) << source_error.toStdString();
  EXPECT_EQ(g.delivered(), 30);
  auto f = g.takeNewest();
  ASSERT_TRUE(f);
  EXPECT_EQ(f->index, 29);
  EXPECT_EQ(g.dropped(), 29);
}

TEST(FrameGrabber, EventLoopConsumerAccountsForEveryFrame) {
  if (!openCvHasGStreamer()) GTEST_SKIP() << "OpenCV without GStreamer";
  FrameGrabber g(openedSource(kFinitePipeline));
  std::vector<long> taken;
  int empty_notifications = 0;
  QObject::connect(&g, &FrameGrabber::frameReady, [&] {  // queued: emitted on the grab thread
    if (auto f = g.takeNewest())
      taken.push_back(f->index);
    else
      ++empty_notifications;
  });
  FinishWatch watch(g);
  QString error;
  ASSERT_TRUE(g.start(&error)) << error.toStdString();
  ASSERT_TRUE(watch.wait());
  // The frameReady of the last frame was queued before finished, so the slot is empty now.
  EXPECT_FALSE(g.takeNewest());
  EXPECT_EQ(g.delivered(), 30);
  EXPECT_EQ(static_cast<long>(taken.size()) + g.dropped(), 30);
  EXPECT_EQ(empty_notifications, 0);
  ASSERT_FALSE(taken.empty());
  EXPECT_EQ(taken.back(), 29);
  for (size_t k = 1; k < taken.size(); ++k) EXPECT_LT(taken[k - 1], taken[k]);
}

TEST(FrameGrabber, StopEndsAnEndlessLiveSource) {
  if (!openCvHasGStreamer()) GTEST_SKIP() << "OpenCV without GStreamer";
  FrameGrabber g(openedSource(
      "gst:videotestsrc is-live=true ! video/x-raw,width=160,height=120,framerate=100/1 ! "
      "videoconvert ! appsink"));
  int finished = 0;
  QObject::connect(&g, &FrameGrabber::finished, [&] { ++finished; });
  QEventLoop loop;
  QObject::connect(&g, &FrameGrabber::frameReady, &loop, &QEventLoop::quit);
  QString error;
  ASSERT_TRUE(g.start(&error)) << error.toStdString();
  EXPECT_FALSE(g.start(&error));  // once only
  QTimer::singleShot(20000, &loop, &QEventLoop::quit);
  loop.exec();
  ASSERT_GE(g.delivered(), 1);
  g.stop();
  EXPECT_FALSE(g.running());
  const long delivered = g.delivered();
  QCoreApplication::processEvents();
  EXPECT_EQ(finished, 1);
  EXPECT_EQ(g.delivered(), delivered);  // the thread is gone
  g.stop();                             // twice is fine
}

}  // namespace
}  // namespace visgrasp::runtime
