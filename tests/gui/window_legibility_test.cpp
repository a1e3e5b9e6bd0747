// Legibility and the smaller things of issue 17, offscreen against the real window: legends
// readable at 1024 width, the video's share at 1024x700, Connect on screen, Qt's own strings in
// Traditional Chinese, --help without a display, the Source dialog's port, the replay slider and
// label, Export all.
#ifdef VISGRASP_HAVE_APP
#include <gtest/gtest.h>

#include <QDir>
#include <QDockWidget>
#include <QFileDialog>
#include <QFileInfo>
#include <QLabel>
#include <QLegend>
#include <QLegendMarker>
#include <QProcess>
#include <QPushButton>
#include <QSettings>
#include <QSlider>
#include <QSplitter>
#include <QTabWidget>
#include <QTemporaryDir>
#include <QTest>
#include <QTranslator>

#include "app/desired_panel.h"
#include "app/main_window.h"
#include "app/plots_panel.h"
#include "app/replay_bar.h"
#include "app/serial_panel.h"
#include "app/source_dialog.h"
#include "app/tuning_panel.h"
#include "app/translation.h"
#include "plot/tick_chart.h"
#include "plot/video_view.h"
#include "window_helpers.h"

using visgrasp::app::MainWindow;
using namespace visgrasp::testing;

namespace {

class Legibility : public WindowTest {
 protected:
  QTemporaryDir tmp_;
};

// A small window as a 1024x700 screen gives it, laid out.
void smallWindow(MainWindow& w) {
  w.resize(1024, 700);
  w.show();
  QTest::qWait(100);  // the deferred dock sizes
  QApplication::processEvents();
}

}  // namespace

TEST_F(Legibility, EveryLegendEntryIsReadableAt1024Width) {
  MainWindow w(demoOptions());
  smallWindow(w);
  ASSERT_TRUE(waitOpened(w));
  ASSERT_TRUE(ticksShown(w, 60));
  w.plotsPanel()->flush();
  for (auto* chart : w.plotsPanel()->charts()) {
    chart->replot();
    QApplication::processEvents();
    const char* kind = visgrasp::plot::chartKindName(chart->kind());
    auto* legend = w.plotsPanel()->findChild<QLabel*>(QStringLiteral("legend_%1").arg(kind));
    ASSERT_NE(legend, nullptr) << kind;
    EXPECT_TRUE(legend->isVisible()) << kind;
    EXPECT_TRUE(legend->wordWrap()) << kind;
    // Every entry's whole name, and the label tall enough for its wrapped lines.
    ASSERT_FALSE(chart->legend()->markers().isEmpty()) << kind;
    for (QLegendMarker* m : chart->legend()->markers()) {
      QString name = m->label().toHtmlEscaped();
      name.replace(' ', "&nbsp;");
      EXPECT_TRUE(legend->text().contains(name)) << kind << ": " << m->label().toStdString();
    }
    EXPECT_LE(legend->heightForWidth(legend->width()), legend->height() + 1) << kind;
    EXPECT_GE(legend->width(), 150) << kind;
  }
}

TEST_F(Legibility, TheVideoKeepsAUsableShareAt1024x700AndConnectIsOnScreen) {
  MainWindow w(demoOptions());
  smallWindow(w);
  ASSERT_TRUE(waitOpened(w));
  auto* splitter = w.findChild<QSplitter*>("central_splitter");
  ASSERT_NE(splitter, nullptr);
  const QList<int> sizes = splitter->sizes();
  ASSERT_EQ(sizes.size(), 2);
  EXPECT_GE(double(sizes[0]) / (sizes[0] + sizes[1]), 0.4)
      << "video " << sizes[0] << " px, plots " << sizes[1] << " px";
  // The Robot link dock, raised: its Connect button is on screen.
  for (auto* d : w.findChildren<QDockWidget*>())
    if (d->objectName() == "dock_serial") d->raise();
  QApplication::processEvents();
  QPushButton* connect = nullptr;
  for (auto* b : w.serialPanel()->findChildren<QPushButton*>())
    if (b->text() == "Connect") connect = b;
  ASSERT_NE(connect, nullptr);
  EXPECT_TRUE(connect->isVisible());
  EXPECT_FALSE(connect->visibleRegion().isEmpty()) << "Connect is scrolled out of the dock";
}

TEST_F(Legibility, NoUnitIsClippedOnTheTuningPages) {
  MainWindow w(demoOptions());
  smallWindow(w);
  ASSERT_TRUE(waitOpened(w));
  auto* tabs = w.tuningPanel()->findChild<QTabWidget*>();
  ASSERT_NE(tabs, nullptr);
  int units = 0;
  for (int t = 0; t < tabs->count(); ++t) {
    tabs->setCurrentIndex(t);
    QApplication::processEvents();
    for (QLabel* l : tabs->widget(t)->findChildren<QLabel*>()) {
      const QString text = l->text();
      if (text.isEmpty() || text.contains('<') || !l->isVisible()) continue;
      // Every label (names and units) is at least as wide as its text.
      EXPECT_GE(l->width(), l->fontMetrics().horizontalAdvance(text))
          << tabs->tabText(t).toStdString() << ": " << text.toStdString();
      ++units;
    }
  }
  EXPECT_GT(units, 20);
}

TEST_F(Legibility, QtsOwnStringsComeInTraditionalChinese) {
  QTranslator qt;
  ASSERT_TRUE(visgrasp::app::loadQtTranslation(qt, "zh_TW"))
      << "no qtbase_zh_TW.qm (Debian: qt6-translations-l10n)";
  QCoreApplication::installTranslator(&qt);
  const QString cancel = QCoreApplication::translate("QPlatformTheme", "Cancel");
  QCoreApplication::removeTranslator(&qt);
  EXPECT_NE(cancel, "Cancel");
  EXPECT_TRUE(cancel.contains(QChar(0x53D6))) << cancel.toStdString();  // 取消
}

#ifdef VISGRASP_GUI_PATH
TEST_F(Legibility, HelpWorksWithoutADisplay) {
  QProcess p;
  QProcessEnvironment env = QProcessEnvironment::systemEnvironment();
  env.remove("DISPLAY");
  env.remove("WAYLAND_DISPLAY");
  env.insert("QT_QPA_PLATFORM", "xcb");  // a platform that needs a display
  p.setProcessEnvironment(env);
  p.start(VISGRASP_GUI_PATH, {"--help"});
  ASSERT_TRUE(p.waitForFinished(20000));
  EXPECT_EQ(p.exitCode(), 0) << p.readAllStandardError().toStdString();
  EXPECT_TRUE(p.readAllStandardOutput().contains("--scenario"));
}
#endif

TEST_F(Legibility, TheSourceDialogProposesTheSerialPanelsPort) {
  MainWindow w(demoOptions());
  w.show();
  ASSERT_TRUE(waitOpened(w));
  const QString port = tmp_.filePath("ttyROBOT");
  w.serialPanel()->setPort(port);
  actionNamed(w, "Source and robot…")->trigger();
  auto* d = shownDialog<visgrasp::app::SourceDialog>(w);
  ASSERT_NE(d, nullptr);
  EXPECT_EQ(d->serialPort(), port);
}

TEST_F(Legibility, AClickOnTheReplayGrooveJumpsThereAndTheLabelAgreesWithTheStatusBar) {
  QTemporaryDir tmp;
  const QString run = tmp.filePath("run");
  {
    visgrasp::Engine e;
    ASSERT_TRUE(e.open("sim:" + visgrasp::app::demoScenario(), "sim", visgrasp::Pace::Fast));
    ASSERT_TRUE(e.startRecording(run));
    for (int i = 0; i < 100; ++i) ASSERT_TRUE(e.tickOnce());
    e.stopRecording();
  }
  auto o = demoOptions();
  o.source = "run:" + run;
  MainWindow w(o);
  w.resize(1600, 1000);
  w.show();
  ASSERT_TRUE(waitOpened(w));
  visgrasp::app::ReplayBar* bar = w.replayBar();
  ASSERT_TRUE(QTest::qWaitFor([&] { return bar->currentFrame() == 0; }, 5000));
  QSlider* s = bar->slider();
  QTest::mouseClick(s, Qt::LeftButton, {}, QPoint(int(s->width() * 0.8), s->height() / 2));

  ASSERT_TRUE(QTest::qWaitFor([&] { return bar->currentFrame() > 50 && !bar->seeking(); }, 10000))
      << "the click moved to frame " << bar->currentFrame();
  EXPECT_NEAR(bar->currentFrame(), 79, 6);
  const long f = bar->currentFrame();
  ASSERT_TRUE(QTest::qWaitFor(
      [&] { return w.shownSnapshot() && w.shownSnapshot()->record.frame == f; }, 5000));
  w.redraw();
  QLabel* label = nullptr;
  for (auto* l : bar->findChildren<QLabel*>()) label = l;
  ASSERT_NE(label, nullptr);
  EXPECT_TRUE(label->text().startsWith(QStringLiteral("frame %1 /").arg(f)))
      << label->text().toStdString();
  EXPECT_TRUE(label->text().contains(QString::number(f / 30.0, 'f', 2) + " s"))
      << label->text().toStdString();
}

TEST_F(Legibility, ExportAllCreatesTheFolderAndConfirms) {
  MainWindow w(demoOptions());
  w.show();
  ASSERT_TRUE(waitOpened(w));
  ASSERT_TRUE(ticksShown(w, 10));
  const QString dir = tmp_.filePath("new-plots");
  QString text;
  bool error = true;
  QObject::connect(w.plotsPanel(), &visgrasp::app::PlotsPanel::exported,
                   [&](const QString& t, bool e) { text = t, error = e; });
  w.plotsPanel()->askExportAll();
  auto* d = shownDialog<QFileDialog>(w);
  ASSERT_NE(d, nullptr);
  d->setDirectory(tmp_.path());
  d->selectFile("new-plots");  // typed: a folder that does not exist yet
  QMetaObject::invokeMethod(d, "accept");
  ASSERT_TRUE(QTest::qWaitFor([&] { return !text.isEmpty(); }, 5000));
  EXPECT_FALSE(error) << text.toStdString();
  EXPECT_TRUE(QFileInfo(dir + "/error.png").isFile()) << text.toStdString();
  EXPECT_TRUE(text.contains(dir)) << text.toStdString();
  EXPECT_TRUE(w.messageLine()->isVisible());
}

#endif  // VISGRASP_HAVE_APP

#ifdef VISGRASP_HAVE_APP
// zh_TW: a tuning row keeps its key (profiles and the CLI use it) and shows the parameter
// table's description translated; every row of every page has its translation.
TEST_F(Legibility, TuningTooltipsKeepTheKeyAndTranslateTheDescription) {
  QTranslator zh;
  ASSERT_TRUE(visgrasp::app::loadTranslation(zh, "zh_TW"));
  QCoreApplication::installTranslator(&zh);
  visgrasp::app::TuningPanel panel;
  QCoreApplication::removeTranslator(&zh);
  QLabel* k_v = nullptr;
  int rows = 0;
  for (QLabel* l : panel.findChildren<QLabel*>()) {
    const QString tip = l->toolTip();
    if (!tip.startsWith("<b>")) continue;
    const QString key = tip.mid(3, tip.indexOf("</b>") - 3);
    const visgrasp::ParamDef* d = visgrasp::findParam(key.toStdString());
    ASSERT_NE(d, nullptr) << "the tooltip's key is not the parameter's: " << tip.toStdString();
    EXPECT_EQ(l->text(), key.mid(key.indexOf('.') + 1)) << "the key is translated";
    EXPECT_FALSE(tip.contains(QString::fromStdString(d->description).toHtmlEscaped()))
        << "untranslated: " << tip.toStdString();
    if (key == "far.k_v") k_v = l;
    ++rows;
  }
  EXPECT_GT(rows, 60);
  ASSERT_NE(k_v, nullptr);
  EXPECT_TRUE(k_v->toolTip().contains(QStringLiteral("遠距接近：底盤速度 v_B 的增益")))
      << k_v->toolTip().toStdString();
  EXPECT_TRUE(k_v->toolTip().contains(QStringLiteral("0 至 20 1/s")))
      << k_v->toolTip().toStdString();
}
#endif  // VISGRASP_HAVE_APP

#ifdef VISGRASP_HAVE_APP
// The first picture of the window (before any event, the source still opening) is the layout
// with the video saying what is coming, not a black area; a failed source says nothing is open.
TEST_F(Legibility, TheFirstPictureShowsTheLayoutAndWhatTheVideoIsWaitingFor) {
  MainWindow w(demoOptions(true));
  w.resize(1600, 1000);
  EXPECT_EQ(w.videoView()->placeholder(), "Starting the simulator (demo)…");
  EXPECT_TRUE(w.videoView()->frame().isNull());
  const QImage first = w.grab().toImage();  // painted as the first show paints it
  // Light pixels (the placeholder's text) in the middle of the video's dark area.
  const QRect video(w.videoView()->mapTo(&w, QPoint(0, 0)), w.videoView()->size());
  ASSERT_GT(video.width(), 200);
  const QRect middle(video.center() - QPoint(video.width() / 3, 20),
                     QSize(2 * video.width() / 3, 40));
  int text = 0, dark = 0;
  for (int y = middle.top(); y <= middle.bottom(); ++y)
    for (int x = middle.left(); x <= middle.right(); ++x) {
      const int g = qGray(first.pixel(x, y));
      text += g > 150;
      dark += g < 60;
    }
  EXPECT_GT(text, 100) << "no placeholder text in the video's first picture";
  EXPECT_GT(dark, text) << "the video's area is not the letterbox's dark grey";
  // The rest of the layout is painted too: the toolbar and the tuning dock are light.
  int light = 0;
  for (int y = 0; y < first.height(); y += 10)
    for (int x = 0; x < first.width(); x += 10) light += qGray(first.pixel(x, y)) > 200;
  EXPECT_GT(light, first.width() * first.height() / 100 / 3) << "the window is mostly dark";

  w.show();
  ASSERT_TRUE(waitOpened(w));
  ASSERT_TRUE(QTest::qWaitFor([&] { return !w.videoView()->frame().isNull(); }, 10000));
  w.openSource("sim:" + tmp_.filePath("no-such.yaml"), "sim", true);
  ASSERT_TRUE(QTest::qWaitFor([&] { return w.videoView()->frame().isNull() &&
                                           w.videoView()->placeholder().startsWith("Nothing open");
                              },
                              5000))
      << w.videoView()->placeholder().toStdString();
}
#endif  // VISGRASP_HAVE_APP

#ifdef VISGRASP_HAVE_APP
#include <QValueAxis>

// At 1024x700: the Desired features dock shows both lines of each set (corners, camera tilt),
// and no vertical axis title of the small charts is elided (Qt Charts cuts a title longer than
// its axis).
TEST_F(Legibility, TheDesiredDockAndTheChartsAxisTitlesAreWholeAt1024x700) {
  MainWindow w(demoOptions());
  smallWindow(w);
  ASSERT_TRUE(waitOpened(w));
  ASSERT_TRUE(ticksShown(w, 30));
  w.plotsPanel()->flush();
  QApplication::processEvents();
  int sets = 0;
  for (QLabel* l : w.desiredPanel()->findChildren<QLabel*>()) {
    if (!l->text().contains("camera tilt")) continue;
    ++sets;
    // Two lines (its text's height), both within what the dock shows of the label.
    const int text_height = l->sizeHint().height();
    EXPECT_GT(text_height, 1.5 * l->fontMetrics().height()) << l->text().toStdString();
    EXPECT_GE(l->visibleRegion().boundingRect().height(), text_height) << l->text().toStdString();
    EXPECT_GE(l->height(), text_height) << l->text().toStdString();
    for (auto* b : l->parentWidget()->findChildren<QPushButton*>())
      EXPECT_LE(l->geometry().bottom(), b->geometry().top())
          << "the " << b->text().toStdString() << " button covers " << l->text().toStdString();
  }
  EXPECT_EQ(sets, 2);
  for (auto* chart : w.plotsPanel()->charts()) {
    chart->replot();
    const double room = chart->plotArea().height();
    ASSERT_GT(room, 40) << visgrasp::plot::chartKindName(chart->kind());
    for (QAbstractAxis* axis : chart->axes(Qt::Vertical)) {
      const QFontMetrics fm(axis->titleFont());
      EXPECT_LE(fm.horizontalAdvance(axis->titleText()), room)
          << visgrasp::plot::chartKindName(chart->kind()) << ": '"
          << axis->titleText().toStdString() << "' in " << room << " px";
    }
  }
}
#endif  // VISGRASP_HAVE_APP
