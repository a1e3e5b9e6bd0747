#include "app/main_window.h"

#include <QActionGroup>
#include <QApplication>
#include <QCloseEvent>
#include <QDateTime>
#include <QDir>
#include <QDockWidget>
#include <QFileDialog>
#include <QFileInfo>
#include <QHBoxLayout>
#include <QKeyEvent>
#include <QLabel>
#include <QMenuBar>
#include <QMessageBox>
#include <QPlainTextEdit>
#include <QPushButton>
#include <QScreen>
#include <QScrollArea>
#include <QSettings>
#include <QSplitter>
#include <QStandardPaths>
#include <QStatusBar>
#include <QStyle>
#include <QToolBar>
#include <QToolButton>
#include <QVBoxLayout>

#include <utility>

#include "app/calibration_dialog.h"
#include "app/desired_panel.h"
#include "app/dialogs.h"
#include "app/plots_panel.h"
#include "app/profile.h"
#include "app/replay_bar.h"
#include "app/serial_panel.h"
#include "app/source_dialog.h"
#include "app/status_panel.h"
#include "app/tuning_panel.h"
#include "plot/video_view.h"
#include "runtime/recorder.h"
#include "visgrasp_paths.h"

namespace visgrasp::app {

namespace {

constexpr int kRedrawMs = 30;  // batches redraws: at most ~33 a second, whatever the tick rate

// What a window frame (title bar, borders) may add around the window, at most.
constexpr QSize kFrameAllowance(16, 48);

QString defaultRunParent() {
  return QDir::home().filePath("visgrasp-runs");
}

bool isRun(const QString& uri) {
  return uri.startsWith(QStringLiteral("run:"));
}

// What the video says while a source opens.
QString openingText(const QString& source) {
  const QString what = source.mid(source.indexOf(':') + 1);
  if (source.startsWith(QStringLiteral("sim:")))
    return MainWindow::tr("Starting the simulator (%1)…").arg(QFileInfo(what).baseName());
  if (isRun(source))
    return MainWindow::tr("Opening the recorded run %1…").arg(QFileInfo(what).fileName());
  if (source.startsWith(QStringLiteral("camera:")))
    return MainWindow::tr("Opening camera %1…").arg(what);
  return MainWindow::tr("Opening %1…").arg(source);
}

}  // namespace

QSize initialWindowSize(const QSize& available) {
  return QSize(1600, 1000).boundedTo(available - kFrameAllowance);
}

MainWindow::MainWindow(const WindowOptions& options, QWidget* parent)
    : QMainWindow(parent), options_(options) {
  setWindowTitle(tr("visgrasp — visual servoing and grasping"));
  setObjectName("visgrasp_main_window");
  setDockNestingEnabled(true);
  // The left column (tuning, desired features) runs the full height; the bottom docks sit under
  // the video and the plots only.
  setCorner(Qt::BottomLeftCorner, Qt::LeftDockWidgetArea);
  redraw_timer_.setSingleShot(true);
  redraw_timer_.setInterval(kRedrawMs);
  connect(&redraw_timer_, &QTimer::timeout, this, &MainWindow::redraw);
  qApp->installEventFilter(this);  // Esc: the emergency stop, from anywhere (eventFilter)

  // Central area: the video (with the message line and the replay bar) beside the plots.
  auto* splitter = new QSplitter(Qt::Horizontal, this);
  splitter->setObjectName("central_splitter");
  auto* left = new QWidget(splitter);
  auto* lv = new QVBoxLayout(left);
  lv->setContentsMargins(0, 0, 0, 0);
  lv->setSpacing(0);
  message_ = new QLabel(left);
  message_->setWordWrap(true);
  message_->setVisible(false);
  message_->setContentsMargins(8, 4, 8, 4);
  video_ = new plot::VideoView(left);
  replay_ = new ReplayBar(&host_, left);
  replay_->setVisible(false);
  lv->addWidget(message_);
  lv->addWidget(video_, 1);
  lv->addWidget(replay_);
  plots_ = new PlotsPanel(splitter);
  splitter->addWidget(left);
  splitter->addWidget(plots_);
  splitter->setStretchFactor(0, 1);
  splitter->setStretchFactor(1, 1);
  splitter->setSizes({560, 720});
  // The banner over the central area: the robot link lost, the robot held until Start.
  auto* central = new QWidget(this);
  auto* cv = new QVBoxLayout(central);
  cv->setContentsMargins(0, 0, 0, 0);
  cv->setSpacing(0);
  banner_ = new QWidget(central);
  banner_->setObjectName("banner");
  banner_->setAttribute(Qt::WA_StyledBackground);
  banner_->setStyleSheet(
      "QWidget#banner { background: #d0201a; }"
      "QWidget#banner QLabel { color: white; font-weight: bold; "
      "font-size: 14px; }");
  auto* bh = new QHBoxLayout(banner_);
  bh->setContentsMargins(12, 6, 12, 6);
  banner_text_ = new QLabel(banner_);
  banner_text_->setWordWrap(true);
  banner_start_ = new QPushButton(tr("Start"), banner_);
  banner_start_->setToolTip(tr("The operator's Start: the robot moves again"));
  bh->addWidget(banner_text_, 1);
  bh->addWidget(banner_start_);
  banner_->setVisible(false);
  cv->addWidget(banner_);
  cv->addWidget(splitter, 1);
  setCentralWidget(central);

  status_ = new StatusPanel(statusBar());
  buildDocks();
  buildActions();
  buildMenus();
  buildToolBar();

  Engine* e = host_.engine();
  connect(e, &Engine::snapshotReady, this, &MainWindow::onSnapshotReady, Qt::QueuedConnection);
  connect(
      e, &Engine::engineEvent, this,
      [this](double t, const QString& kind, const QString& text) {
        // The engine's event kinds, as the log shows them (the text comes translated).
        const QString label = kind == "switch"    ? tr("switch")
                              : kind == "safety"  ? tr("safety")
                              : kind == "grasp"   ? tr("grasp")
                              : kind == "reached" ? tr("reached")
                              : kind == "lost"    ? tr("target lost")
                              : kind == "robot"   ? tr("robot")
                              : kind == "link"    ? tr("link")
                              : kind == "source"  ? tr("source")
                                                  : kind;
        // The engine reports an e-stop at once and its behaviour layer again at the next tick:
        // a safety event repeating the last one is not logged twice.
        if (kind == "safety" && text == last_safety_) return;
        // Nor is the switch into safety that the e-stop causes: one e-stop, one line.
        if (kind == "switch" && engine()->emergencyStopped() && !last_safety_.isEmpty() &&
            text.endsWith(last_safety_))
          return;
        if (kind == "safety") last_safety_ = text;
        log(label, QStringLiteral("t=%1 s  %2").arg(t, 0, 'f', 2).arg(text));
        last_event_ = text;  // an outcome's reason is the event just before it
      },
      Qt::QueuedConnection);
  connect(
      e, &Engine::failed, this,
      [this](const QString& m) {
        log(tr("error"), m);
        showMessage(m, true);
      },
      Qt::QueuedConnection);
  connect(
      e, &Engine::finished, this, [this](const QString& outcome) { showOutcome(outcome); },
      Qt::QueuedConnection);
  connect(&host_, &EngineHost::opened, this, &MainWindow::onOpened);
  connect(&host_, &EngineHost::recordingChanged, this, [this](bool on, const QString& dir) {
    showRecording();
    if (on && current_run_) current_run_->recording = dir;
    log(tr("record"), on ? tr("recording into %1").arg(dir) : tr("recording closed"));
  });
  connect(&host_, &EngineHost::runningChanged, this, &MainWindow::updateActions);
  connect(&host_, &EngineHost::seekDone, this,
          [this](long, bool ok, const std::vector<TickRecord>& ticks) {
            // The plots show the re-run from its start to the frame sought, nothing after it.
            if (ok) plots_->setRecords(ticks);
            const SnapshotPtr s = engine()->latest();
            last_tick_ = s ? s->tick : -1;  // plotted with the re-run already
            onSnapshotReady();
            if (s && s->run == host_.currentRun())
              replay_->frameShown(s->record.frame, s->record.time);  // the bar's time too
          });

  connect(tuning_, &TuningPanel::paramsEdited, this, [this](const ParamSet& p) {
    engine()->setParams(p);
  });
  connect(tuning_, &TuningPanel::message, this, &MainWindow::showMessage);
  connect(tuning_, &TuningPanel::changed, this,
          [this](const QString& what) { log(tr("tuning"), what); });
  connect(desired_, &DesiredPanel::desiredEdited, this, [this](const DesiredFeatures& d) {
    engine()->setDesired(d);
    log(tr("desired"), tr("desired features sent to the engine"));
  });
  connect(desired_, &DesiredPanel::message, this, &MainWindow::showMessage);
  // The serial panel drives the run's robot link, the one connection to the robot.
  connect(serial_, &SerialPanel::connectRequested, this, [this] {
    const QString robot = QStringLiteral("serial:") + serial_->port();
    log(tr("link"), tr("the run's robot on %1 (nothing moves until Start)").arg(serial_->port()));
    openSource(host_.source(), robot, false);
  });
  connect(serial_, &SerialPanel::disconnectRequested, this, [this] {
    log(tr("link"), tr("the run's robot link closed"));
    openSource(host_.source(), host_.source().startsWith("sim:") ? "sim" : "none", false);
  });
  connect(e, &Engine::linkStateChanged, this, [this](const QString& state) {
    link_state_ = state;
    showLink();
  }, Qt::QueuedConnection);
  connect(e, &Engine::linkTraffic, serial_, &SerialPanel::addTraffic, Qt::QueuedConnection);
  connect(e, &Engine::linkHello, serial_, &SerialPanel::showHello, Qt::QueuedConnection);
  connect(e, &Engine::linkPortError, serial_, &SerialPanel::showPortError, Qt::QueuedConnection);
  connect(e, &Engine::linkStats, serial_, &SerialPanel::showStats, Qt::QueuedConnection);
  connect(runs_, &RunList::message, this, &MainWindow::showMessage);
  // Two or more runs selected: the plots overlay their curves; "Back to live" clears the choice.
  connect(runs_, &RunList::comparisonChanged, this, [this] {
    std::vector<plot::OverlayRun> overlay;
    const std::vector<size_t> rows = runs_->compared();
    if (rows.size() >= 2)
      for (size_t i : rows)
        overlay.push_back({tr("run %1").arg(i + 1), RunList::colour(i), runs_->runs()[i].curve});
    plots_->compare(overlay);
  });
  connect(plots_, &PlotsPanel::liveRequested, runs_, &RunList::clearComparison);
  connect(runs_, &RunList::rerunRequested, this, [this](const QString& dir) {
    play_when_open_ = true;  // the recorded frames again, with the gains as they are now
    openSource(QStringLiteral("run:") + dir, QStringLiteral("none"), false);
  });
  connect(banner_start_, &QPushButton::clicked, this, &MainWindow::startRun);

  // Within the screen's available area (a restored geometry too: restoreGeometry clamps it).
  const QRect available = screen()->availableGeometry();
  resize(initialWindowSize(available.size()));
  move(available.topLeft());
  if (options_.persist) restoreSettings();
  estop_bar_->setVisible(true);  // whatever a restored layout says
  QString source = options_.source, robot = options_.robot;
  if (options_.persist && source.isEmpty()) {
    QSettings st;
    source = st.value("source/uri").toString();
    robot = robot.isEmpty() ? st.value("robot/uri").toString() : robot;
  }
  if (source.isEmpty()) source = QStringLiteral("sim:") + demoScenario();
  if (robot.isEmpty()) robot = QStringLiteral("sim");
  openSource(source, robot, options_.autostart);
}

MainWindow::~MainWindow() {
  redraw_timer_.stop();
  engine()->emergencyStop();  // never leave a robot moving behind a closed window
}

void MainWindow::buildDocks() {
  auto makeDock = [this](const QString& title, const QString& name, QWidget* w,
                         Qt::DockWidgetArea area) {
    auto* d = new QDockWidget(title, this);
    d->setObjectName(name);
    d->setWidget(w);
    d->setFeatures(QDockWidget::DockWidgetMovable | QDockWidget::DockWidgetFloatable |
                   QDockWidget::DockWidgetClosable);
    addDockWidget(area, d);
    docks_ << d;
    return d;
  };
  // Tuning with the profile buttons.
  auto* tuning_box = new QWidget(this);
  auto* tv = new QVBoxLayout(tuning_box);
  tv->setContentsMargins(2, 2, 2, 2);
  tuning_ = new TuningPanel(tuning_box);
  tv->addWidget(tuning_, 1);
  auto* profile_row = new QHBoxLayout;
  auto* load = new QPushButton(tr("Load profile…"), tuning_box);
  auto* save = new QPushButton(tr("Save profile…"), tuning_box);
  profile_row->addWidget(load);
  profile_row->addWidget(save);
  tv->addLayout(profile_row);
  auto* tuning_dock = makeDock(tr("Tuning"), "dock_tuning", tuning_box, Qt::LeftDockWidgetArea);
  desired_ = new DesiredPanel(video_, this);
  auto* desired_dock =
      makeDock(tr("Desired features"), "dock_desired", desired_, Qt::LeftDockWidgetArea);
  splitDockWidget(tuning_dock, desired_dock, Qt::Vertical);
  resizeDocks({tuning_dock}, {370}, Qt::Horizontal);

  serial_ = new SerialPanel(this);
  auto* serial_scroll = new QScrollArea(this);  // the dock may be shorter than the panel
  serial_scroll->setWidget(serial_);
  serial_scroll->setWidgetResizable(true);
  serial_scroll->setFrameShape(QFrame::NoFrame);
  serial_scroll->setMinimumHeight(80);
  auto* serial_dock =
      makeDock(tr("Robot link"), "dock_serial", serial_scroll, Qt::BottomDockWidgetArea);
  log_ = new QPlainTextEdit(this);
  log_->setReadOnly(true);
  log_->setMaximumBlockCount(5000);
  auto* log_dock = makeDock(tr("Events"), "dock_events", log_, Qt::BottomDockWidgetArea);
  runs_ = new RunList(this);
  auto* runs_dock = makeDock(tr("Runs"), "dock_runs", runs_, Qt::BottomDockWidgetArea);
  runs_dock->setMinimumHeight(90);
  tabifyDockWidget(log_dock, serial_dock);
  tabifyDockWidget(log_dock, runs_dock);
  log_dock->raise();
  // Dock sizes apply once the window has its size.
  // Sensible minimum sizes: the tuning rows readable, the bottom docks a few lines tall.
  tuning_dock->setMinimumWidth(250);
  log_dock->setMinimumHeight(90);
  serial_dock->setMinimumHeight(90);
  QTimer::singleShot(0, this, [this, tuning_dock, desired_dock, log_dock] {
    if (restored_state_) return;
    // The left column takes less of a small window: the video keeps a usable share.
    const int left = width() < 1300 ? 270 : 360;
    resizeDocks({tuning_dock}, {left}, Qt::Horizontal);
    resizeDocks({log_dock}, {height() < 800 ? 120 : 150}, Qt::Vertical);
    const int desired_height = std::min(330, height() * 2 / 5);
    resizeDocks({tuning_dock, desired_dock}, {height() - 90 - desired_height, desired_height},
                Qt::Vertical);
    if (auto* sp = findChild<QSplitter*>("central_splitter")) {
      const int w = sp->width();
      sp->setSizes({w / 2, w - w / 2});
    }
  });

  // The buttons do what the File menu's actions do (built next).
  connect(load, &QPushButton::clicked, this, [this] { load_profile_action_->trigger(); });
  connect(save, &QPushButton::clicked, this, [this] { save_profile_action_->trigger(); });
}

void MainWindow::buildActions() {
  QStyle* st = style();
  source_action_ =
      new QAction(st->standardIcon(QStyle::SP_DirOpenIcon), tr("&Source and robot…"), this);
  source_action_->setShortcut(QKeySequence::Open);
  connect(source_action_, &QAction::triggered, this, &MainWindow::chooseSource);
  open_run_action_ = new QAction(tr("Open recorded &run…"), this);
  open_run_action_->setShortcut(QKeySequence(Qt::CTRL | Qt::SHIFT | Qt::Key_O));
  connect(open_run_action_, &QAction::triggered, this, &MainWindow::chooseRun);

  start_action_ = new QAction(st->standardIcon(QStyle::SP_MediaPlay), tr("Start"), this);
  start_action_->setToolTip(
      tr("Start the run (opens the source and the robot); after Stop, from the beginning"));
  connect(start_action_, &QAction::triggered, this, &MainWindow::startRun);
  restart_action_ = new QAction(tr("Restart"), this);
  restart_action_->setShortcut(QKeySequence(Qt::CTRL | Qt::Key_R));
  restart_action_->setToolTip(tr("Run the source again from its beginning (Ctrl+R)"));
  connect(restart_action_, &QAction::triggered, this, &MainWindow::restartRun);
  pause_action_ = new QAction(st->standardIcon(QStyle::SP_MediaPause), tr("Pause"), this);
  pause_action_->setShortcut(QKeySequence(Qt::Key_Space));
  pause_action_->setCheckable(true);  // checked while paused
  pause_action_->setToolTip(tr("Pause / resume (Space); the robot stops while paused"));
  connect(pause_action_, &QAction::triggered, this, &MainWindow::togglePause);
  stop_action_ = new QAction(st->standardIcon(QStyle::SP_MediaStop), tr("Stop"), this);
  stop_action_->setToolTip(tr("End the run and close the recording; Start runs it again"));
  connect(stop_action_, &QAction::triggered, this, &MainWindow::stopRun);
  record_action_ = new QAction(tr("● Record"), this);
  record_action_->setCheckable(true);
  record_action_->setToolTip(
      tr("Record the run (frames, telemetry, events) into a new folder in the recording "
         "folder, from the next tick; before Start: from the run's first tick"));
  connect(record_action_, &QAction::triggered, this, [this](bool on) {
    if (on)
      startRecording();
    else
      stopRecording();
  });
  record_folder_action_ = new QAction(tr("Recording folder…"), this);
  record_folder_action_->setToolTip(tr("Where new recordings go (the run goes on meanwhile)"));
  connect(record_folder_action_, &QAction::triggered, this, [this] {
    QDir().mkpath(recordingParent());
    askPath(this, PathKind::Folder, tr("Recording folder"), recordingParent(), {},
            [this](const QString& dir) { setRecordingParent(dir); });
  });
  step_fwd_action_ = new QAction(tr("Next frame"), this);
  step_fwd_action_->setShortcut(QKeySequence(Qt::Key_Right));
  connect(step_fwd_action_, &QAction::triggered, replay_, &ReplayBar::stepForward);
  step_back_action_ = new QAction(tr("Previous frame"), this);
  step_back_action_->setShortcut(QKeySequence(Qt::Key_Left));
  connect(step_back_action_, &QAction::triggered, replay_, &ReplayBar::stepBack);

  // E-stop: Esc anywhere in the application is seen by eventFilter (installed on qApp), which
  // calls the engine directly (thread-safe), whatever widget, dialog or popup has the keyboard.
  estop_action_ = new QAction(tr("EMERGENCY STOP"), this);
  estop_action_->setToolTip(tr("Emergency stop (Esc): zero velocity at once, latched"));
  connect(estop_action_, &QAction::triggered, this, &MainWindow::emergencyStop);
  clear_estop_action_ = new QAction(tr("Release emergency stop"), this);
  clear_estop_action_->setShortcut(QKeySequence(Qt::CTRL | Qt::SHIFT | Qt::Key_E));
  connect(clear_estop_action_, &QAction::triggered, this, &MainWindow::clearEmergencyStop);

  load_profile_action_ = new QAction(tr("Load tuning profile…"), this);
  save_profile_action_ = new QAction(tr("Save tuning profile…"), this);
  save_profile_action_->setShortcut(QKeySequence::Save);
  export_plots_action_ = new QAction(tr("Export all plots…"), this);
  connect(export_plots_action_, &QAction::triggered, plots_, &PlotsPanel::askExportAll);
  connect(plots_, &PlotsPanel::exported, this, [this](const QString& text, bool error) {
    log(tr("export"), text);
    showMessage(text, error);
  });
  calibrate_action_ = new QAction(tr("Camera calibration…"), this);
  connect(calibrate_action_, &QAction::triggered, this, [this] {
    auto* d = new CalibrationDialog([this] { return engine()->latest(); },
                                    [this] { return engine()->params(); }, this);
    connect(d, &CalibrationDialog::apply, this, [this](const ParamSet& p) {
      tuning_->setAll(p);
      log(tr("calibration"), tr("camera lx = %1 px, ly = %2 px applied")
                                 .arg(p.get("camera.lx"), 0, 'f', 2)
                                 .arg(p.get("camera.ly"), 0, 'f', 2));
    });
    showNonModal(d);
  });
  quit_action_ = new QAction(tr("&Quit"), this);
  quit_action_->setShortcut(QKeySequence::Quit);
  connect(quit_action_, &QAction::triggered, this, &QWidget::close);

  // Overlay layers of the video view.
  const std::pair<plot::VideoView::Layer, QString> layers[] = {
      {plot::VideoView::Candidates, tr("Corner candidates")},
      {plot::VideoView::FarFeatures, tr("Far features")},
      {plot::VideoView::NearFeatures, tr("Near features")},
      {plot::VideoView::DesiredFeatures, tr("Desired features")},
      {plot::VideoView::ErrorVectors, tr("Error vectors")},
      {plot::VideoView::InfoText, tr("Info text (ID, depth, behaviour)")},
      {plot::VideoView::CursorReadout, tr("Cursor pixel readout")},
  };
  for (const auto& [layer, name] : layers) {
    auto* a = new QAction(name, this);
    a->setCheckable(true);
    a->setChecked(video_->layers().testFlag(layer));
    a->setData(int(layer));
    connect(a, &QAction::toggled, this,
            [this, layer = layer](bool on) { video_->setLayerVisible(layer, on); });
    layer_actions_ << a;
  }
  // Profiles (the menu and the tuning dock's buttons).
  connect(load_profile_action_, &QAction::triggered, this, [this] {
    askPath(this, PathKind::OpenFile, tr("Load tuning profile"),
            QSettings().value("profile/last").toString(), tr("Profiles (*.yaml *.yml)"),
            [this](const QString& path) {
              QString error;
              if (!loadProfile(path, &error)) showMessage(error, true);
            });
  });
  connect(save_profile_action_, &QAction::triggered, this, [this] {
    askPath(this, PathKind::SaveFile, tr("Save tuning profile"),
            QSettings()
                .value("profile/last", QDir::home().filePath("visgrasp-profile.yaml"))
                .toString(),
            tr("Profiles (*.yaml *.yml)"), [this](const QString& path) {
              QString error;
              if (!saveProfile(path, &error)) showMessage(error, true);
            });
  });
  addActions({start_action_, restart_action_, pause_action_, stop_action_, step_fwd_action_,
              step_back_action_, clear_estop_action_});
}

void MainWindow::buildMenus() {
  QMenu* file = menuBar()->addMenu(tr("&File"));
  file->addAction(source_action_);
  file->addAction(open_run_action_);
  file->addSeparator();
  file->addAction(load_profile_action_);
  file->addAction(save_profile_action_);
  file->addAction(export_plots_action_);
  file->addSeparator();
  file->addAction(quit_action_);

  QMenu* run = menuBar()->addMenu(tr("&Run"));
  run->addAction(start_action_);
  run->addAction(pause_action_);
  run->addAction(stop_action_);
  run->addAction(restart_action_);
  run->addAction(record_action_);
  run->addAction(record_folder_action_);
  run->addSeparator();
  run->addAction(step_back_action_);
  run->addAction(step_fwd_action_);
  run->addSeparator();
  run->addAction(estop_action_);
  run->addAction(clear_estop_action_);

  QMenu* view = menuBar()->addMenu(tr("&View"));
  QMenu* overlays = view->addMenu(tr("Overlays"));
  overlays->addActions(layer_actions_);
  view->addSeparator();
  for (QDockWidget* d : docks_) view->addAction(d->toggleViewAction());
  view->addSeparator();
  QMenu* lang = view->addMenu(tr("Language"));
  auto* group = new QActionGroup(lang);
  const QString current = QSettings().value("language", "system").toString();
  for (const auto& [code, name] : {std::pair<QString, QString>{"system", tr("System default")},
                                   {"en", QStringLiteral("English")},
                                   {"zh_TW", QStringLiteral("繁體中文")}}) {
    QAction* a = lang->addAction(name);
    a->setCheckable(true);
    a->setChecked(code == current);
    group->addAction(a);
    connect(a, &QAction::triggered, this, [this, code = code] {
      QSettings().setValue("language", code);
      showMessage(tr("The language changes at the next start."), false);
    });
  }

  QMenu* tools = menuBar()->addMenu(tr("&Tools"));
  tools->addAction(calibrate_action_);
  QMenu* help = menuBar()->addMenu(tr("&Help"));
  help->addAction(tr("Keyboard shortcuts"), this, [this] {
    tell(this, QMessageBox::Information, tr("Keyboard shortcuts"),
         tr("Esc\temergency stop (anywhere in the application)\n"
            "Ctrl+Shift+E\trelease the emergency stop\n"
            "Space\tpause / resume (replay: play / pause)\n"
            "Ctrl+R\trestart the run from the beginning\n"
            "Left / Right\tprevious / next frame of a replay\n"
            "Ctrl+O\tsource and robot\n"
            "Ctrl+S\tsave the tuning profile"));
  });
  help->addAction(tr("About visgrasp"), this, [this] {
    tell(this, QMessageBox::Information, tr("About visgrasp"),
         tr("<b>visgrasp %1</b><br>Vision-guided grasping for a mobile manipulator "
            "(image-based visual servoing).")
             .arg(QStringLiteral(VISGRASP_VERSION)));
  });
}

void MainWindow::buildToolBar() {
  // The E-stop has a toolbar of its own, first in the row: a toolbar keeps its first item out of
  // its overflow menu, so the button is always on screen, however narrow the window. It cannot
  // be moved, floated or hidden.
  estop_bar_ = addToolBar(tr("Emergency stop"));
  estop_bar_->setObjectName("toolbar_estop");
  estop_bar_->setMovable(false);
  estop_bar_->setFloatable(false);
  estop_bar_->toggleViewAction()->setVisible(false);
  QToolBar* tb = addToolBar(tr("Run"));
  tb->setObjectName("toolbar_run");
  tb->setMovable(false);
  tb->setToolButtonStyle(Qt::ToolButtonTextBesideIcon);
  tb->setIconSize(QSize(20, 20));
  tb->addAction(source_action_);
  tb->addSeparator();
  tb->addAction(start_action_);
  tb->addAction(pause_action_);
  tb->addAction(stop_action_);
  tb->addAction(record_action_);
  tb->addSeparator();
  auto* overlays = new QToolButton(tb);
  overlays->setText(tr("Overlays"));
  overlays->setPopupMode(QToolButton::InstantPopup);
  auto* menu = new QMenu(overlays);
  menu->addActions(layer_actions_);
  overlays->setMenu(menu);
  tb->addWidget(overlays);
  tb->addAction(calibrate_action_);
  auto* spacer = new QWidget(tb);
  spacer->setSizePolicy(QSizePolicy::Expanding, QSizePolicy::Preferred);
  tb->addWidget(spacer);
  source_label_ = new QLabel(tb);
  source_label_->setContentsMargins(8, 0, 12, 0);
  tb->addWidget(source_label_);
  estop_button_ = new QPushButton(tr("EMERGENCY STOP  (Esc)"), estop_bar_);
  estop_button_->setObjectName("estop");
  estop_button_->setToolTip(estop_action_->toolTip());
  estop_button_->setFocusPolicy(Qt::NoFocus);
  estop_button_->setMinimumSize(200, 38);
  estop_button_->setStyleSheet(
      "QPushButton#estop { background: #d0201a; color: white; font-weight: bold; "
      "font-size: 14px; border: 2px solid #7a0f0b; border-radius: 5px; padding: 4px 14px; }"
      "QPushButton#estop:hover { background: #e8322b; }"
      "QPushButton#estop:pressed { background: #9e140f; }");
  connect(estop_button_, &QPushButton::clicked, this, &MainWindow::emergencyStop);
  estop_bar_->addWidget(estop_button_);
}

// ---- engine ----

void MainWindow::openSource(const QString& source, const QString& requested_robot, bool start) {
  // The simulated robot belongs to the simulator; a replay uses the recorded joints instead.
  const QString robot = !source.startsWith("sim:") && requested_robot == "sim"
                            ? QStringLiteral("none")
                            : requested_robot;
  // A robot on a line opens with the serial panel's line settings (baud, parity...).
  if (robot.startsWith("serial:")) engine()->setParams(serial_->withLineSettings(tuning_->params()));
  // The operator's desired features stay: the engine opens with them (a source's own are
  // offered once it is open).
  const DesiredFeatures mine = desired_->desired();
  if (mine.hasFar() || mine.hasNear()) engine()->setDesired(mine);
  finishRun();
  latest_.reset();
  link_state_.clear();
  last_tick_ = -1;
  ended_ = false;
  target_set_ = false;
  plots_->clear();
  video_->setFrame({});
  video_->setPlaceholder(openingText(source));  // the first paint says what is coming
  replay_->unload();
  replay_->setVisible(isRun(source));
  if (isRun(source)) {
    QString error;
    if (!replay_->load(source.mid(4), &error)) showMessage(error, true);
  }
  message_->setVisible(false);
  banner_->setVisible(false);
  status_->setOutcome({}, false);
  last_event_.clear();
  last_safety_.clear();
  // An armed recording (or --record) starts with the run's first tick.
  QString record = std::exchange(armed_record_dir_, QString());
  if (record.isEmpty()) record = std::exchange(options_.record, QString());
  if (!record.isEmpty()) QDir().mkpath(QFileInfo(record).absolutePath());
  host_.open(source, robot, options_.pace, start && !isRun(source), record);
  showRecording();
  source_label_->setText(describeSource());
  log(tr("open"), tr("%1 with robot %2").arg(source, robot));
  updateActions();
}

void MainWindow::onOpened(bool ok, const QString& source, const QString& robot) {
  if (!ok) {
    showNothingOpen();
    updateActions();
    return;
  }
  clearError();  // an earlier failure is over
  video_->setPlaceholder(tr("Waiting for the first frame…"));
  current_run_ = RunSummary{};
  current_run_->source = source;
  current_run_->params = engine()->params();
  if (isRun(source)) current_run_->recording = source.mid(4);
  if (host_.recording()) current_run_->recording = host_.recordingDir();
  const DesiredFeatures own = engine()->sourceDesired();
  const DesiredFeatures mine = desired_->desired();
  if (!mine.hasFar() && !mine.hasNear())
    desired_->show(own);  // the engine uses the source's own
  else
    offerSourceDesired(own);
  const ParamSet p = engine()->params();
  tuning_->setBaseline(p);
  plots_->setImageSize(QSize(p.getInt("camera.width"), p.getInt("camera.height")));
  showLink();
  if (options_.persist) {
    QSettings st;
    st.setValue("source/uri", source);
    st.setValue("robot/uri", robot);
  }
  if (isRun(source)) host_.tickOnce();  // show the first frame of a replay
  if (std::exchange(play_when_open_, false)) replay_->play();
  updateActions();
}

void MainWindow::onSnapshotReady() {
  SnapshotPtr s = engine()->latest();  // taking it re-arms the engine's signal
  // A snapshot of the run before (or of a seek's re-run) is not this run's.
  if (!s || s->run != host_.currentRun() || replay_->seeking()) return;
  const bool fresh = s->tick != last_tick_;
  latest_ = s;
  last_tick_ = s->tick;
  if (fresh) {
    status_->addSample(*s);
    plots_->append(s->record);
    if (current_run_) current_run_->add(s->record);
    if (replay_->loaded()) replay_->frameShown(s->record.frame, s->record.time);
  }
  desired_->setSnapshot(s);
  if (!target_set_ && s->truth && s->truth->valid) {
    const Eigen::Vector3d c = 0.5 * (s->truth->far.tl.p_w + s->truth->far.br.p_w);
    plots_->setTarget(QPointF(c.x(), c.z()));
    target_set_ = true;
  }
  if (!redraw_timer_.isActive()) redraw_timer_.start();
}

void MainWindow::redraw() {
  const SnapshotPtr s = latest_;
  if (!s) return;
  video_->setFrame(plot::matToQImage(s->frame));
  plot::VideoOverlay o = plot::VideoOverlay::fromTick(s->record);
  o.candidates.reserve(s->detection.candidates.size());
  for (const auto& c : s->detection.candidates) o.candidates.emplace_back(c.p.x, c.p.y);
  o.desired_far = s->desired.far;
  o.desired_near = s->desired.near;
  if (!s->lens.none()) {
    // The features are pinhole pixels; the frame is what the lens made of them.
    for (Eigen::Vector4d* f : {&o.far, &o.near, &o.desired_far, &o.desired_near}) {
      if (!f->allFinite()) continue;
      for (int i : {0, 2}) {
        const cv::Point2d p = vision::distortPoint(s->camera, s->lens, {(*f)[i], (*f)[i + 1]});
        (*f)[i] = p.x;
        (*f)[i + 1] = p.y;
      }
    }
  }
  o.detected_id = s->detection.id;
  video_->setOverlay(o);
  status_->show(*s);
  showLink();
  showBanner(*s);
  updateActions();
  emit snapshotShown(s->tick);
}

bool MainWindow::eventFilter(QObject* watched, QEvent* event) {
  // A key event reaches the application's filters once per widget it propagates through, and
  // Esc comes as ShortcutOverride then KeyPress: the first one stops, the others find the stop
  // latched. The event goes on: a dialog or a menu may close too.
  if (event->type() == QEvent::KeyPress || event->type() == QEvent::ShortcutOverride) {
    const auto* key = static_cast<QKeyEvent*>(event);
    if (key->key() == Qt::Key_Escape && !engine()->emergencyStopped()) emergencyStop();
  }
  return QMainWindow::eventFilter(watched, event);
}

// One source of truth for the robot link, shown by the status bar and the serial panel: the
// run's robot (the engine's link: its last state report, else the snapshot's), simulated or none.
void MainWindow::showLink() {
  const QString robot = host_.robot();
  if (robot.startsWith("serial:")) {
    const QString name = !link_state_.isEmpty() ? link_state_
                         : latest_              ? latest_->link_state
                                                : QString();
    const robot::LinkState state = linkStateFromName(name).value_or(runLinkState());
    serial_->setRunLink(robot.mid(7), state);
    status_->setLink(robot::SerialLink::stateName(state), linkStateColour(state));
    return;
  }
  serial_->setRunLink({}, robot::LinkState::Closed);
  if (robot == "sim")
    status_->setLink(tr("simulated"), linkStateColour(robot::LinkState::Streaming));
  else
    status_->setLink(tr("no robot"), linkStateColour(robot::LinkState::Closed));
}

robot::LinkState MainWindow::runLinkState() const {
  // Before the engine's first snapshot: opening while the source opens, closed if it failed.
  return host_.isOpen() ? robot::LinkState::Opening : robot::LinkState::Closed;
}

void MainWindow::showBanner(const EngineSnapshot& s) {
  QStringList lines;
  const auto link = linkStateFromName(s.link_state);
  if (host_.robot().startsWith("serial:") && link &&
      (*link == robot::LinkState::Lost || *link == robot::LinkState::Reconnecting))
    lines << tr("Robot link lost: the robot is stopped.");
  if (!s.held.isEmpty()) lines << tr("Held: %1").arg(s.held);
  banner_text_->setText(lines.join('\n'));
  banner_start_->setVisible(!s.held.isEmpty());
  banner_->setVisible(!lines.isEmpty());
}

void MainWindow::emergencyStop() {
  engine()->emergencyStop();  // thread-safe: reaches the robot without waiting for the queue
  estop_button_->setText(tr("E-STOPPED — Ctrl+Shift+E to release"));
  // The log gets the engine's own safety event (once), not a second entry from here.
  showMessage(tr("Emergency stop: the robot is stopped. Release with Run ▸ Release emergency "
                 "stop (Ctrl+Shift+E)."),
              true);
  updateActions();
}

void MainWindow::clearEmergencyStop() {
  engine()->clearEmergencyStop();
  estop_button_->setText(tr("EMERGENCY STOP  (Esc)"));
  message_->setVisible(false);  // the engine logs the release and holds: the banner says so
  updateActions();
}

void MainWindow::startRun() {
  if (isRun(host_.source()) && replay_->loaded()) {
    replay_->play();
    return;
  }
  if (!host_.isOpen() || ended_) {
    openSource(host_.source(), host_.robot(), true);
    return;
  }
  host_.start();
}

void MainWindow::restartRun() {
  if (isRun(host_.source()) && replay_->loaded()) {
    replay_->seek(0);
    return;
  }
  openSource(host_.source(), host_.robot(), true);
}

void MainWindow::togglePause() {
  if (replay_->loaded()) {
    replay_->togglePlay();
    return;
  }
  if (host_.running())
    host_.pause();
  else
    startRun();
}

void MainWindow::stopRun() {
  replay_->pause();
  host_.stopRun();
  ended_ = true;
  finishRun();
  updateActions();
}

QString MainWindow::recordingParent() const {
  return record_parent_.isEmpty() ? defaultRunParent() : record_parent_;
}

void MainWindow::setRecordingParent(const QString& dir) {
  record_parent_ = dir;
  if (options_.persist) QSettings().setValue("record/parent", dir);
  log(tr("record"), tr("new recordings go into %1").arg(dir));
}

void MainWindow::startRecording(const QString& dir) {
  const QString d = dir.isEmpty() ? runtime::newRunDir(recordingParent()) : dir;
  QDir().mkpath(QFileInfo(d).absolutePath());
  if (host_.isOpen() && !ended_) {
    host_.startRecording(d);  // from the next tick: the first one when not started yet
  } else {
    armed_record_dir_ = d;  // the next run records from its first tick
    log(tr("record"), tr("armed: the next run records into %1").arg(d));
  }
  showRecording();
}

void MainWindow::stopRecording() {
  armed_record_dir_.clear();
  host_.stopRecording();
  showRecording();
}

void MainWindow::showRecording() {
  {
    QSignalBlocker b(record_action_);
    record_action_->setChecked(host_.recording() || recordingArmed());
  }
  if (host_.recording())
    status_->setRecording(StatusPanel::Recording::On, host_.recordingDir());
  else if (recordingArmed())
    status_->setRecording(StatusPanel::Recording::Armed, armed_record_dir_);
  else
    status_->setRecording(StatusPanel::Recording::Off, {});
}

void MainWindow::finishRun() {
  if (current_run_ && current_run_->ticks > 0) runs_->add(*current_run_);
  current_run_.reset();
}

void MainWindow::showNothingOpen() {
  latest_.reset();
  video_->setFrame({});
  video_->setOverlay({});
  video_->setPlaceholder(tr("Nothing open: choose a source with Source and robot… (Ctrl+O)"));
  status_->clearRun(tr("nothing open"));
  source_label_->setText(
      QStringLiteral("<span style=\"color:#a02020\">%1</span>").arg(tr("nothing open")));
  showLink();
}

void MainWindow::offerSourceDesired(const DesiredFeatures& own) {
  if (!own.hasFar() && !own.hasNear()) return;
  const DesiredFeatures mine = desired_->desired();
  auto same = [](const Eigen::Vector4d& a, const Eigen::Vector4d& b) {
    return (!a.allFinite() && !b.allFinite()) || (a.allFinite() && b.allFinite() && a == b);
  };
  if (same(own.far, mine.far) && same(own.near, mine.near)) return;
  auto* box = new QMessageBox(QMessageBox::Question, tr("Desired features"),
                              tr("This source brings its own desired features. The run uses "
                                 "yours; use the source's instead?"),
                              QMessageBox::NoButton, this);
  box->setObjectName("source_desired_offer");
  box->addButton(tr("Keep mine"), QMessageBox::RejectRole);
  QPushButton* use = box->addButton(tr("Use the source's"), QMessageBox::AcceptRole);
  connect(use, &QPushButton::clicked, this, [this, own] {
    desired_->set(own);
    log(tr("desired"), tr("the source's desired features are used"));
  });
  showNonModal(box);
}

bool MainWindow::saveProfile(const QString& path, QString* error) {
  if (!app::saveProfile(path, tuning_->params(), desired_->desired(), error)) return false;
  if (options_.persist) QSettings().setValue("profile/last", path);
  clearError();
  log(tr("profile"), tr("saved %1").arg(path));
  return true;
}

bool MainWindow::loadProfile(const QString& path, QString* error) {
  ParamSet p = tuning_->params();
  DesiredFeatures d;
  if (!app::loadProfile(path, &p, &d, error)) return false;
  tuning_->setAll(p);
  if (d.hasFar() || d.hasNear()) desired_->set(d);
  if (options_.persist) QSettings().setValue("profile/last", path);
  clearError();
  log(tr("profile"), tr("loaded %1").arg(path));
  return true;
}

// ---- dialogs, messages ----

void MainWindow::chooseSource() {
  auto* d = new SourceDialog(this);
  d->setSourceUri(host_.source());
  d->setSerialPort(serial_->port());  // the port the serial panel is on
  d->setRobotUri(host_.robot());
  connect(d, &QDialog::accepted, this,
          [this, d] { openSource(d->sourceUri(), d->robotUri(), !isRun(d->sourceUri())); });
  showNonModal(d);
}

void MainWindow::chooseRun() {
  askPath(this, PathKind::Folder, tr("Open recorded run"), defaultRunParent(), {},
          [this](const QString& dir) {
            openSource(QStringLiteral("run:") + dir, QStringLiteral("none"), false);
          });
}

bool isFailure(const QString& outcome) {
  // The arbiter's outcomes other than success; "source ended" (a replay's end) is neither.
  return outcome == "missed" || outcome == "gripper_timeout" || outcome == "target_lost" ||
         outcome == "stopped";
}

void MainWindow::showOutcome(const QString& outcome) {
  const QString name =
      QCoreApplication::translate("visgrasp::events", outcome.toLatin1().constData());
  const bool failed = isFailure(outcome);
  const QString text =
      failed ? tr("Run failed: %1 (%2)").arg(name, last_event_) : tr("Run finished: %1").arg(name);
  log(tr("run"), text);
  showMessage(text, failed);
  status_->setOutcome(text, failed);
  ended_ = true;
  if (current_run_) {
    current_run_->outcome = outcome;
    if (outcome == QLatin1String("grasped")) current_run_->grasp_time = current_run_->last_time;
    finishRun();
  }
  updateActions();
}

void MainWindow::log(const QString& kind, const QString& text) {
  log_->appendPlainText(QStringLiteral("%1  %2  %3")
                            .arg(QDateTime::currentDateTime().toString("HH:mm:ss"), kind, text));
}

void MainWindow::clearError() {
  // The e-stop's line stays while it is latched.
  if (message_is_error_ && !engine()->emergencyStopped()) message_->setVisible(false);
}

void MainWindow::showMessage(const QString& text, bool error) {
  message_is_error_ = error;
  message_->setText(text);
  message_->setStyleSheet(
      error ? "background: #fbe3e1; color: #8a1510; border-bottom: 1px solid #e6a8a3;"
            : "background: #e4f1e6; color: #1d5a27; border-bottom: 1px solid #a9d3b0;");
  message_->setVisible(true);
}

QString MainWindow::describeSource() const {
  const QString src = host_.source();
  QString what = src;
  if (src.startsWith("sim:"))
    what = tr("simulator: %1").arg(QFileInfo(src.mid(4)).baseName());
  else if (isRun(src))
    what = tr("replay: %1").arg(QFileInfo(src.mid(4)).fileName());
  const QString robot = host_.robot() == "sim"    ? tr("simulated robot")
                        : host_.robot() == "none" ? tr("no robot")
                                                  : tr("robot on %1").arg(host_.robot().mid(7));
  return QStringLiteral("<span style=\"color:#555\">%1 · %2</span>").arg(what, robot);
}

void MainWindow::updateActions() {
  const bool running = host_.running();
  const bool replay = replay_->loaded();
  const bool paused = !replay && host_.isOpen() && !running && !ended_;
  pause_action_->setText(replay ? (replay_->playing() ? tr("Pause") : tr("Play"))
                                : (paused ? tr("Resume") : tr("Pause")));
  {
    QSignalBlocker b(pause_action_);
    pause_action_->setChecked(replay ? !replay_->playing() : paused);
  }
  status_->setRunState(!host_.isOpen() ? QString()
                       : ended_        ? tr("ended")
                       : replay        ? (replay_->playing() ? QString() : tr("paused"))
                       : running       ? QString()
                                       : tr("paused"));
  stop_action_->setEnabled(running || replay || (host_.isOpen() && !ended_));
  step_fwd_action_->setEnabled(replay);
  step_back_action_->setEnabled(replay);
  record_action_->setEnabled(true);  // armed until a run is open
  clear_estop_action_->setEnabled(engine()->emergencyStopped());
}

// ---- settings ----

void MainWindow::restoreSettings() {
  QSettings st;
  if (st.contains("window/geometry")) restoreGeometry(st.value("window/geometry").toByteArray());
  if (st.contains("window/state"))
    restored_state_ = restoreState(st.value("window/state").toByteArray());
  if (auto* sp = findChild<QSplitter*>("central_splitter"); sp && st.contains("window/splitter"))
    sp->restoreState(st.value("window/splitter").toByteArray());
  plots_->setTimeWindow(st.value("plots/window", plots_->timeWindow()).toDouble());
  record_parent_ = st.value("record/parent").toString();
  for (QAction* a : layer_actions_)
    a->setChecked(
        st.value(QStringLiteral("overlays/%1").arg(a->data().toInt()), a->isChecked()).toBool());
  serial_->loadSettings();
}

void MainWindow::saveSettings() const {
  QSettings st;
  st.setValue("window/geometry", saveGeometry());
  st.setValue("window/state", saveState());
  if (auto* sp = findChild<QSplitter*>("central_splitter"))
    st.setValue("window/splitter", sp->saveState());
  st.setValue("plots/window", plots_->timeWindow());
  for (QAction* a : layer_actions_)
    st.setValue(QStringLiteral("overlays/%1").arg(a->data().toInt()), a->isChecked());
  serial_->saveSettings();
}

void MainWindow::closeEvent(QCloseEvent* e) {
  if (options_.persist) saveSettings();
  engine()->emergencyStop();
  QMainWindow::closeEvent(e);
}

}  // namespace visgrasp::app
