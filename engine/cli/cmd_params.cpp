// visgrasp-cli params: the parameter table as Markdown, or a YAML profile of its defaults.
#include <QTextStream>

#include "cli_common.h"
#include "command.h"

namespace visgrasp::cli {
namespace {

QString typeName(const ParamDef& d) {
  switch (d.type) {
    case ParamType::Real: return "real";
    case ParamType::Int: return "integer";
    case ParamType::Bool: return "bool";
    case ParamType::Choice: return "choice";
    case ParamType::Text: return "text";
  }
  return "";
}

int runParams(const QStringList& args) {
  QCommandLineParser parser;
  parser.setApplicationDescription(
      "Prints every declared parameter as a Markdown table (docs/parameters.md), or with --out "
      "writes a YAML profile of the current values (defaults, then --robot/--camera/--param).");
  parser.addOption({"prefix", "Only parameters whose name starts with this (repeatable).", "P"});
  parser.addOption({"out", "Write a YAML profile instead of the table.", "FILE"});
  addModelOptions(parser);
  int code = 0;
  if (!parseArgs(parser, "params", args, code)) return code;
  std::vector<std::string> prefixes;
  for (const QString& p : parser.values("prefix")) prefixes.push_back(p.toStdString());
  try {
    const ParamSet values = loadModelOptions(parser);
    if (parser.isSet("out")) {
      values.saveFile(parser.value("out").toStdString(), prefixes);
      return 0;
    }
  } catch (const ConfigError& e) {
    QTextStream(stderr) << "visgrasp-cli params: " << e.what() << "\n";
    return 1;
  }
  QTextStream out(stdout);
  out << "| name | type | unit | default | range | description |\n|---|---|---|---|---|---|\n";
  for (const ParamDef& d : paramTable()) {
    bool selected = prefixes.empty();
    for (const auto& p : prefixes) selected |= d.name.rfind(p, 0) == 0;
    if (!selected) continue;
    QString def = d.type == ParamType::Choice ? QString::fromStdString(d.choices[size_t(d.def)])
                  : d.type == ParamType::Bool ? (d.def != 0 ? "true" : "false")
                  : d.type == ParamType::Text ? QString("(empty)")
                                              : QString::number(d.def, 'g', 10);
    if (!d.display_unit.empty())
      def += QString(" (%1 %2)").arg(d.def * d.display_scale, 0, 'g', 6)
                 .arg(QString::fromStdString(d.display_unit));
    out << "| `" << QString::fromStdString(d.name) << "` | " << typeName(d) << " | "
        << QString::fromStdString(d.unit) << " | " << def << " | "
        << QString::fromStdString(describeRange(d)) << " | "
        << QString::fromStdString(d.description) << " |\n";
  }
  return 0;
}

const Registrar reg("params", "The parameter table (Markdown) or a YAML profile", runParams);

}  // namespace
}  // namespace visgrasp::cli
