#pragma once
// What the window tests share: the demo's options (paused, fast pace, no settings), ticking the
// window's engine from the test, finding the window's actions and shown dialogs.
#include <gtest/gtest.h>

#include <QAction>
#include <QApplication>
#include <QDialog>
#include <QSettings>
#include <QTemporaryDir>
#include <QTest>

#include "app/main_window.h"
#include "app/source_dialog.h"

namespace visgrasp::testing {

inline app::WindowOptions demoOptions(bool autostart = false) {
  app::WindowOptions o;
  o.source = "sim:" + app::demoScenario();
  o.robot = "sim";
  o.autostart = autostart;
  o.persist = false;
  o.pace = Pace::Fast;
  return o;
}

// Waits for the window's engine to have opened its source.
inline bool waitOpened(app::MainWindow& w) {
  return QTest::qWaitFor([&] { return w.host().isOpen(); }, 10000);
}

// One tick in the engine thread, finished before returning.
inline SnapshotPtr tick(app::MainWindow& w) {
  w.host().tickOnce();
  w.host().sync();
  return w.engine()->latest();
}

// One tick, then the window shows it (its redraw run now).
inline SnapshotPtr shownTick(app::MainWindow& w) {
  const auto s = tick(w);
  if (!s || !QTest::qWaitFor(
                [&] { return w.shownSnapshot() && w.shownSnapshot()->tick >= s->tick; }, 5000))
    return nullptr;
  w.redraw();
  return s;
}

// `n` ticks, each one taken by the window before the next (the window plots what it takes).
inline bool ticksShown(app::MainWindow& w, int n) {
  for (int i = 0; i < n; ++i) {
    const auto s = tick(w);
    if (!s || !QTest::qWaitFor(
                  [&] { return w.shownSnapshot() && w.shownSnapshot()->tick >= s->tick; }, 5000))
      return false;
  }
  return true;
}

// The action of the window whose text (without '&') is `text`.
inline QAction* actionNamed(app::MainWindow& w, const QString& text) {
  for (QAction* a : w.findChildren<QAction*>())
    if (a->text().remove('&') == text) return a;
  return nullptr;
}

// The window's dialog of type T, once it is shown.
template <class T>
T* shownDialog(app::MainWindow& w) {
  T* d = nullptr;
  const bool shown = QTest::qWaitFor(
      [&] {
        for (T* c : w.findChildren<T*>())
          if (c->isVisible()) d = c;
        return d != nullptr;
      },
      5000);
  return shown ? d : nullptr;
}

// A window test's fixture: settings kept in a temporary folder (windows that persist theirs,
// e.g. the recording folder), every dialog left open closed afterwards.
class WindowTest : public ::testing::Test {
 protected:
  void SetUp() override {
    QSettings::setPath(QSettings::NativeFormat, QSettings::UserScope, settings_.path());
  }
  void TearDown() override {
    for (QWidget* t : QApplication::topLevelWidgets())
      if (qobject_cast<QDialog*>(t)) t->close();
  }
  QTemporaryDir settings_;
};

}  // namespace visgrasp::testing
