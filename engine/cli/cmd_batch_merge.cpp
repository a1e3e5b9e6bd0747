// visgrasp-cli batch-merge: the shards of a batch (simulate --batch N --seed S --shard K/M --json)
// combined into the report the unsharded batch prints.
#include <QFile>
#include <QJsonDocument>
#include <QTextStream>
#include <algorithm>
#include <map>
#include <set>

#include "batch_report.h"
#include "cli_common.h"
#include "command.h"

namespace visgrasp::cli {
namespace {

int runBatchMerge(const QStringList& args) {
  const QString name = "batch-merge";
  QCommandLineParser parser;
  parser.setApplicationDescription(
      "Combines the --json reports of a sharded batch (simulate --batch N --seed S --shard K/M "
      "--json) into the table, or with --json the report, the unsharded batch gives.");
  parser.addPositionalArgument("files", "The shards' JSON reports.", "FILES...");
  parser.addOption({"json", "Print the merged JSON report instead of the table."});
  int code = 0;
  if (!parseArgs(parser, name, args, code)) return code;
  const QStringList files = parser.positionalArguments();
  if (files.isEmpty()) return usageError(name, "needs one or more JSON files");

  auto fail = [&](const QString& file, const QString& why) {
    QTextStream(stderr) << "visgrasp-cli batch-merge: " << file << ": " << why << "\n";
    return 1;
  };
  BatchInfo info;
  std::vector<QString> law_order;
  std::map<QString, std::map<int, QJsonObject>> runs;  // law -> index -> run
  for (const QString& file : files) {
    QFile f(file);
    if (!f.open(QIODevice::ReadOnly)) return fail(file, "cannot read");
    QJsonParseError error{};
    const QJsonDocument doc = QJsonDocument::fromJson(f.readAll(), &error);
    if (!doc.isObject()) return fail(file, "not a batch report (" + error.errorString() + ")");
    const QJsonObject o = doc.object();
    if (!o["laws"].isArray() || !o["count"].isDouble())
      return fail(file, "not a batch report (no 'laws' or 'count'): from simulate --batch --json?");
    BatchInfo mine{o["count"].toInt(), o["seed"].toDouble(), o["camera"].toString(),
                   o["mismatch"].toString(), o["look"].toString(), {}};
    for (const QJsonValue& p : o["params"].toArray()) mine.params << p.toString();
    if (&file == &files.front()) {
      info = mine;
    } else if (mine.count != info.count || mine.seed != info.seed ||
               mine.camera != info.camera || mine.mismatch != info.mismatch ||
               mine.look != info.look || mine.params != info.params) {
      const QString none = "no --param";
      return fail(file, QString("another batch (count %1, seed %2, camera %3, mismatch %4, look %5, "
                                "%6; the first file's: %7, %8, %9, %10, %11, %12)")
                            .arg(mine.count).arg(mine.seed).arg(mine.camera, mine.mismatch, mine.look)
                            .arg(mine.params.isEmpty() ? none : mine.params.join(' '))
                            .arg(info.count).arg(info.seed).arg(info.camera, info.mismatch, info.look)
                            .arg(info.params.isEmpty() ? none : info.params.join(' ')));
    }
    for (const QJsonValue& lv : o["laws"].toArray()) {
      const QJsonObject law = lv.toObject();
      const QString l = law["law"].toString();
      if (std::find(law_order.begin(), law_order.end(), l) == law_order.end())
        law_order.push_back(l);
      if (!law["per_run"].isArray()) return fail(file, "law " + l + " has no 'per_run'");
      for (const QJsonValue& rv : law["per_run"].toArray()) {
        const QJsonObject r = rv.toObject();
        const int index = r["index"].toInt(-1);
        if (index < 0 || index >= info.count) return fail(file, "a run without a valid index");
        if (!runs[l].emplace(index, r).second)
          return fail(file, QString("run %1 of law %2 is in two files").arg(index).arg(l));
      }
    }
  }
  std::vector<LawRuns> laws;
  for (const QString& l : law_order) {
    LawRuns lr{l, {}};
    for (const auto& [index, r] : runs[l]) lr.runs.push_back(r);
    if (int(lr.runs.size()) != info.count)
      QTextStream(stderr) << "visgrasp-cli batch-merge: law " << l << ": " << lr.runs.size()
                          << " of " << info.count << " runs (a shard missing?)\n";
    laws.push_back(std::move(lr));
  }
  QTextStream out(stdout);
  if (parser.isSet("json")) {
    out << QJsonDocument(batchJson(info, laws)).toJson(QJsonDocument::Compact) << "\n";
  } else {
    out << batchTableHeader();
    for (const LawRuns& l : laws) out << batchTableRow(lawStats(l));
  }
  return 0;
}

const Registrar reg("batch-merge", "Combine the shards of a simulate --batch into its table",
                    runBatchMerge);

}  // namespace
}  // namespace visgrasp::cli
