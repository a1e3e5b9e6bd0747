#pragma once
// The window's dialogs (issue 14): Qt's own dialogs, never the platform's (the application's
// Esc filter sees their keys), and non-modal (the EMERGENCY STOP button stays clickable while
// one is open). Each is deleted when it closes; results come back through callbacks.
#include <QMessageBox>
#include <functional>

class QDialog;
class QFileDialog;
class QWidget;

namespace visgrasp::app {

enum class PathKind { OpenFile, SaveFile, Folder, NewFolder };

// Shows `d` without blocking any window; deleted when closed.
void showNonModal(QDialog* d);

// Asks for a path; `done` gets it when the user accepts (not called when cancelled: connect the
// returned dialog's rejected() for that).
QFileDialog* askPath(QWidget* parent, PathKind kind, const QString& title, const QString& dir,
                     const QString& filter, std::function<void(const QString&)> done);

// A message (information, warning...) that does not block the window.
QMessageBox* tell(QWidget* parent, QMessageBox::Icon icon, const QString& title,
                  const QString& text);

}  // namespace visgrasp::app
