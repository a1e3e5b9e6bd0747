// visgrasp-cli target: a 1:1 printable SVG sheet of a target that wraps its can.
#include <QFile>
#include <QTextStream>
#include <cmath>
#include <numbers>

#include "cli_common.h"
#include "command.h"
#include "vision/target_spec.h"
#include "visgrasp_paths.h"

namespace visgrasp::cli {
namespace {

QString mm(double metres) {
  return QString::number(metres * 1e3, 'f', 3);
}

// The sheet: the wrap area (circumference x quiet+pattern+quiet) at (x0, y0) mm, cut marks at its
// corners, a glue flap, a 50 mm scale bar and a caption. x along the sheet = R * phi.
QString targetSvg(const TargetSpec& s) {
  const double C = s.circumference(), H = s.patternHeight(), q = s.quiet;
  const double x0 = 0.015, y0 = 0.020, flap = 0.008;  // m
  const double width = x0 + C + flap + 0.015, height = y0 + H + 2 * q + 0.045;
  QString out;
  QTextStream o(&out);
  o << "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n";
  o << "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"" << mm(width) << "mm\" height=\""
    << mm(height) << "mm\" viewBox=\"0 0 " << mm(width) << " " << mm(height) << "\">\n";
  o << "<!-- visgrasp target id " << s.id << " (" << QString::fromStdString(s.name)
    << "): diameter " << mm(s.diameter) << " mm, bands " << mm(s.bands[0]) << " " << mm(s.bands[1])
    << " " << mm(s.bands[2]) << " " << mm(s.bands[3]) << " " << mm(s.bands[4]) << " mm, stripes "
    << s.stripe_count << ". Units: mm. Print at 100 % (no scaling). -->\n";
  o << "<rect x=\"0\" y=\"0\" width=\"" << mm(width) << "\" height=\"" << mm(height)
    << "\" fill=\"white\"/>\n";
  const double top = y0 + q;  // top of V1
  o << "<g id=\"wrap\">\n";
  o << "<rect id=\"sheet\" x=\"" << mm(x0) << "\" y=\"" << mm(y0) << "\" width=\"" << mm(C)
    << "\" height=\"" << mm(H + 2 * q) << "\" fill=\"white\"/>\n";
  // Bands (black ones drawn; white is the paper), each extended over the glue flap.
  for (int b : {0, 2, 4})
    o << "<rect id=\"V" << b + 1 << "\" x=\"" << mm(x0) << "\" y=\"" << mm(top + s.bandTop(b))
      << "\" width=\"" << mm(C + flap) << "\" height=\"" << mm(s.bands[b])
      << "\" fill=\"black\"/>\n";
  // Stripes in V3 (white over the black), centred at phi = (k + 0.5) 2 pi / N.
  const double period = C / s.stripe_count, w = s.stripe_white_fraction * period;
  const double sy = top + s.bandTop(2) + s.stripe_margin, sh = s.bands[2] - 2 * s.stripe_margin;
  for (int k = 0; k < s.stripe_count; ++k) {
    const double cx = x0 + (k + 0.5) * period;
    o << "<rect class=\"stripe\" x=\"" << mm(cx - 0.5 * w) << "\" y=\"" << mm(sy) << "\" width=\""
      << mm(w) << "\" height=\"" << mm(sh) << "\" fill=\"white\"/>\n";
  }
  o << "</g>\n";
  // Glue flap outline (dashed) and cut marks (3 mm ticks outside each corner of the wrap area).
  o << "<rect id=\"flap\" x=\"" << mm(x0 + C) << "\" y=\"" << mm(y0) << "\" width=\"" << mm(flap)
    << "\" height=\"" << mm(H + 2 * q)
    << "\" fill=\"none\" stroke=\"#888\" stroke-width=\"0.2\" stroke-dasharray=\"1,1\"/>\n";
  const double tick = 0.003, gap = 0.001;
  o << "<g id=\"cutmarks\" stroke=\"black\" stroke-width=\"0.2\">\n";
  for (double cx : {x0, x0 + C + flap})
    for (double cy : {y0, y0 + H + 2 * q}) {
      const double dy = cy == y0 ? -1 : 1;
      o << "<line x1=\"" << mm(cx) << "\" y1=\"" << mm(cy + dy * gap) << "\" x2=\"" << mm(cx)
        << "\" y2=\"" << mm(cy + dy * (gap + tick)) << "\"/>\n";
      const double dx = cx == x0 ? -1 : 1;
      o << "<line x1=\"" << mm(cx + dx * gap) << "\" y1=\"" << mm(cy) << "\" x2=\""
        << mm(cx + dx * (gap + tick)) << "\" y2=\"" << mm(cy) << "\"/>\n";
    }
  o << "</g>\n";
  // Wrap mark: where the sheet's left edge meets the flap when wrapped.
  o << "<line id=\"wrapmark\" x1=\"" << mm(x0 + C) << "\" y1=\"" << mm(y0 - 0.004) << "\" x2=\""
    << mm(x0 + C) << "\" y2=\"" << mm(y0 - 0.001) << "\" stroke=\"black\" stroke-width=\"0.3\"/>\n";
  const double by = y0 + H + 2 * q + 0.012;
  o << "<g id=\"scalebar\"><rect x=\"" << mm(x0) << "\" y=\"" << mm(by) << "\" width=\"50.000\""
    << " height=\"2.000\" fill=\"black\"/>\n";
  o << "<text x=\"" << mm(x0 + 0.052) << "\" y=\"" << mm(by + 0.002)
    << "\" font-family=\"sans-serif\" font-size=\"3\">50 mm (check after printing)</text></g>\n";
  o << "<text x=\"" << mm(x0) << "\" y=\"" << mm(by + 0.010)
    << "\" font-family=\"sans-serif\" font-size=\"3\">visgrasp target id " << s.id << ": wrap "
    << "around a " << mm(s.diameter) << " mm can, top of the white margin " << mm(s.pattern_top - q)
    << " mm below the rim; cut on the marks, glue the flap under the left edge.</text>\n";
  o << "</svg>\n";
  return out;
}

int runTarget(const QStringList& args) {
  const QString name = "target";
  QCommandLineParser parser;
  parser.setApplicationDescription(
      "Writes a 1:1 printable SVG (mm) of a target sheet that wraps its can (docs/target.md).");
  parser.addOption({"id", "Target ID in the spec file (default: the file's first).", "N"});
  parser.addOption({"spec", "Target spec file (default: resources/targets/family.yaml).", "FILE"});
  parser.addOption({"out", "Output SVG file.", "FILE.svg"});
  int code = 0;
  if (!parseArgs(parser, name, args, code)) return code;
  if (!parser.positionalArguments().isEmpty())
    return usageError(name, "unexpected argument '" + parser.positionalArguments().first() + "'");
  if (!parser.isSet("out")) return usageError(name, "--out FILE.svg is required");
  const std::string spec_path = parser.isSet("spec")
                                    ? parser.value("spec").toStdString()
                                    : std::string(VISGRASP_RESOURCE_DIR) + "/targets/family.yaml";
  TargetSpec spec;
  try {
    const TargetFamily family = loadTargetFamily(spec_path);
    spec = family.targets.front();
    if (parser.isSet("id")) {
      bool ok = false;
      const int id = parser.value("id").toInt(&ok);
      if (!ok) return usageError(name, "--id needs an integer");
      const TargetSpec* s = family.find(id);
      if (!s)
        return usageError(name, QString("--id %1: no such target in %2")
                                    .arg(id)
                                    .arg(QString::fromStdString(spec_path)));
      spec = *s;
    }
  } catch (const ConfigError& e) {
    return usageError(name, QString::fromStdString(e.what()));
  }
  QFile f(parser.value("out"));
  if (!f.open(QIODevice::WriteOnly | QIODevice::Truncate | QIODevice::Text)) {
    QTextStream(stderr) << "visgrasp-cli target: cannot write " << parser.value("out") << ": "
                        << f.errorString() << "\n";
    return 1;
  }
  f.write(targetSvg(spec).toUtf8());
  return 0;
}

static Registrar reg("target", "Write a printable 1:1 SVG of a target sheet", runTarget);

}  // namespace
}  // namespace visgrasp::cli
