#pragma once
// The operator and tuning window (issue 7): video with overlays, live plots, status, source and
// robot, serial link, gain tuning, desired features, recording and replay, calibration. Built on
// the engine's snapshots; it never computes control. Lives in the GUI thread.
#include <QMainWindow>
#include <QTimer>

#include "app/engine_host.h"
#include "app/run_list.h"
#include "runtime/engine.h"

class QAction;
class QLabel;
class QPlainTextEdit;
class QPushButton;
class QDockWidget;
class QToolBar;

namespace visgrasp::plot {
class VideoView;
}

namespace visgrasp::app {

class DesiredPanel;
class PlotsPanel;
class ReplayBar;
class SerialPanel;
class StatusPanel;
class TuningPanel;

struct WindowOptions {
  QString source;         // engine source URI; empty: the last one used (settings), else the demo
  QString robot;          // robot URI; empty: the last one used, else "sim"
  bool autostart = true;  // open and start at once (a run: source opens paused)
  bool persist = true;    // read and write QSettings (layout, source, robot, serial)
  QString record;         // not empty: record into this folder once the source is open
  Pace pace = Pace::RealTime;
};

// Whether an outcome of Engine::finished ("grasped", "missed", ...) is a failure.
bool isFailure(const QString& outcome);

// The window's first size on a screen with `available` room: 1600x1000, or less to fit, frame
// included.
QSize initialWindowSize(const QSize& available);

class MainWindow : public QMainWindow {
  Q_OBJECT

 public:
  explicit MainWindow(const WindowOptions& options = {}, QWidget* parent = nullptr);
  ~MainWindow() override;

  EngineHost& host() { return host_; }
  Engine* engine() const { return host_.engine(); }
  SnapshotPtr shownSnapshot() const { return latest_; }

  plot::VideoView* videoView() const { return video_; }
  TuningPanel* tuningPanel() const { return tuning_; }
  DesiredPanel* desiredPanel() const { return desired_; }
  SerialPanel* serialPanel() const { return serial_; }
  PlotsPanel* plotsPanel() const { return plots_; }
  ReplayBar* replayBar() const { return replay_; }
  StatusPanel* statusPanel() const { return status_; }
  RunList* runList() const { return runs_; }
  QPushButton* estopButton() const { return estop_button_; }
  QToolBar* estopBar() const { return estop_bar_; }
  QAction* estopAction() const { return estop_action_; }
  QLabel* messageLine() const { return message_; }
  QPlainTextEdit* eventLog() const { return log_; }
  QWidget* banner() const { return banner_; }
  QLabel* bannerText() const { return banner_text_; }

  // Opens a source and robot (URIs as for Engine::open); a run: source opens the replay bar.
  void openSource(const QString& source, const QString& robot, bool start);
  // Profiles (tuning parameters + desired features).
  bool saveProfile(const QString& path, QString* error);
  bool loadProfile(const QString& path, QString* error);
  // Records into `dir` (empty: a new run-... folder in the recording folder) from the next tick;
  // before Start, or after the run ended, the recording is armed: it starts with the next run's
  // first tick.
  void startRecording(const QString& dir = {});
  void stopRecording();
  bool recordingArmed() const { return !armed_record_dir_.isEmpty(); }
  // The folder new recordings go into (Run ▸ Recording folder…; default ~/visgrasp-runs).
  QString recordingParent() const;
  void setRecordingParent(const QString& dir);
  // Whether the run ended (Stop, an outcome, the source's end): Start runs it again from the
  // beginning.
  bool runEnded() const { return ended_; }
  // Draws the newest snapshot now (the redraw timer does this otherwise).
  void redraw();

 public slots:
  void emergencyStop();
  void clearEmergencyStop();
  void startRun();     // Start: resumes a paused run, runs an ended one again from the beginning
  void restartRun();   // Run ▸ Restart (Ctrl+R): the source again from its beginning
  void togglePause();  // Space
  void stopRun();      // Stop: ends the run (and its recording)

 signals:
  void snapshotShown(long tick);

 protected:
  void closeEvent(QCloseEvent* e) override;
  bool eventFilter(QObject* watched, QEvent* event) override;  // Esc, application-wide

 private:
  void buildActions();
  void buildMenus();
  void buildToolBar();
  void buildDocks();
  void onSnapshotReady();
  void onOpened(bool ok, const QString& source, const QString& robot);
  void log(const QString& kind, const QString& text);
  void showOutcome(const QString& outcome);  // Engine::finished: green success, red failure
  void showLink();                           // the status bar's and the serial panel's link
  robot::LinkState runLinkState() const;     // the run's link before a snapshot says it
  void showBanner(const EngineSnapshot& s);  // link lost, held
  void showMessage(const QString& text, bool error);
  void clearError();  // after a success: an earlier failure's line goes
  void chooseSource();
  void chooseRun();
  void updateActions();
  void showRecording();  // the Record button and the status bar, from the host's state
  void showNothingOpen();
  void finishRun();  // the run so far goes into the run list
  void offerSourceDesired(const DesiredFeatures& own);
  void restoreSettings();
  void saveSettings() const;
  QString describeSource() const;

  WindowOptions options_;
  EngineHost host_;
  SnapshotPtr latest_;
  long last_tick_ = -1;
  bool ended_ = false;
  QString armed_record_dir_;
  std::optional<RunSummary> current_run_;
  bool play_when_open_ = false;
  QString record_parent_;
  bool target_set_ = false;
  bool restored_state_ = false;
  QTimer redraw_timer_;
  QString link_state_;   // the run's robot link, as the engine last reported it
  QString last_event_;   // the engine's last event text: the reason of an outcome
  QString last_safety_;  // the last safety event logged
  bool message_is_error_ = false;

  plot::VideoView* video_ = nullptr;
  ReplayBar* replay_ = nullptr;
  PlotsPanel* plots_ = nullptr;
  TuningPanel* tuning_ = nullptr;
  DesiredPanel* desired_ = nullptr;
  SerialPanel* serial_ = nullptr;
  RunList* runs_ = nullptr;
  StatusPanel* status_ = nullptr;
  QPlainTextEdit* log_ = nullptr;
  QLabel* message_ = nullptr;
  QWidget* banner_ = nullptr;  // link lost, held: over the central area
  QLabel* banner_text_ = nullptr;
  QPushButton* banner_start_ = nullptr;
  QLabel* source_label_ = nullptr;
  QPushButton* estop_button_ = nullptr;
  QToolBar* estop_bar_ = nullptr;
  QList<QDockWidget*> docks_;

  QAction *restart_action_ = nullptr, *record_folder_action_ = nullptr;
  QAction *start_action_ = nullptr, *pause_action_ = nullptr, *stop_action_ = nullptr,
          *record_action_ = nullptr, *estop_action_ = nullptr, *clear_estop_action_ = nullptr,
          *source_action_ = nullptr, *open_run_action_ = nullptr, *load_profile_action_ = nullptr,
          *save_profile_action_ = nullptr, *export_plots_action_ = nullptr,
          *calibrate_action_ = nullptr, *quit_action_ = nullptr, *step_fwd_action_ = nullptr,
          *step_back_action_ = nullptr;
  QList<QAction*> layer_actions_;
};

}  // namespace visgrasp::app
