#pragma once
// The batch's report, shared by `simulate --batch` and `batch-merge`: one JSON object per run
// (what it drew and how it ended), the statistics per law from those runs, and the table.
#include <QJsonArray>
#include <QJsonObject>
#include <QStringList>
#include <QString>
#include <vector>

#include "sim/batch.h"

namespace visgrasp::cli {

// One run: index, seed, moving, outcome, times, overshoot, frames lost, and its true world
// (mismatchKeys() and lookKeys()).
QJsonObject runJson(const Scenario& scenario, const BatchRun& run);
// What summarizeBatch needs of a run, back from runJson's object.
BatchRun runFromJson(const QJsonObject& o);

// The runs of one law, as JSON objects, in index order.
struct LawRuns {
  QString law;
  std::vector<QJsonObject> runs;
};

// What a batch ran on: count (the whole batch's, even for a shard), seed, camera, mismatch, look
// and the operator's --param KEY=VALUE (a gain sweep's gain set; in the report only when given).
struct BatchInfo {
  int count = 0;
  double seed = 1;
  QString camera, mismatch, look;
  QStringList params;
};

// The whole report: info, per law the statistics of its runs and (json) the runs themselves.
QJsonObject batchJson(const BatchInfo& info, const std::vector<LawRuns>& laws);
// The table of simulate --batch (one header, one row per law).
QString batchTableHeader();
QString batchTableRow(const LawStats& stats);
LawStats lawStats(const LawRuns& runs);

}  // namespace visgrasp::cli
