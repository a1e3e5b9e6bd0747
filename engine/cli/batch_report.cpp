#include "batch_report.h"

#include <QJsonValue>
#include <cmath>

namespace visgrasp::cli {
namespace {
QJsonValue number(double v) { return std::isfinite(v) ? QJsonValue(v) : QJsonValue(); }
double numberOf(const QJsonValue& v) { return v.isDouble() ? v.toDouble() : NAN; }
}  // namespace

QJsonObject runJson(const Scenario& sc, const BatchRun& run) {
  QJsonObject o;
  o["index"] = run.index;
  o["seed"] = double(sc.seed);
  o["moving"] = run.moving;
  o["outcome"] = QString::fromStdString(run.summary.outcome);
  o["time_to_grasp_s"] = number(run.summary.time_to_grasp);
  o["max_arm_overshoot_rad"] = run.summary.max_overshoot;
  o["frames_dropped"] = double(run.summary.frames_dropped);
  o["start_theta1_rad"] = sc.world.start_arm.theta1;
  o["start_theta2_rad"] = sc.world.start_arm.theta2;
  QJsonObject world;
  std::vector<std::string> keys = mismatchKeys();
  keys.insert(keys.end(), lookKeys().begin(), lookKeys().end());
  for (const std::string& key : keys) {
    const ParamDef* def = findParam(key);
    world[QString::fromStdString(key)] =
        def && def->type == ParamType::Text
            ? QJsonValue(QString::fromStdString(sc.params.getText(key)))
            : QJsonValue(sc.params.get(key));
  }
  o["world"] = world;
  return o;
}

BatchRun runFromJson(const QJsonObject& o) {
  BatchRun r;
  r.index = o["index"].toInt();
  r.moving = o["moving"].toBool();
  r.summary.outcome = o["outcome"].toString().toStdString();
  r.summary.time_to_grasp = numberOf(o["time_to_grasp_s"]);
  r.summary.max_overshoot = numberOf(o["max_arm_overshoot_rad"]);
  r.summary.frames_dropped = long(o["frames_dropped"].toDouble());
  return r;
}

LawStats lawStats(const LawRuns& runs) {
  std::vector<BatchRun> rs;
  for (const QJsonObject& o : runs.runs) rs.push_back(runFromJson(o));
  return summarizeBatch(runs.law.toStdString(), rs);
}

QJsonObject batchJson(const BatchInfo& info, const std::vector<LawRuns>& laws) {
  QJsonArray all;
  for (const LawRuns& l : laws) {
    const LawStats s = lawStats(l);
    QJsonObject o;
    o["law"] = l.law;
    o["runs"] = s.runs;
    o["grasped"] = s.grasped;
    o["success_rate"] = s.runs ? double(s.grasped) / s.runs : 0.0;
    o["static_success_rate"] =
        s.static_runs ? double(s.static_grasped) / s.static_runs : QJsonValue();
    o["moving_success_rate"] =
        s.moving_runs ? double(s.moving_grasped) / s.moving_runs : QJsonValue();
    o["static_runs"] = s.static_runs;
    o["moving_runs"] = s.moving_runs;
    o["median_time_to_grasp_s"] = number(s.median_time_to_grasp);
    o["p95_time_to_grasp_s"] = number(s.p95_time_to_grasp);
    o["median_arm_overshoot_deg"] = number(s.median_overshoot * 180 / M_PI);
    o["max_arm_overshoot_deg"] = number(s.max_overshoot * 180 / M_PI);
    QJsonObject f;
    for (const auto& [cause, n] : s.failures) f[QString::fromStdString(cause)] = n;
    o["failures"] = f;
    QJsonArray runs;
    for (const QJsonObject& r : l.runs) runs.append(r);
    o["per_run"] = runs;
    all.append(o);
  }
  QJsonObject o;
  o["count"] = info.count;
  o["seed"] = info.seed;
  o["camera"] = info.camera;
  o["mismatch"] = info.mismatch;
  o["look"] = info.look;
  if (!info.params.isEmpty()) o["params"] = QJsonArray::fromStringList(info.params);
  o["laws"] = all;
  return o;
}

QString batchTableHeader() {
  return QString("%1 %2 %3 %4 %5 %6 %7 %8  %9\n")
      .arg("law", -10).arg("runs", 5).arg("grasp%", 7).arg("static%", 8).arg("moving%", 8)
      .arg("t_med[s]", 9).arg("t_p95[s]", 9).arg("overshoot_max[deg]", 19).arg("failures");
}

QString batchTableRow(const LawStats& st) {
  QString failures;
  for (const auto& [cause, n] : st.failures)
    failures += QString("%1=%2 ").arg(QString::fromStdString(cause)).arg(n);
  auto pct = [](int a, int b) { return b ? QString::number(100.0 * a / b, 'f', 1) : QString("-"); };
  return QString("%1 %2 %3 %4 %5 %6 %7 %8  %9\n")
      .arg(QString::fromStdString(st.law), -10).arg(st.runs, 5).arg(pct(st.grasped, st.runs), 7)
      .arg(pct(st.static_grasped, st.static_runs), 8).arg(pct(st.moving_grasped, st.moving_runs), 8)
      .arg(st.median_time_to_grasp, 9, 'f', 2).arg(st.p95_time_to_grasp, 9, 'f', 2)
      .arg(st.max_overshoot * 180 / M_PI, 19, 'f', 2).arg(failures.isEmpty() ? "none" : failures);
}

}  // namespace visgrasp::cli
