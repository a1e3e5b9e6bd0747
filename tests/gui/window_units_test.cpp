// The window's pieces without the engine loop: the zh_TW translation (complete, and loaded it
// changes the strings), the language choice, the latency statistics and tuning profiles.
#ifdef VISGRASP_HAVE_APP
#include <gtest/gtest.h>

#include <QApplication>
#include <QFile>
#include <QRegularExpression>
#include <QTemporaryDir>
#include <QTranslator>
#include <QXmlStreamReader>
#include <cmath>

#include "app/profile.h"
#include "app/status_panel.h"
#include "app/translation.h"
#include "app/tuning_panel.h"
#include "runtime/engine.h"
#include "sim/scenario.h"
#include "sim/sim_run.h"
#include "visgrasp_paths.h"

namespace {
const QString kTsFile = QStringLiteral(VISGRASP_RESOURCE_DIR "/../translations/visgrasp_zh_TW.ts");
}

TEST(Translation, ZhTwHasNoUnfinishedOrEmptyEntries) {
  QFile f(kTsFile);
  ASSERT_TRUE(f.open(QIODevice::ReadOnly)) << kTsFile.toStdString();
  QXmlStreamReader xml(&f);
  int messages = 0, unfinished = 0, empty = 0;
  QString source;
  while (!xml.atEnd()) {
    xml.readNext();
    if (!xml.isStartElement()) continue;
    if (xml.name() == QLatin1String("source")) {
      source = xml.readElementText();
    } else if (xml.name() == QLatin1String("translation")) {
      ++messages;
      const QString type = xml.attributes().value("type").toString();
      if (type == "unfinished") {
        ++unfinished;
        ADD_FAILURE() << "unfinished: " << source.toStdString();
      }
      const QString text = xml.readElementText(QXmlStreamReader::IncludeChildElements).trimmed();
      if (text.isEmpty() && type != "vanished" && type != "obsolete") {
        ++empty;
        ADD_FAILURE() << "empty translation: " << source.toStdString();
      }
    }
  }
  ASSERT_FALSE(xml.hasError()) << xml.errorString().toStdString();
  EXPECT_GT(messages, 200);  // the window's, the plots' and the serial link's strings
  EXPECT_EQ(unfinished, 0);
  EXPECT_EQ(empty, 0);
}

TEST(Translation, LoadingZhTwChangesTheWindowStrings) {
  const char* ctx = "visgrasp::app::MainWindow";
  EXPECT_EQ(QCoreApplication::translate(ctx, "EMERGENCY STOP"), QString("EMERGENCY STOP"));
  QTranslator translator;
  ASSERT_TRUE(visgrasp::app::loadTranslation(translator, "zh_TW"));
  QCoreApplication::installTranslator(&translator);
  EXPECT_EQ(QCoreApplication::translate(ctx, "EMERGENCY STOP"), QString::fromUtf8("緊急停止"));
  EXPECT_EQ(QCoreApplication::translate("visgrasp::plot::TickChart", "Feature error"),
            QString::fromUtf8("特徵誤差"));
  EXPECT_EQ(QCoreApplication::translate("visgrasp::robot::SerialLink", "streaming"),
            QString::fromUtf8("串流中"));
  // Placeholders survive translation.
  EXPECT_EQ(QCoreApplication::translate("visgrasp::app::StatusPanel", "engine %1 Hz").arg(30),
            QString::fromUtf8("引擎 30 Hz"));
  QCoreApplication::removeTranslator(&translator);
  EXPECT_EQ(QCoreApplication::translate(ctx, "EMERGENCY STOP"), QString("EMERGENCY STOP"));
  QTranslator none;
  EXPECT_FALSE(visgrasp::app::loadTranslation(none, "xx_YY"));
}

TEST(Translation, TheArbitersEventsReachTheLogTranslated) {
  // Every event of a grasp (switches with their reasons, the grasp's steps), and the safety
  // switch of an emergency stop: English as the arbiter wrote it without a translation, and
  // translated with zh_TW, the arguments kept.
  visgrasp::Scenario sc =
      visgrasp::loadScenario(std::string(VISGRASP_RESOURCE_DIR) + "/scenarios/demo.yaml");
  sc.params.setFromText("sim.camera", "ideal", "test");
  std::vector<visgrasp::BehaviorEvent> events = visgrasp::runScenario(sc).events;
  ASSERT_GE(events.size(), 5u);
  visgrasp::Arbiter stop(visgrasp::RobotModel::fromParams(sc.params),
                         visgrasp::CameraModel::fromParams(sc.params),
                         visgrasp::BehaviorConfig::fromParams(sc.params));
  visgrasp::SafetyInputs estop;
  estop.estop = true;
  stop.tick({}, {}, estop, 0.0, 1 / 30.0);
  for (const auto& e : stop.takeEvents()) events.push_back(e);
  for (const auto& e : events) EXPECT_EQ(visgrasp::eventText(e).toStdString(), e.text());
  QTranslator translator;
  ASSERT_TRUE(visgrasp::app::loadTranslation(translator, "zh_TW"));
  QCoreApplication::installTranslator(&translator);
  const QRegularExpression han(QStringLiteral("[\\x{4e00}-\\x{9fff}]"));
  for (const auto& e : events) {
    const QString zh = visgrasp::eventText(e);
    EXPECT_TRUE(zh.contains(han)) << e.text() << " -> " << zh.toStdString();
    visgrasp::BehaviorEvent reason = e;  // a switch's reason on its own
    reason.kind = "reason";
    EXPECT_TRUE(visgrasp::eventText(reason).contains(han)) << e.text();
    for (const std::string& a : e.message.args)
      EXPECT_TRUE(zh.contains(QString::fromStdString(a))) << e.text() << " -> " << zh.toStdString();
  }
  QCoreApplication::removeTranslator(&translator);
}

TEST(Translation, TheControllersStatusIsShownTranslated) {
  using visgrasp::ControlStatus;
  const ControlStatus all[] = {ControlStatus::Ok,
                               ControlStatus::Saturated,
                               ControlStatus::JointAtBound,
                               ControlStatus::SlowingNearSingularity,
                               ControlStatus::StoppedAtSingularity,
                               ControlStatus::InvalidInput};
  auto tr = [](const char* s) { return QCoreApplication::translate("visgrasp::status", s); };
  QTranslator translator;
  ASSERT_TRUE(visgrasp::app::loadTranslation(translator, "zh_TW"));
  QCoreApplication::installTranslator(&translator);
  const QRegularExpression han(QStringLiteral("[\\x{4e00}-\\x{9fff}]"));
  for (ControlStatus s : all) {
    EXPECT_TRUE(tr(visgrasp::statusName(s)).contains(han)) << visgrasp::statusName(s);
    EXPECT_TRUE(tr(visgrasp::statusText(s)).contains(han)) << visgrasp::statusText(s);
  }
  QCoreApplication::removeTranslator(&translator);
  EXPECT_EQ(tr(visgrasp::statusName(ControlStatus::Ok)).toStdString(), "ok");
}

TEST(Translation, LanguageFromTheSettingElseTheSystemLocale) {
  using visgrasp::app::chooseLanguage;
  EXPECT_EQ(chooseLanguage("en", "zh_TW"), "en");
  EXPECT_EQ(chooseLanguage("zh_TW", "de_DE"), "zh_TW");
  EXPECT_EQ(chooseLanguage("", "zh_TW"), "zh_TW");
  EXPECT_EQ(chooseLanguage("system", "zh_HK"), "zh_TW");
  EXPECT_EQ(chooseLanguage("system", "zh_CN"), "en");  // no Simplified Chinese translation
  EXPECT_EQ(chooseLanguage("", "fr_FR"), "en");
}

TEST(StatusPanel, LatencyMedianAndPercentileByNearestRank) {
  std::deque<double> d;
  for (int i = 100; i >= 1; --i) d.push_back(i);  // 1..100 ms, in any order
  const auto s = visgrasp::app::latencyStats(d);
  EXPECT_EQ(s.count, 100);
  EXPECT_DOUBLE_EQ(s.median, 50.0);  // ceil(0.5 * 100) = 50th smallest
  EXPECT_DOUBLE_EQ(s.p95, 95.0);
  d = {7.0};
  EXPECT_DOUBLE_EQ(visgrasp::app::latencyStats(d).p95, 7.0);
  EXPECT_EQ(visgrasp::app::latencyStats({}).count, 0);
}

TEST(Profile, SavesAndLoadsGainsAndDesiredFeatures) {
  QTemporaryDir tmp;
  const QString path = tmp.filePath("profile.yaml");
  visgrasp::ParamSet p;
  p.set("far.k_v", 1.75);
  p.set("near.k_theta2", 0.125);
  p.set("far.law", 1);
  p.set("camera.lx", 600.0);  // not a tuning family: not in the profile
  visgrasp::DesiredFeatures d;
  d.far = Eigen::Vector4d(250.5, 138.25, 386.0, 338.75);
  d.far_tilt = -0.1;
  QString error;
  ASSERT_TRUE(visgrasp::app::saveProfile(path, p, d, &error)) << error.toStdString();

  visgrasp::ParamSet q;
  visgrasp::DesiredFeatures e;
  ASSERT_TRUE(visgrasp::app::loadProfile(path, &q, &e, &error)) << error.toStdString();
  EXPECT_DOUBLE_EQ(q.get("far.k_v"), 1.75);
  EXPECT_DOUBLE_EQ(q.get("near.k_theta2"), 0.125);
  EXPECT_EQ(q.getChoice("far.law"), "dls");
  EXPECT_DOUBLE_EQ(q.get("camera.lx"), visgrasp::ParamSet().get("camera.lx"));
  EXPECT_TRUE(e.far.isApprox(d.far));
  EXPECT_DOUBLE_EQ(e.far_tilt, -0.1);
  EXPECT_FALSE(e.hasNear());

  // A bad file names itself.
  QFile bad(tmp.filePath("bad.yaml"));
  ASSERT_TRUE(bad.open(QIODevice::WriteOnly));
  bad.write("%YAML:1.0\n---\nfar:\n   k_v: 99\n");
  bad.close();
  EXPECT_FALSE(visgrasp::app::loadProfile(bad.fileName(), &q, &e, &error));
  EXPECT_TRUE(error.contains("bad.yaml")) << error.toStdString();
  EXPECT_TRUE(error.contains("far.k_v")) << error.toStdString();
}

TEST(TuningPanel, MarksModifiedValuesAndRefusesOutOfRange) {
  visgrasp::app::TuningPanel panel;
  panel.setBaseline(visgrasp::ParamSet());
  int edits = 0;
  QObject::connect(&panel, &visgrasp::app::TuningPanel::paramsEdited, [&] { ++edits; });
  EXPECT_FALSE(panel.isMarkedModified("near.k_v"));
  ASSERT_TRUE(panel.setValue("near.k_v", 2.0));
  EXPECT_TRUE(panel.isMarkedModified("near.k_v"));
  EXPECT_EQ(edits, 1);
  QString error;
  EXPECT_FALSE(panel.setValue("near.k_v", 1e6, &error));
  EXPECT_TRUE(error.contains("near.k_v")) << error.toStdString();
  EXPECT_DOUBLE_EQ(panel.params().get("near.k_v"), 2.0);
  panel.resetAllToDefaults();
  EXPECT_FALSE(panel.isMarkedModified("near.k_v"));
  EXPECT_DOUBLE_EQ(panel.params().get("near.k_v"), visgrasp::findParam("near.k_v")->def);
}

#endif  // VISGRASP_HAVE_APP
