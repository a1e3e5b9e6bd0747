// Run folders: record, replay (frames, stamps, rows, events, config), a run killed with
// SIGKILL mid-recording, and corrupt or foreign folders.
#include "runtime/recorder.h"

#include <gtest/gtest.h>

#include <QCoreApplication>
#include <QDateTime>
#include <QDir>
#include <QFileInfo>
#include <QJsonDocument>
#include <QJsonObject>
#include <QProcess>
#include <QTemporaryDir>
#include <cstdio>

#include "runtime_fixture.h"
#include "visgrasp_paths.h"

namespace visgrasp::runtime {
namespace {

using test::patternFrame;

TickRecord tickNo(long i) {
  TickRecord r;
  r.time = 0.04 * i + 0.001;
  r.frame = i;
  r.far_found = i % 2 == 0;
  r.features = Eigen::Vector4d(10.5 + i, 20.25, 30.0 - i, 40.125);
  r.desired = Eigen::Vector4d(80, 60, 90, 60);
  r.u = Command(0.01 * i, -0.02, 0.0, 0.001 * i);
  r.behavior = i < 5 ? Behavior::Search : Behavior::ApproachFar;
  r.error_norm1 = 3.5 * i;
  return r;
}

// A parameter set that differs from the defaults in one real parameter.
ParamSet modifiedParams(std::string* name) {
  ParamSet p;
  for (const ParamDef& d : paramTable()) {
    if (d.type == ParamType::Real && d.max > d.min) {
      const double v = d.def == d.max ? d.min : (d.def + d.max) / 2.0;
      p.set(d.name, v);
      *name = d.name;
      break;
    }
  }
  return p;
}

RunInfo infoFor(const QString& source) {
  RunInfo info;
  info.source = source;
  info.robot = "test_bot";
  info.scenario = "unit_scenario";
  info.frame_size = test::kSize;
  info.frame_rate = 25.0;
  return info;
}

QJsonObject readJson(const QString& path) {
  QFile f(path);
  EXPECT_TRUE(f.open(QIODevice::ReadOnly)) << path.toStdString();
  return QJsonDocument::fromJson(f.readAll()).object();
}

void expectSameRow(const TickRecord& a, const TickRecord& b) {
  EXPECT_DOUBLE_EQ(a.time, b.time);
  EXPECT_EQ(a.frame, b.frame);
  EXPECT_EQ(a.far_found, b.far_found);
  EXPECT_EQ(a.behavior, b.behavior);
  for (int k = 0; k < 4; ++k) {
    EXPECT_DOUBLE_EQ(a.features[k], b.features[k]);
    EXPECT_DOUBLE_EQ(a.u[k], b.u[k]);
  }
  EXPECT_DOUBLE_EQ(a.error_norm1, b.error_norm1);
}

// Records n ticks into tmp/run; returns the folder.
QString recordRun(const QTemporaryDir& tmp, long n, ParamSet params = {}) {
  const QString dir = tmp.filePath("run");
  Recorder rec(dir, infoFor("sim:unit"), params);
  QString error;
  rec.event(0.0, "behavior", "idle -> search: start");
  for (long i = 0; i < n; ++i) {
    EXPECT_TRUE(rec.record(Frame{patternFrame(i), i, 0.0}, tickNo(i), &error))
        << error.toStdString();
  }
  rec.event(0.5, "link", "lost, \"robot\" silent\nfor 500 ms");
  EXPECT_TRUE(rec.stop(&error)) << error.toStdString();
  EXPECT_EQ(rec.ticks(), n);
  return dir;
}

TEST(Recorder, RoundTripReplaysFramesStampsRowsAndEvents) {
  QTemporaryDir tmp;
  std::string changed;
  const ParamSet params = modifiedParams(&changed);
  ASSERT_FALSE(changed.empty());
  const QDateTime before = QDateTime::currentDateTimeUtc().addMSecs(-1);
  const QString dir = recordRun(tmp, 15, params);
  const QDir d(dir);

  const QJsonObject run = readJson(d.filePath("run.json"));
  EXPECT_EQ(run["visgrasp_version"].toString(), VISGRASP_VERSION);
  EXPECT_EQ(run["source"].toString(), "sim:unit");
  EXPECT_EQ(run["robot"].toString(), "test_bot");
  EXPECT_EQ(run["scenario"].toString(), "unit_scenario");
  EXPECT_EQ(run["frame_width"].toInt(), 160);
  EXPECT_EQ(run["frame_height"].toInt(), 120);
  EXPECT_EQ(run["frame_rate"].toDouble(), 25.0);
  EXPECT_EQ(run["ticks"].toInt(), 15);
  EXPECT_TRUE(run["finished"].toBool());
  const QDateTime start = QDateTime::fromString(run["start_time"].toString(), Qt::ISODateWithMs);
  const QDateTime end = QDateTime::fromString(run["end_time"].toString(), Qt::ISODateWithMs);
  ASSERT_TRUE(start.isValid() && end.isValid());
  EXPECT_EQ(start.timeSpec(), Qt::UTC);
  EXPECT_LE(before, start);
  EXPECT_LE(start, end);
  EXPECT_LE(end, QDateTime::currentDateTimeUtc());

  // config.yaml is the ParamSet snapshot as ParamSet::saveFile writes it, and loads back.
  params.saveFile(tmp.filePath("expected.yaml").toStdString());
  QFile expected(tmp.filePath("expected.yaml")), written(d.filePath("config.yaml"));
  ASSERT_TRUE(expected.open(QIODevice::ReadOnly) && written.open(QIODevice::ReadOnly));
  EXPECT_EQ(written.readAll(), expected.readAll());
  ParamSet loaded;
  loaded.loadFile(d.filePath("config.yaml").toStdString());
  EXPECT_EQ(loaded.get(changed), params.get(changed));

  int truncated = -1;
  const auto events = readEvents(d.filePath("events.csv"), &truncated);
  EXPECT_EQ(truncated, 0);
  ASSERT_EQ(events.size(), 2u);
  EXPECT_EQ(events[0].kind, "behavior");
  EXPECT_EQ(events[0].text, "idle -> search: start");
  EXPECT_DOUBLE_EQ(events[1].time, 0.5);
  EXPECT_EQ(events[1].kind, "link");
  EXPECT_EQ(events[1].text, "lost, \"robot\" silent\nfor 500 ms");

  QString error;
  auto src = makeFrameSource("run:" + dir, &error);
  ASSERT_TRUE(src && src->open(&error)) << error.toStdString();
  auto* replay = dynamic_cast<RunSource*>(src.get());
  ASSERT_TRUE(replay);
  EXPECT_FALSE(replay->fromVideo());
  EXPECT_EQ(replay->frameCount(), 15);
  EXPECT_DOUBLE_EQ(replay->frameRate(), 25.0);
  ASSERT_EQ(replay->recordedTicks().size(), 15u);
  for (long i = 0; i < 15; ++i) {
    expectSameRow(replay->recordedTicks()[i], tickNo(i));
    auto f = replay->read(&error);
    ASSERT_TRUE(f) << error.toStdString();
    EXPECT_EQ(f->index, i);
    EXPECT_DOUBLE_EQ(f->stamp, tickNo(i).time);
    EXPECT_EQ(test::meanAbsDiff(f->grey, patternFrame(i)), 0.0) << "lossless frame " << i;
  }
  EXPECT_FALSE(replay->read(&error));
  EXPECT_TRUE(error.isEmpty());
  ASSERT_TRUE(replay->seek(7));
  auto f = replay->read(&error);
  ASSERT_TRUE(f);
  EXPECT_EQ(f->index, 7);
  EXPECT_EQ(test::meanAbsDiff(f->grey, patternFrame(7)), 0.0);
  EXPECT_FALSE(replay->seek(15));

  // video.avi holds the same frames within MJPG tolerance.
  auto video = makeFrameSource("file:" + d.filePath("video.avi"), &error);
  ASSERT_TRUE(video && video->open(&error)) << error.toStdString();
  EXPECT_EQ(video->frameCount(), 15);
  for (long i = 0; i < 15; ++i) {
    auto v = video->read(&error);
    ASSERT_TRUE(v) << error.toStdString();
    EXPECT_LT(test::meanAbsDiff(v->grey, patternFrame(i)), 3.0) << "video frame " << i;
  }
}

TEST(Recorder, RunWithoutFramesFolderReplaysFromVideo) {
  QTemporaryDir tmp;
  const QString dir = recordRun(tmp, 10);
  ASSERT_TRUE(QDir(dir + "/frames").removeRecursively());
  QString error;
  RunSource replay(dir);
  ASSERT_TRUE(replay.open(&error)) << error.toStdString();
  EXPECT_TRUE(replay.fromVideo());
  EXPECT_EQ(replay.frameCount(), 10);
  for (long i = 0; i < 10; ++i) {
    auto f = replay.read(&error);
    ASSERT_TRUE(f) << error.toStdString();
    EXPECT_EQ(f->index, i);
    EXPECT_DOUBLE_EQ(f->stamp, tickNo(i).time);
    EXPECT_LT(test::meanAbsDiff(f->grey, patternFrame(i)), 3.0);
  }
  EXPECT_FALSE(replay.read(&error));
  EXPECT_TRUE(error.isEmpty());
  ASSERT_TRUE(replay.seek(4));
  EXPECT_NEAR(test::diskCentroidX(replay.read(&error)->grey), test::diskX(4), 1.0);
}

TEST(Recorder, CorruptVideoInRunFolderIsRefusedNamingIt) {
  QTemporaryDir tmp;
  const QString dir = recordRun(tmp, 5);
  ASSERT_TRUE(QDir(dir + "/frames").removeRecursively());
  test::writeBytes(dir + "/video.avi", test::garbage(30000));
  QString error;
  RunSource replay(dir);
  EXPECT_FALSE(replay.open(&error));
  EXPECT_TRUE(error.contains(dir + "/video.avi")) << error.toStdString();
  EXPECT_TRUE(error.contains("cannot open")) << error.toStdString();
}

TEST(Recorder, CorruptFrameInRunFolderIsReportedByName) {
  QTemporaryDir tmp;
  const QString dir = recordRun(tmp, 5);
  test::writeBytes(dir + "/frames/000002.png", test::garbage(300));
  QString error;
  RunSource replay(dir);
  ASSERT_TRUE(replay.open(&error)) << error.toStdString();
  EXPECT_TRUE(replay.read(&error) && replay.read(&error));
  EXPECT_FALSE(replay.read(&error));
  EXPECT_TRUE(error.contains("frames/000002.png")) << error.toStdString();
}

TEST(Recorder, ForeignOrEmptyFoldersAreRefused) {
  QTemporaryDir tmp;
  QString error;
  RunSource missing(tmp.filePath("nope"));
  EXPECT_FALSE(missing.open(&error));
  EXPECT_TRUE(error.contains("no such folder")) << error.toStdString();
  RunSource plain(tmp.path());
  EXPECT_FALSE(plain.open(&error));
  EXPECT_TRUE(error.contains("no telemetry.csv")) << error.toStdString();
  test::writeBytes(tmp.filePath("telemetry.csv"), "time[s],frame\n1,2\n");
  EXPECT_FALSE(plain.open(&error));
  EXPECT_TRUE(error.contains("telemetry.csv")) << error.toStdString();
}

TEST(Recorder, RefusesNonEmptyFolderAndMismatchedFrames) {
  QTemporaryDir tmp;
  test::writeBytes(tmp.filePath("keep.txt"), "precious");
  EXPECT_THROW(Recorder(tmp.path(), infoFor("x"), ParamSet{}), ConfigError);

  Recorder rec(tmp.filePath("run"), infoFor("x"), ParamSet{});
  QString error;
  EXPECT_FALSE(
      rec.record(Frame{cv::Mat(50, 50, CV_8UC1, cv::Scalar(1)), 0, 0.0}, tickNo(0), &error));
  EXPECT_TRUE(error.contains("50x50") && error.contains("160x120")) << error.toStdString();
  EXPECT_FALSE(rec.record(Frame{cv::Mat(120, 160, CV_8UC3), 0, 0.0}, tickNo(0), &error));
  EXPECT_TRUE(error.contains("grey")) << error.toStdString();
  EXPECT_EQ(rec.ticks(), 0);
  ASSERT_TRUE(rec.stop(&error));
  EXPECT_FALSE(rec.record(Frame{patternFrame(0), 0, 0.0}, tickNo(0), &error));
  EXPECT_TRUE(error.contains("stopped")) << error.toStdString();
}

TEST(Recorder, FrameSizeComesFromTheFirstFrameWhenUnknown) {
  QTemporaryDir tmp;
  RunInfo info = infoFor("x");
  info.frame_size = cv::Size();
  Recorder rec(tmp.filePath("run"), info, ParamSet{});
  EXPECT_EQ(readJson(tmp.filePath("run/run.json"))["frame_width"].toInt(), 0);
  QString error;
  ASSERT_TRUE(rec.record(Frame{patternFrame(0), 0, 0.0}, tickNo(0), &error)) << error.toStdString();
  const QJsonObject run = readJson(tmp.filePath("run/run.json"));  // rewritten, run not stopped
  EXPECT_EQ(run["frame_width"].toInt(), 160);
  EXPECT_EQ(run["frame_height"].toInt(), 120);
  EXPECT_FALSE(run["finished"].toBool());
  EXPECT_FALSE(rec.record(Frame{cv::Mat(10, 10, CV_8UC1), 1, 0.0}, tickNo(1), &error));
}

TEST(Recorder, FrameWriteFailureIsReportedNotHidden) {
  QTemporaryDir tmp;
  const QString dir = tmp.filePath("run");
  Recorder rec(dir, infoFor("x"), ParamSet{});
  // frames/ replaced by a plain file: every frame write fails (ENOTDIR, even for root).
  ASSERT_TRUE(QDir(dir + "/frames").removeRecursively());
  test::writeBytes(dir + "/frames", "in the way");
  QString error;
  EXPECT_TRUE(rec.record(Frame{patternFrame(0), 0, 0.0}, tickNo(0), &error));  // queued
  EXPECT_FALSE(rec.stop(&error));
  EXPECT_TRUE(error.contains("frames/000000.png")) << error.toStdString();
  // The row was written all the same.
  EXPECT_EQ(readTelemetry((dir + "/telemetry.csv").toStdString()).size(), 1u);
}

TEST(Recorder, NewRunDirNamesByUtcTimeAndNeverReusesAFolder) {
  QTemporaryDir tmp;
  const QString first = newRunDir(tmp.path());
  EXPECT_TRUE(QFileInfo(first).fileName().startsWith("run-")) << first.toStdString();
  EXPECT_EQ(QFileInfo(first).fileName().size(), 19);  // run-YYYYMMDD-HHMMSS
  ASSERT_TRUE(QDir().mkpath(first));
  const QString second = newRunDir(tmp.path());
  if (QFileInfo(second).fileName().size() == 19) {
    EXPECT_NE(second, first);  // the clock moved on to the next second
  } else {
    EXPECT_EQ(second, first + "-2");
  }
}

TEST(Recorder, EventsReaderSkipsCutRowAndRejectsMalformedOnes) {
  QTemporaryDir tmp;
  const QString path = tmp.filePath("events.csv");
  test::writeBytes(path, "time[s],kind,text\n0.5,info,\"a, b\"\n1.25,error,\"cut sho");
  int truncated = 0;
  auto events = readEvents(path, &truncated);
  EXPECT_EQ(truncated, 1);
  ASSERT_EQ(events.size(), 1u);
  EXPECT_EQ(events[0].text, "a, b");
  test::writeBytes(path, "time[s],kind,text\nsoon,info,x\n");
  try {
    readEvents(path);
    ADD_FAILURE() << "no exception";
  } catch (const ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("events.csv:2"), std::string::npos) << e.what();
  }
}

// ---- a run killed with SIGKILL mid-recording ----

constexpr const char* kChildEnv = "VISGRASP_RECORD_UNTIL_KILLED";

// Not a test on its own: the child process of Recorder.RunKilledMidRecordingStillReplays. It
// records until killed, printing "tick N" after each recorded tick.
TEST(RecorderCrashHelper, RecordsUntilKilled) {
  if (qEnvironmentVariableIsEmpty(kChildEnv))
    GTEST_SKIP() << "helper process for Recorder.RunKilledMidRecordingStillReplays";
  Recorder rec(qEnvironmentVariable(kChildEnv), infoFor("sim:crash"), ParamSet{});
  QString error;
  for (long i = 0; i < 100000; ++i) {
    ASSERT_TRUE(rec.record(Frame{patternFrame(i), i, 0.0}, tickNo(i), &error))
        << error.toStdString();
    if (i % 5 == 0) rec.event(tickNo(i).time, "info", QString("tick %1, \"quoted\"").arg(i));
    std::printf("tick %ld\n", i);
    std::fflush(stdout);
  }
  FAIL() << "was not killed";
}

TEST(Recorder, RunKilledMidRecordingStillReplays) {
  QTemporaryDir tmp;
  const QString dir = tmp.filePath("run");
  QProcess child;
  QProcessEnvironment env = QProcessEnvironment::systemEnvironment();
  env.insert(kChildEnv, dir);
  child.setProcessEnvironment(env);
  child.start(QCoreApplication::applicationFilePath(),
              {"--gtest_filter=RecorderCrashHelper.RecordsUntilKilled"});
  ASSERT_TRUE(child.waitForStarted(10000)) << child.errorString().toStdString();
  // Kill once at least 20 ticks are on disk, wherever the child is at that moment.
  long seen = 0;
  QByteArray out;
  while (seen < 20 && child.state() == QProcess::Running) {
    child.waitForReadyRead(10000);
    out += child.readAllStandardOutput();
    seen = out.count("tick ");
  }
  ASSERT_GE(seen, 20) << out.toStdString() << child.readAllStandardError().toStdString();
  child.kill();  // SIGKILL
  ASSERT_TRUE(child.waitForFinished(10000));
  EXPECT_EQ(child.exitStatus(), QProcess::CrashExit);

  const QJsonObject run = readJson(dir + "/run.json");
  EXPECT_FALSE(run["finished"].toBool());
  EXPECT_TRUE(run["end_time"].isNull());

  QString error;
  RunSource replay(dir);
  ASSERT_TRUE(replay.open(&error)) << error.toStdString();
  EXPECT_FALSE(replay.fromVideo());
  const long frames = replay.frameCount();
  const long rows = static_cast<long>(replay.recordedTicks().size());
  EXPECT_GE(rows, seen);
  // Frames are queued before their row is written and written by the recorder's thread: at
  // most one frame more than rows, at most the queue (plus the frame being written) fewer.
  EXPECT_LE(frames, rows + 1) << frames << " frames, " << rows << " rows";
  EXPECT_GE(frames, rows - static_cast<long>(Recorder::kFrameQueue) - 1)
      << frames << " frames, " << rows << " rows";
  for (long i = 0; i < rows; ++i) expectSameRow(replay.recordedTicks()[i], tickNo(i));
  for (long i = 0; i < frames; ++i) {
    auto f = replay.read(&error);
    ASSERT_TRUE(f) << "frame " << i << ": " << error.toStdString();
    EXPECT_EQ(test::meanAbsDiff(f->grey, patternFrame(i)), 0.0) << "frame " << i;
    if (i < rows) {
      EXPECT_DOUBLE_EQ(f->stamp, tickNo(i).time);
    }
  }
  EXPECT_FALSE(replay.read(&error));
  EXPECT_TRUE(error.isEmpty()) << error.toStdString();

  int cut = 0;
  const auto events = readEvents(dir + "/events.csv", &cut);
  EXPECT_LE(cut, 1);
  EXPECT_GE(static_cast<long>(events.size()), seen / 5);
  for (size_t k = 0; k < events.size(); ++k)
    EXPECT_EQ(events[k].text, QString("tick %1, \"quoted\"").arg(5 * k));
}

}  // namespace
}  // namespace visgrasp::runtime
