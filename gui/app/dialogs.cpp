#include "app/dialogs.h"

#include <QFileDialog>

namespace visgrasp::app {

void showNonModal(QDialog* d) {
  d->setAttribute(Qt::WA_DeleteOnClose);
  d->setWindowModality(Qt::NonModal);
  d->show();
  d->raise();
  d->activateWindow();
}

QFileDialog* askPath(QWidget* parent, PathKind kind, const QString& title, const QString& dir,
                     const QString& filter, std::function<void(const QString&)> done) {
  auto* d = new QFileDialog(parent, title, dir, filter);
  d->setOption(QFileDialog::DontUseNativeDialog);
  switch (kind) {
    case PathKind::OpenFile:
      d->setFileMode(QFileDialog::ExistingFile);
      break;
    case PathKind::SaveFile:
      d->setAcceptMode(QFileDialog::AcceptSave);
      break;
    case PathKind::Folder:
      d->setFileMode(QFileDialog::Directory);
      d->setOption(QFileDialog::ShowDirsOnly);
      break;
    case PathKind::NewFolder:  // a folder that the caller creates (a recording)
      d->setAcceptMode(QFileDialog::AcceptSave);
      d->setOption(QFileDialog::ShowDirsOnly);
      break;
  }
  QObject::connect(d, &QFileDialog::fileSelected, parent,
                   [done = std::move(done)](const QString& path) {
                     if (!path.isEmpty()) done(path);
                   });
  showNonModal(d);
  return d;
}

QMessageBox* tell(QWidget* parent, QMessageBox::Icon icon, const QString& title,
                  const QString& text) {
  auto* box = new QMessageBox(icon, title, text, QMessageBox::Ok, parent);
  showNonModal(box);
  return box;
}

}  // namespace visgrasp::app
