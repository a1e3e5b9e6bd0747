#include "app/calibration_dialog.h"

#include <QCheckBox>
#include <QComboBox>
#include <QDialogButtonBox>
#include <QDoubleSpinBox>
#include <QFormLayout>
#include <QHBoxLayout>
#include <QLabel>
#include <QMessageBox>
#include <QPainter>
#include <QPushButton>
#include <QSpinBox>
#include <QTabWidget>
#include <QTimer>
#include <QVBoxLayout>
#include <algorithm>
#include <cmath>

#include "app/dialogs.h"
#include "vision/detector.h"

namespace visgrasp::app {

// The image's 3x3 grid, the cells the views' corners reached filled, and every corner so far.
class CoverageView : public QWidget {
 public:
  explicit CoverageView(QWidget* parent) : QWidget(parent) { setMinimumSize(240, 180); }
  void set(const std::vector<vision::BoardView>* views, cv::Size size) {
    views_ = views;
    size_ = size;
    update();
  }

 protected:
  void paintEvent(QPaintEvent*) override {
    QPainter p(this);
    const double aspect = size_.empty() ? 4.0 / 3.0 : double(size_.width) / size_.height;
    double w = width() - 1, h = w / aspect;
    if (h > height() - 1) {
      h = height() - 1;
      w = h * aspect;
    }
    const QRectF r(0, 0, w, h);
    p.fillRect(r, QColor(90, 90, 90));
    if (views_ && !size_.empty()) {
      const vision::Coverage c = vision::coverageOf(*views_, size_);
      for (int i = 0; i < 9; ++i)
        if (c.cells[size_t(i)])
          p.fillRect(QRectF(w * (i % 3) / 3, h * (i / 3) / 3, w / 3, h / 3), QColor(46, 125, 50));
      p.setPen(QColor(255, 235, 59));
      for (const vision::BoardView& v : *views_)
        for (const cv::Point2f& q : v.corners)
          p.drawPoint(QPointF(q.x * w / size_.width, q.y * h / size_.height));
    }
    p.setPen(Qt::white);
    for (int i = 1; i < 3; ++i) {
      p.drawLine(QPointF(w * i / 3, 0), QPointF(w * i / 3, h));
      p.drawLine(QPointF(0, h * i / 3), QPointF(w, h * i / 3));
    }
    p.drawRect(r);
  }

 private:
  const std::vector<vision::BoardView>* views_ = nullptr;
  cv::Size size_;
};

CalibrationDialog::CalibrationDialog(std::function<SnapshotPtr()> latest,
                                     std::function<ParamSet()> params, QWidget* parent)
    : QDialog(parent), latest_(std::move(latest)), params_(std::move(params)) {
  setWindowTitle(tr("Camera calibration and depth reference"));
  auto* outer = new QVBoxLayout(this);
  tabs_ = new QTabWidget(this);
  outer->addWidget(tabs_);
  auto* one_view = new QWidget(this);
  tabs_->addTab(one_view, tr("One view (thesis)"));
  auto* layout = new QVBoxLayout(one_view);
  auto* steps = new QLabel(
      tr("<ol>"
         "<li>Stand the target upright in front of the camera, facing it, the camera level.</li>"
         "<li>Measure the distance from the camera's lens to the target's axis (the can's "
         "centre line) and enter it below.</li>"
         "<li>Check on the video that the far features (both corners) are detected.</li>"
         "<li>Press <b>Capture</b>: lx and ly follow from the corners' image size (3.4, 3.5); "
         "the detected depth is compared with the distance.</li>"
         "<li>Apply to the engine, or save a camera file.</li></ol>"),
      this);
  steps->setWordWrap(true);
  layout->addWidget(steps);
  auto* form = new QFormLayout;
  distance_ = new QDoubleSpinBox(this);
  distance_->setRange(5.0, 500.0);
  distance_->setDecimals(1);
  distance_->setSuffix(tr(" cm"));
  distance_->setValue(50.0);
  form->addRow(tr("Camera to target axis"), distance_);
  layout->addLayout(form);
  auto* capture = new QPushButton(tr("Capture"), this);
  layout->addWidget(capture);
  result_ = new QLabel(this);
  result_->setTextFormat(Qt::RichText);
  result_->setTextInteractionFlags(Qt::TextSelectableByMouse);
  result_->setMinimumHeight(80);
  layout->addWidget(result_);
  auto* actions = new QDialogButtonBox(this);
  apply_ = actions->addButton(tr("Apply to engine"), QDialogButtonBox::ActionRole);
  save_ = actions->addButton(tr("Save camera file…"), QDialogButtonBox::ActionRole);
  apply_->setEnabled(false);
  save_->setEnabled(false);
  layout->addWidget(actions);

  // Board mode.
  auto* board_page = new QWidget(this);
  tabs_->addTab(board_page, tr("Board"));
  auto* bl = new QVBoxLayout(board_page);
  auto* board_steps = new QLabel(
      tr("<ol>"
         "<li>Print a chessboard or a ChArUco board (<tt>visgrasp-cli calibrate "
         "--print-board</tt>), "
         "glue it flat, and enter its kind and size.</li>"
         "<li>Hold it in view (a chessboard whole, a ChArUco board may leave the image), near "
         "and far, tilted each way, and in every part of the image: press <b>Add view</b>, or let "
         "the views be collected automatically while you move it.</li>"
         "<li>At least %1 views whose corners reach every cell of the grid below: the "
         "calibration and its RMS reprojection error (under 0.5 px is good) follow each new "
         "view.</li>"
         "<li>Apply to the engine, or save an OpenCV calibration file.</li></ol>")
          .arg(vision::kMinBoardViews),
      this);
  board_steps->setWordWrap(true);
  bl->addWidget(board_steps);
  board_form_ = new QFormLayout;
  kind_ = new QComboBox(this);
  kind_->addItem(tr("Chessboard"));
  kind_->addItem(tr("ChArUco"));
  cols_ = new QSpinBox(this);
  cols_->setRange(3, 50);
  cols_->setValue(9);
  rows_ = new QSpinBox(this);
  rows_->setRange(3, 50);
  rows_->setValue(6);
  square_ = new QDoubleSpinBox(this);
  square_->setRange(1.0, 1000.0);
  square_->setDecimals(1);
  square_->setSuffix(tr(" mm"));
  square_->setValue(25.0);
  marker_ = new QDoubleSpinBox(this);
  marker_->setRange(1.0, 1000.0);
  marker_->setDecimals(1);
  marker_->setSuffix(tr(" mm"));
  marker_->setValue(22.0);
  dictionary_ = new QComboBox(this);
  for (const std::string& name : vision::charucoDictionaries())
    dictionary_->addItem(QString::fromStdString(name));
  dictionary_->setCurrentText(vision::BoardSpec::kDefaultDictionary);
  board_form_->addRow(tr("Board"), kind_);
  board_form_->addRow(tr("Inner corners across"), cols_);
  board_form_->addRow(tr("Inner corners down"), rows_);
  board_form_->addRow(tr("Square size"), square_);
  board_form_->addRow(tr("Marker size"), marker_);
  board_form_->addRow(tr("Dictionary"), dictionary_);
  bl->addLayout(board_form_);
  auto* collect = new QHBoxLayout;
  auto* add = new QPushButton(tr("Add view"), this);
  auto_ = new QCheckBox(tr("Collect automatically"), this);
  auto* clear = new QPushButton(tr("Clear views"), this);
  collect->addWidget(add);
  collect->addWidget(auto_);
  collect->addStretch();
  collect->addWidget(clear);
  bl->addLayout(collect);
  coverage_ = new CoverageView(this);
  bl->addWidget(coverage_, 1);
  board_status_ = new QLabel(this);
  board_status_->setWordWrap(true);
  board_status_->setTextInteractionFlags(Qt::TextSelectableByMouse);
  bl->addWidget(board_status_);
  auto* board_actions = new QDialogButtonBox(this);
  board_apply_ = board_actions->addButton(tr("Apply to engine"), QDialogButtonBox::ActionRole);
  board_save_ =
      board_actions->addButton(tr("Save calibration file…"), QDialogButtonBox::ActionRole);
  bl->addWidget(board_actions);
  auto_timer_ = new QTimer(this);
  auto_timer_->setInterval(300);

  auto* buttons = new QDialogButtonBox(QDialogButtonBox::Close, this);
  outer->addWidget(buttons);

  connect(capture, &QPushButton::clicked, this, &CalibrationDialog::capture);
  connect(buttons, &QDialogButtonBox::rejected, this, &QDialog::reject);
  connect(add, &QPushButton::clicked, this, [this] { addView(); });
  connect(clear, &QPushButton::clicked, this, &CalibrationDialog::clearViews);
  connect(auto_, &QCheckBox::toggled, this, [this](bool on) {
    if (on)
      auto_timer_->start();
    else
      auto_timer_->stop();
  });
  connect(auto_timer_, &QTimer::timeout, this, [this] { addView(true); });
  for (QSpinBox* b : {cols_, rows_})
    connect(b, &QSpinBox::valueChanged, this, &CalibrationDialog::clearViews);
  for (QDoubleSpinBox* b : {square_, marker_})
    connect(b, &QDoubleSpinBox::valueChanged, this, &CalibrationDialog::clearViews);
  for (QComboBox* b : {kind_, dictionary_})
    connect(b, &QComboBox::currentIndexChanged, this, &CalibrationDialog::clearViews);
  connect(kind_, &QComboBox::currentIndexChanged, this, &CalibrationDialog::showBoardKind);
  connect(board_apply_, &QPushButton::clicked, this, [this] {
    try {
      emit apply(boardCalibrated());
    } catch (const ConfigError& e) {  // a value outside its parameter's range
      tell(this, QMessageBox::Warning, windowTitle(), QString::fromStdString(e.what()));
    }
  });
  connect(board_save_, &QPushButton::clicked, this, [this] {
    askPath(this, PathKind::SaveFile, tr("Save calibration file"), "camera.yaml",
            tr("YAML (*.yaml *.yml)"), [this](const QString& path) { saveBoardFile(path); });
  });
  connect(apply_, &QPushButton::clicked, this, [this] { emit apply(calibrated()); });
  connect(save_, &QPushButton::clicked, this, [this] {
    askPath(this, PathKind::SaveFile, tr("Save camera file"), "camera.yaml",
            tr("YAML (*.yaml *.yml)"), [this](const QString& path) {
              try {
                calibrated().saveFile(path.toStdString(), {"camera."});
              } catch (const std::exception& e) {
                tell(this, QMessageBox::Warning, windowTitle(), QString::fromStdString(e.what()));
              }
            });
  });
  showBoardKind();
  clearViews();
}

void CalibrationDialog::showBoardKind() {
  const bool charuco = kind_->currentIndex() == 1;
  // A chessboard is given by its inner corners, a ChArUco board by its squares (as OpenCV's
  // functions take them).
  auto label = [this](QWidget* field) {
    return static_cast<QLabel*>(board_form_->labelForField(field));
  };
  label(cols_)->setText(charuco ? tr("Squares across") : tr("Inner corners across"));
  label(rows_)->setText(charuco ? tr("Squares down") : tr("Inner corners down"));
  board_form_->setRowVisible(marker_, charuco);
  board_form_->setRowVisible(dictionary_, charuco);
}

void CalibrationDialog::setDistance(double metres) {
  distance_->setValue(metres * 100.0);
}

bool CalibrationDialog::capture() {
  const SnapshotPtr s = latest_();
  auto fail = [&](const QString& why) {
    result_->setText(QStringLiteral("<span style=\"color:#d0342c\">%1</span>").arg(why));
    apply_->setEnabled(false);
    save_->setEnabled(false);
    return false;
  };
  if (!s) return fail(tr("No frame yet: start the source first."));
  const vision::Detection& d = s->detection;
  if (!d.far.found) return fail(tr("The far features are not detected in the current frame."));
  const vision::DetectorConfig cfg = vision::DetectorConfig::fromParams(params_());
  const TargetSpec* spec = cfg.family.find(d.far.id);
  if (!spec && !cfg.family.targets.empty()) spec = &cfg.family.targets.front();
  if (!spec) return fail(tr("No target specification is configured."));
  const double z = distance_->value() / 100.0;
  if (!vision::calibrateFromView(d.far, *spec, z, &lx_, &ly_))
    return fail(tr("This view cannot be used (corners too close, or the target too near)."));
  const ParamSet p = params_();
  const double depth = d.far.depth;
  result_->setText(tr("<table>"
                      "<tr><td>lx</td><td align=right><b>%1</b> px</td><td>(now %2)</td></tr>"
                      "<tr><td>ly</td><td align=right><b>%3</b> px</td><td>(now %4)</td></tr>"
                      "<tr><td>detected depth</td><td align=right>%5 cm</td>"
                      "<td>(axis at %6 cm, target %7)</td></tr></table>")
                       .arg(lx_, 0, 'f', 2)
                       .arg(p.get("camera.lx"), 0, 'f', 2)
                       .arg(ly_, 0, 'f', 2)
                       .arg(p.get("camera.ly"), 0, 'f', 2)
                       .arg(depth * 100.0, 0, 'f', 1)
                       .arg(z * 100.0, 0, 'f', 1)
                       .arg(QString::fromStdString(spec->name)));
  apply_->setEnabled(true);
  save_->setEnabled(true);
  return true;
}

ParamSet CalibrationDialog::calibrated() const {
  ParamSet p = params_();
  if (lx_ > 0 && ly_ > 0) {
    p.set("camera.lx", lx_, "calibration");
    p.set("camera.ly", ly_, "calibration");
  }
  return p;
}

void CalibrationDialog::showBoardMode() {
  tabs_->setCurrentIndex(1);
}

vision::BoardSpec CalibrationDialog::board() const {
  vision::BoardSpec b;
  b.kind = kind_->currentIndex() == 1 ? vision::BoardKind::Charuco : vision::BoardKind::Chessboard;
  b.cols = cols_->value();
  b.rows = rows_->value();
  b.square = square_->value() / 1e3;
  if (b.kind == vision::BoardKind::Charuco) {
    b.marker = marker_->value() / 1e3;
    b.dictionary = dictionary_->currentText().toStdString();
  }
  return b;
}

void CalibrationDialog::setBoard(const vision::BoardSpec& b) {
  kind_->setCurrentIndex(b.kind == vision::BoardKind::Charuco ? 1 : 0);
  cols_->setValue(b.cols);
  rows_->setValue(b.rows);
  square_->setValue(b.square * 1e3);
  if (b.kind == vision::BoardKind::Charuco) {
    marker_->setValue(b.marker * 1e3);
    dictionary_->setCurrentText(QString::fromStdString(b.dictionary));
  }
  clearViews();
}

void CalibrationDialog::clearViews() {
  views_.clear();
  view_size_ = {};
  recalibrate();
}

vision::Coverage CalibrationDialog::coverage() const {
  return view_size_.empty() ? vision::Coverage{} : vision::coverageOf(views_, view_size_);
}

QString CalibrationDialog::boardStatus() const {
  return board_status_->text();
}

bool CalibrationDialog::addView(bool only_new) {
  const SnapshotPtr s = latest_();
  auto fail = [&](const QString& why) {
    if (!only_new) board_status_->setText(why);
    return false;
  };
  if (!s || s->frame.empty()) return fail(tr("No frame yet: start the source first."));
  const vision::BoardSpec b = board();
  // The command line's checks of a board (parseBoard), on the fields' values.
  std::string why;
  if (!vision::parseBoard(b.text(), &why)) {
    if (b.kind == vision::BoardKind::Chessboard)
      return fail(
          tr("The inner corners across and down must differ (the board's orientation "
             "must be unambiguous)."));
    if (b.marker >= b.square) return fail(tr("The marker must be smaller than the square."));
    return fail(tr("The dictionary has fewer markers than the board needs (%1): choose a larger "
                   "one.")
                    .arg(b.cols * b.rows / 2));
  }
  const cv::Size size = s->frame.size();
  if (!view_size_.empty() && size != view_size_)
    return fail(tr("The frame is %1x%2, the views so far %3x%4: clear the views first.")
                    .arg(size.width)
                    .arg(size.height)
                    .arg(view_size_.width)
                    .arg(view_size_.height));
  vision::BoardView view = vision::findBoardCorners(s->frame, b);
  if (view.empty()) {
    if (b.kind == vision::BoardKind::Chessboard)
      return fail(tr("No %1x%2 chessboard found in the current frame (the whole board must be "
                     "in view).")
                      .arg(b.cols)
                      .arg(b.rows));
    return fail(tr("No ChArUco board found in the current frame (at least %1 of its corners, "
                   "not all on one line).")
                    .arg(vision::kMinViewCorners));
  }
  if (only_new) {
    // A new view: the corners it shares with every view so far moved by 5 % of the image width
    // on average (a view sharing none is new).
    for (const vision::BoardView& v : views_) {
      double sum = 0;
      int shared = 0;
      for (size_t i = 0; i < view.ids.size(); ++i) {
        const auto it = std::find(v.ids.begin(), v.ids.end(), view.ids[i]);
        if (it == v.ids.end()) continue;
        sum += cv::norm(v.corners[size_t(it - v.ids.begin())] - view.corners[i]);
        ++shared;
      }
      if (shared > 0 && sum / shared < 0.05 * size.width) return false;
    }
  }
  views_.push_back(std::move(view));
  view_size_ = size;
  recalibrate();
  return true;
}

void CalibrationDialog::recalibrate() {
  board_result_ = {};
  coverage_->set(&views_, view_size_);
  const vision::Coverage c = coverage();
  const int n = viewCount();
  QString text = tr("%n view(s).", "", n);
  if (n < vision::kMinBoardViews)
    text += " " + tr("At least %1 are needed.").arg(vision::kMinBoardViews);
  else if (c.reached() < 9)
    text += " " + tr("Move the board into the grey cells too: the corners must reach every cell "
                     "of the grid.");
  else {
    board_result_ = vision::calibrateFromBoard(views_, board(), view_size_);
    if (board_result_.ok) {
      const cv::Mat& k = board_result_.camera_matrix;
      const double* d = board_result_.distortion.ptr<double>();
      double worst = 0;
      for (double e : board_result_.view_rms) worst = std::max(worst, e);
      text += " " + tr("RMS reprojection error %1 px (worst view %2 px).")
                        .arg(board_result_.rms, 0, 'f', 3)
                        .arg(worst, 0, 'f', 3);
      text += "\n" + tr("lx %1, ly %2, cx %3, cy %4 px; k1 %5, k2 %6, p1 %7, p2 %8, k3 %9")
                         .arg(k.at<double>(0, 0), 0, 'f', 2)
                         .arg(k.at<double>(1, 1), 0, 'f', 2)
                         .arg(k.at<double>(0, 2), 0, 'f', 2)
                         .arg(k.at<double>(1, 2), 0, 'f', 2)
                         .arg(d[0], 0, 'f', 4)
                         .arg(d[1], 0, 'f', 4)
                         .arg(d[2], 0, 'f', 5)
                         .arg(d[3], 0, 'f', 5)
                         .arg(d[4], 0, 'f', 4);
    } else {
      text += " " + tr("The calibration failed on these views: clear them and start again.");
    }
  }
  board_status_->setText(text);
  board_apply_->setEnabled(board_result_.ok);
  board_save_->setEnabled(board_result_.ok);
}

ParamSet CalibrationDialog::boardCalibrated() const {
  ParamSet p = params_();
  if (!board_result_.ok) return p;
  const cv::Mat& k = board_result_.camera_matrix;
  const double* d = board_result_.distortion.ptr<double>();
  p.set("camera.lx", k.at<double>(0, 0), "calibration");
  p.set("camera.ly", k.at<double>(1, 1), "calibration");
  p.set("camera.cx", k.at<double>(0, 2), "calibration");
  p.set("camera.cy", k.at<double>(1, 2), "calibration");
  p.set("camera.width", view_size_.width, "calibration");
  p.set("camera.height", view_size_.height, "calibration");
  const char* keys[5] = {"camera.k1", "camera.k2", "camera.p1", "camera.p2", "camera.k3"};
  for (int i = 0; i < 5; ++i) p.set(keys[i], d[i], "calibration");
  return p;
}

bool CalibrationDialog::saveBoardFile(const QString& path) {
  if (board_result_.ok && vision::writeOpenCvCalibration(path.toStdString(), board_result_))
    return true;
  tell(this, QMessageBox::Warning, windowTitle(),
       board_result_.ok ? tr("%1: cannot write the file.").arg(path)
                        : tr("No calibration yet: add views first."));
  return false;
}

}  // namespace visgrasp::app
