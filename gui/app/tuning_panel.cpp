#include "app/tuning_panel.h"

#include <QCheckBox>
#include <QComboBox>
#include <QCoreApplication>
#include <QDoubleSpinBox>
#include <QGridLayout>
#include <QHBoxLayout>
#include <QLabel>
#include <QMessageBox>
#include <QPushButton>
#include <QScrollArea>
#include <QSlider>
#include <QSpinBox>
#include <QTabWidget>
#include <QToolButton>
#include <QVBoxLayout>
#include <cmath>

#include "app/dialogs.h"

namespace visgrasp::app {

namespace {

bool startsWith(const std::string& s, const std::string& p) {
  return s.compare(0, p.size(), p) == 0;
}

double displayScale(const ParamDef& d) {
  return d.display_unit.empty() ? 1.0 : d.display_scale;
}

QString displayUnit(const ParamDef& d) {
  return QString::fromStdString(d.display_unit.empty() ? d.unit : d.display_unit);
}

// A step of about 1/100 of the range's decade, and the decimals to show it.
void stepFor(double lo, double hi, double* step, int* decimals) {
  const double span = std::max(hi - lo, 1e-9);
  const double e = std::floor(std::log10(span)) - 2.0;
  *step = std::pow(10.0, e);
  *decimals = std::clamp(int(-e) + 1, 0, 6);
}

bool isGain(const ParamDef& d) {
  const auto dot = d.name.find('.');
  return dot != std::string::npos && startsWith(d.name.substr(dot + 1), "k_");
}

constexpr int kSliderSteps = 1000;

QString number(double v) {
  return QString::number(v, 'g', 6);
}

}  // namespace

QString paramDescription(const ParamDef& d) {
  // The table's descriptions are translated as they are (translations/fill_zh_TW.py).
  return QCoreApplication::translate("visgrasp::params", d.description.c_str());
}

QString TuningPanel::rangeText(const ParamDef& d) {
  switch (d.type) {
    case ParamType::Bool:
      return tr("on or off");
    case ParamType::Choice: {
      QStringList c;
      for (const std::string& s : d.choices) c << QString::fromStdString(s);
      return tr("one of: %1").arg(c.join(QStringLiteral(", ")));
    }
    default:
      break;
  }
  const double scale = displayScale(d);
  return tr("%1 to %2 %3").arg(number(d.min * scale), number(d.max * scale), displayUnit(d)).trimmed();
}

std::vector<TuningPanel::Page> TuningPanel::defaultPages() {
  return {
      {tr("Far"), {"far."}},
      {tr("Near"), {"near."}},
      {tr("Behaviour"), {"behavior.", "grasp.", "control."}},
      {tr("Vision"), {"vision."}},
  };
}

TuningPanel::TuningPanel(QWidget* parent) : QWidget(parent) {
  auto* layout = new QVBoxLayout(this);
  layout->setContentsMargins(0, 0, 0, 0);
  tabs_ = new QTabWidget(this);
  tabs_->setDocumentMode(true);
  for (const Page& page : defaultPages()) tabs_->addTab(buildPage(page), page.title);
  layout->addWidget(tabs_, 1);

  auto* buttons = new QHBoxLayout;
  auto* reset = new QPushButton(tr("Defaults"), this);
  reset->setObjectName("tuning_defaults");
  reset->setToolTip(tr("Reset every parameter to its default value (asks first)"));
  auto* undo = new QPushButton(tr("Undo to start"), this);
  undo->setToolTip(tr("Return to the values the run started with"));
  connect(reset, &QPushButton::clicked, this, &TuningPanel::askResetAllToDefaults);
  connect(undo, &QPushButton::clicked, this, &TuningPanel::undoToBaseline);
  buttons->addWidget(reset);
  buttons->addWidget(undo);
  layout->addLayout(buttons);
  refreshAll();
}

QWidget* TuningPanel::buildPage(const Page& page) {
  auto* scroll = new QScrollArea;
  scroll->setWidgetResizable(true);
  scroll->setFrameShape(QFrame::NoFrame);
  auto* inner = new QWidget;
  auto* grid = new QGridLayout(inner);
  grid->setContentsMargins(6, 6, 6, 6);
  grid->setHorizontalSpacing(6);
  grid->setVerticalSpacing(3);
  grid->setColumnStretch(1, 1);
  int row = 0;
  for (const std::string& prefix : page.prefixes) {
    if (page.prefixes.size() > 1) {
      auto* header =
          new QLabel(QStringLiteral("<b>%1</b>")
                         .arg(QString::fromStdString(prefix.substr(0, prefix.size() - 1))));
      grid->addWidget(header, row++, 0, 1, 4);
    }
    for (const ParamDef& d : paramTable())
      if (startsWith(d.name, prefix)) addRow(grid, row++, d);
  }
  grid->setRowStretch(row, 1);
  scroll->setWidget(inner);
  return scroll;
}

void TuningPanel::addRow(QGridLayout* grid, int r, const ParamDef& d) {
  if (d.type == ParamType::Text) return;  // file paths: profiles and --param, not a slider
  Row row;
  row.def = &d;
  const std::string name = d.name;
  const QString key = QString::fromStdString(name);
  // The key as it is (profiles and the CLI use it), its description in the window's language.
  QString tip = QStringLiteral("<b>%1</b><br>%2<br><i>%3</i>")
                    .arg(key.toHtmlEscaped(), paramDescription(d).toHtmlEscaped(),
                         rangeText(d).toHtmlEscaped());
  row.label = new QLabel(QString::fromStdString(name.substr(name.find('.') + 1)));
  row.label->setToolTip(tip);
  grid->addWidget(row.label, r, 0);

  const double scale = displayScale(d);
  switch (d.type) {
    case ParamType::Text:  // not reached (above)
      break;
    case ParamType::Real: {
      auto* box = new QDoubleSpinBox;
      double step;
      int decimals;
      stepFor(d.min * scale, d.max * scale, &step, &decimals);
      box->setDecimals(decimals);
      box->setRange(d.min * scale, d.max * scale);
      box->setSingleStep(step);
      box->setKeyboardTracking(false);  // valueChanged on Enter, focus out or a step
      box->setAccelerated(true);
      connect(box, &QDoubleSpinBox::valueChanged, this, [this, name, scale](double v) {
        if (!updating_) apply(name, v / scale);
      });
      QWidget* editor = box;
      QSlider* slider = nullptr;
      if (isGain(d)) {
        // Gains also get a slider; its value applies on release.
        auto* w = new QWidget;
        auto* h = new QHBoxLayout(w);
        h->setContentsMargins(0, 0, 0, 0);
        slider = new QSlider(Qt::Horizontal);
        slider->setRange(0, kSliderSteps);
        slider->setToolTip(tip);
        h->addWidget(slider, 1);
        h->addWidget(box);
        const double lo = d.min, hi = d.max;
        connect(slider, &QSlider::sliderMoved, this, [this, box, lo, hi, scale](int s) {
          updating_ = true;
          box->setValue((lo + (hi - lo) * s / kSliderSteps) * scale);
          updating_ = false;
        });
        connect(slider, &QSlider::sliderReleased, this, [this, name, slider, lo, hi] {
          apply(name, lo + (hi - lo) * slider->value() / kSliderSteps);
        });
        connect(slider, &QSlider::actionTriggered, this, [this, name, slider, lo, hi](int a) {
          // Page/step clicks on the groove (not drags) apply at once.
          if (a != QAbstractSlider::SliderMove && !slider->isSliderDown())
            QMetaObject::invokeMethod(
                this,
                [this, name, slider, lo, hi] {
                  apply(name, lo + (hi - lo) * slider->value() / kSliderSteps);
                },
                Qt::QueuedConnection);
        });
        editor = w;
      }
      row.editor = box;
      row.show = [box, slider, scale, lo = d.min, hi = d.max](double v) {
        box->setValue(v * scale);
        if (slider && hi > lo)
          slider->setValue(int(std::lround((v - lo) / (hi - lo) * kSliderSteps)));
      };
      box->setToolTip(tip);
      grid->addWidget(editor, r, 1);
      break;
    }
    case ParamType::Int: {
      auto* box = new QSpinBox;
      box->setRange(int(d.min), int(d.max));
      box->setKeyboardTracking(false);
      connect(box, &QSpinBox::valueChanged, this, [this, name](int v) {
        if (!updating_) apply(name, v);
      });
      row.editor = box;
      row.show = [box](double v) { box->setValue(int(v)); };
      box->setToolTip(tip);
      grid->addWidget(box, r, 1);
      break;
    }
    case ParamType::Bool: {
      auto* box = new QCheckBox;
      connect(box, &QCheckBox::toggled, this, [this, name](bool v) {
        if (!updating_) apply(name, v ? 1.0 : 0.0);
      });
      row.editor = box;
      row.show = [box](double v) { box->setChecked(v != 0.0); };
      box->setToolTip(tip);
      grid->addWidget(box, r, 1);
      break;
    }
    case ParamType::Choice: {
      auto* box = new QComboBox;
      for (const auto& c : d.choices) box->addItem(QString::fromStdString(c));
      connect(box, &QComboBox::activated, this, [this, name](int i) { apply(name, i); });
      row.editor = box;
      row.show = [box](double v) { box->setCurrentIndex(int(v)); };
      box->setToolTip(tip);
      grid->addWidget(box, r, 1);
      break;
    }
  }
  auto* unit = new QLabel(displayUnit(d));
  // Never clipped: as wide as its text (at least the column's usual width).
  unit->setMinimumWidth(std::max(34, unit->fontMetrics().horizontalAdvance(unit->text()) + 4));
  grid->addWidget(unit, r, 2);
  row.reset = new QToolButton;
  row.reset->setText(QStringLiteral("↺"));
  row.reset->setAutoRaise(true);
  row.reset->setToolTip(
      tr("Reset to the default (%1)")
          .arg(QString::number(d.def * (d.type == ParamType::Real ? scale : 1.0))));
  connect(row.reset, &QToolButton::clicked, this, [this, name, def = d.def] { apply(name, def); });
  grid->addWidget(row.reset, r, 3);
  rows_.insert(key, row);
}

void TuningPanel::apply(const std::string& name, double value) {
  try {
    ParamSet next = params_;
    next.set(name, value, "tuning panel");
    if (next == params_) {
      refreshRow(rows_[QString::fromStdString(name)]);
      return;
    }
    params_ = next;
    refreshRow(rows_[QString::fromStdString(name)]);
    emit paramsEdited(params_);
  } catch (const std::exception& e) {
    emit message(QString::fromStdString(e.what()), true);
    refreshRow(rows_[QString::fromStdString(name)]);
  }
}

bool TuningPanel::setValue(const std::string& name, double value, QString* error) {
  try {
    ParamSet next = params_;
    next.set(name, value, "tuning panel");
    params_ = next;
  } catch (const std::exception& e) {
    if (error) *error = QString::fromStdString(e.what());
    return false;
  }
  auto it = rows_.find(QString::fromStdString(name));
  if (it != rows_.end()) refreshRow(*it);
  emit paramsEdited(params_);
  return true;
}

void TuningPanel::setBaseline(const ParamSet& params) {
  baseline_ = params;
  params_ = params;
  refreshAll();
}

void TuningPanel::setAll(const ParamSet& params) {
  params_ = params;
  refreshAll();
  emit paramsEdited(params_);
}

ParamSet TuningPanel::defaultsOfShown() const {
  // Only the parameters this panel shows; the robot and camera models stay as they are.
  ParamSet next = params_;
  const ParamSet defaults;
  for (const Row& row : rows_) next.set(row.def->name, defaults.get(row.def->name), "defaults");
  return next;
}

QStringList TuningPanel::changesTo(const ParamSet& next) const {
  QStringList out;
  for (const ParamDef& d : paramTable()) {
    const double a = params_.get(d.name), b = next.get(d.name);
    if (a == b) continue;
    const double scale = d.type == ParamType::Real ? displayScale(d) : 1.0;
    out << QStringLiteral("%1 %2 → %3 %4")
               .arg(QString::fromStdString(d.name), QString::number(a * scale, 'g', 6),
                    QString::number(b * scale, 'g', 6), displayUnit(d))
               .trimmed();
  }
  return out;
}

void TuningPanel::applyLogged(const ParamSet& next, const QString& why) {
  const QStringList changes = changesTo(next);
  setAll(next);
  if (!changes.isEmpty()) emit changed(tr("%1: %2").arg(why, changes.join(QStringLiteral(", "))));
}

void TuningPanel::askResetAllToDefaults() {
  const QStringList changes = changesTo(defaultsOfShown());
  if (changes.isEmpty()) {
    emit message(tr("Every parameter is at its default already."), false);
    return;
  }
  auto* box = new QMessageBox(QMessageBox::Question, tr("Defaults"),
                              tr("Reset %1 parameters to their defaults?").arg(changes.size()),
                              QMessageBox::Yes | QMessageBox::Cancel, this);
  box->setObjectName("defaults_question");
  box->setInformativeText(changes.join('\n'));
  connect(box, &QMessageBox::buttonClicked, this, [this, box](QAbstractButton* b) {
    if (box->standardButton(b) == QMessageBox::Yes) resetAllToDefaults();
  });
  showNonModal(box);
}

void TuningPanel::resetAllToDefaults() {
  applyLogged(defaultsOfShown(), tr("defaults"));
}

void TuningPanel::undoToBaseline() {
  applyLogged(baseline_, tr("undo to start"));
}

QWidget* TuningPanel::editorOf(const std::string& name) const {
  auto it = rows_.find(QString::fromStdString(name));
  return it == rows_.end() ? nullptr : it->editor;
}

bool TuningPanel::isMarkedModified(const std::string& name) const {
  auto it = rows_.find(QString::fromStdString(name));
  return it != rows_.end() && it->label->font().bold();
}

void TuningPanel::refreshRow(Row& row) {
  if (!row.def) return;
  updating_ = true;
  const double v = params_.get(row.def->name);
  row.show(v);
  updating_ = false;
  const bool modified = v != row.def->def;
  QFont f = row.label->font();
  f.setBold(modified);
  row.label->setFont(f);
  const std::string& n = row.def->name;
  const QString shortName = QString::fromStdString(n.substr(n.find('.') + 1));
  row.label->setText(modified ? QStringLiteral("● ") + shortName : shortName);
  row.reset->setEnabled(modified);
}

void TuningPanel::refreshAll() {
  for (Row& row : rows_) refreshRow(row);
}

}  // namespace visgrasp::app
