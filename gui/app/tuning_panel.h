#pragma once
// Parameter editors generated from paramTable(): one page per family group (far, near,
// behaviour, ...), each row with the name, a typed editor in the display unit, the unit, a
// modified marker and a reset button; the description and range are the tooltip. A value
// applies on Enter or on release (paramsEdited); profiles are saved and loaded as YAML.
#include <QHash>
#include <QStringList>
#include <QWidget>
#include <functional>
#include <string>
#include <vector>

#include "config/params.h"

class QGridLayout;
class QLabel;
class QTabWidget;
class QToolButton;

namespace visgrasp::app {

// A parameter's description from the table, in the window's language (context
// "visgrasp::params"); its key stays as it is.
QString paramDescription(const ParamDef& d);

class TuningPanel : public QWidget {
  Q_OBJECT

 public:
  // A page: the title and the name prefixes it shows (e.g. {"far."}).
  struct Page {
    QString title;
    std::vector<std::string> prefixes;
  };
  // The window's pages: Far, Near, Behaviour (behavior., grasp., control.), Vision, Robot.
  static std::vector<Page> defaultPages();

  explicit TuningPanel(QWidget* parent = nullptr);

  // Shows `params` (the engine's); these are also the values "Undo to start" returns to.
  void setBaseline(const ParamSet& params);
  // The values shown (the last set sent or to be sent to the engine).
  const ParamSet& params() const { return params_; }
  // Sets one value as if typed and applied (tests, profiles). False with *error if refused.
  bool setValue(const std::string& name, double value, QString* error = nullptr);
  // Replaces all values (a loaded profile) and applies them.
  void setAll(const ParamSet& params);
  // The editor of a parameter (tests), or nullptr.
  QWidget* editorOf(const std::string& name) const;
  // Whether a row is marked as modified (differs from its default).
  bool isMarkedModified(const std::string& name) const;

  // Defaults: asks (which values change) before resetAllToDefaults().
  void askResetAllToDefaults();
  void resetAllToDefaults();
  void undoToBaseline();

 signals:
  // A changed set, to be sent to the engine (Engine::setParams).
  void paramsEdited(const visgrasp::ParamSet& params);
  void message(const QString& text, bool error);
  // What a reset changed ("defaults: far.k_v 0.7 → 0.5, ..."), for the event log.
  void changed(const QString& what);

 private:
  static QString rangeText(const ParamDef& d);  // "0 to 20 1/s", in the display unit
  struct Row {
    const ParamDef* def = nullptr;
    QLabel* label = nullptr;
    QWidget* editor = nullptr;
    QToolButton* reset = nullptr;
    std::function<void(double)> show;  // puts a stored (SI) value in the editor
  };
  QWidget* buildPage(const Page& page);
  void addRow(QGridLayout* grid, int row, const ParamDef& def);
  void apply(const std::string& name, double value);
  ParamSet defaultsOfShown() const;
  QStringList changesTo(const ParamSet& next) const;  // "name old → new unit"
  void applyLogged(const ParamSet& next, const QString& why);
  void refreshRow(Row& row);
  void refreshAll();

  ParamSet params_, baseline_;
  QHash<QString, Row> rows_;
  QTabWidget* tabs_ = nullptr;
  bool updating_ = false;
};

}  // namespace visgrasp::app
