// simulate --batch through the real binary: the mismatch drawn and reported per run, and a batch
// cut into shards and merged again is the unsharded batch, exactly (issue 16).
#include <gtest/gtest.h>

#include <QJsonArray>
#include <QTemporaryDir>

#include "cli_fixture.h"

namespace visgrasp {
namespace {

using test::CliResult;
using test::runCli;

QStringList batchArgs(int n) {
  return {"simulate", "--batch", QString::number(n), "--seed", "3", "--camera", "ideal",
          "--mismatch", "realistic", "--law", "augmented", "--law", "thesis", "--json"};
}

TEST(BatchCli, FourShardsMergedAreTheUnshardedBatch) {
  const auto whole = runCli(batchArgs(12));
  ASSERT_EQ(whole.exit_code, 0) << whole.err.toStdString();
  QTemporaryDir dir;
  QStringList files;
  for (int k = 1; k <= 4; ++k) {
    const auto shard = runCli(batchArgs(12) << "--shard" << QString("%1/4").arg(k));
    ASSERT_EQ(shard.exit_code, 0) << shard.err.toStdString();
    EXPECT_EQ(shard.json()["shard"].toString(), QString("%1/4").arg(k));
    // Its runs are every fourth of the batch's, from the k-th on.
    for (const auto& run : shard.json()["laws"].toArray()[0].toObject()["per_run"].toArray())
      EXPECT_EQ(run.toObject()["index"].toInt() % 4, k - 1);
    const QString file = dir.filePath(QString("shard%1.json").arg(k));
    QFile f(file);
    ASSERT_TRUE(f.open(QIODevice::WriteOnly));
    f.write(shard.out);
    files << file;
  }
  std::swap(files[0], files[2]);  // in any order
  const auto merged = runCli(QStringList{"batch-merge", "--json"} + files);
  ASSERT_EQ(merged.exit_code, 0) << merged.err.toStdString();
  EXPECT_EQ(merged.out, whole.out);
  const auto table = runCli(QStringList{"batch-merge"} + files);
  QStringList unsharded = batchArgs(12);
  unsharded.removeLast();  // the table
  EXPECT_EQ(table.out, runCli(unsharded).out);
}

TEST(BatchCli, EveryRunReportsTheWorldItDrewWithinTheMismatchBounds) {
  const auto r = runCli(batchArgs(6));
  ASSERT_EQ(r.exit_code, 0) << r.err.toStdString();
  EXPECT_EQ(r.json()["mismatch"].toString(), "realistic");
  EXPECT_EQ(r.json()["look"].toString(), "realistic");  // by default in a mismatched world
  const QJsonArray runs = r.json()["laws"].toArray()[0].toObject()["per_run"].toArray();
  ASSERT_EQ(runs.size(), 6);
  double spread = 0;
  for (const auto& v : runs) {
    const QJsonObject w = v.toObject()["world"].toObject();
    EXPECT_LE(std::abs(w["world.focal_error"].toDouble()), 0.05);
    EXPECT_LE(std::abs(w["world.principal_dx"].toDouble()), 10.0);
    EXPECT_LE(std::abs(w["world.L2_error"].toDouble()), 0.02);
    EXPECT_LE(std::abs(w["world.mount_pitch"].toDouble()), 2.0 * M_PI / 180 + 1e-12);
    EXPECT_GE(w["world.latency"].toDouble(), 1.0 / 30 - 1e-12);
    EXPECT_LE(w["world.latency"].toDouble(), 3.0 / 30 + 1e-12);
    EXPECT_EQ(w["world.frame_drop"].toDouble(), 0.05);
    EXPECT_EQ(w["sim.frame_rate"].toDouble(), 30.0);
    spread += std::abs(w["world.focal_error"].toDouble());
  }
  EXPECT_GT(spread, 0.0);  // drawn, not left at zero
}

// --param reaches a batch's runs (a gain sweep's batch differs from the batch without it) and
// leaves their worlds as drawn; without --param the batch is the one it always was.
TEST(BatchCli, AParamReachesEveryRunOfTheBatch) {
  auto lawArgs = [](QStringList extra) {
    QStringList a = batchArgs(6);
    a.remove(a.lastIndexOf("--law"), 2);  // augmented only
    return a + extra;
  };
  const auto plain = runCli(lawArgs({}));
  ASSERT_EQ(plain.exit_code, 0) << plain.err.toStdString();
  EXPECT_EQ(runCli(lawArgs({})).out, plain.out);
  auto perRun = [](const CliResult& r) {
    return r.json()["laws"].toArray()[0].toObject()["per_run"].toArray();
  };
  for (const QString p : {"behavior.latency=0", "near.k_v=0.3"}) {
    const auto set = runCli(lawArgs({"--param", p}));
    ASSERT_EQ(set.exit_code, 0) << set.err.toStdString();
    const QJsonArray a = perRun(plain), b = perRun(set);
    ASSERT_EQ(a.size(), b.size());
    int changed = 0;
    for (qsizetype i = 0; i < a.size(); ++i) {
      const QJsonObject x = a[i].toObject(), y = b[i].toObject();
      EXPECT_EQ(x["seed"], y["seed"]);
      EXPECT_EQ(x["start_theta1_rad"], y["start_theta1_rad"]);
      QJsonObject wx = x["world"].toObject(), wy = y["world"].toObject();
      if (p.startsWith("behavior.latency")) {
        EXPECT_EQ(wy["behavior.latency"].toDouble(), 0.0);
        wx.remove("behavior.latency");
        wy.remove("behavior.latency");
      }
      EXPECT_EQ(wx, wy) << p.toStdString();
      changed += x["time_to_grasp_s"] != y["time_to_grasp_s"] || x["outcome"] != y["outcome"];
    }
    EXPECT_GT(changed, 0) << p.toStdString() << " reached no run";
  }
  // The report names the parameters (a gain sweep's gain set); shards of another set do not merge.
  EXPECT_FALSE(plain.json().contains("params"));
  QTemporaryDir shards;
  QStringList files;
  for (const QStringList& extra : {QStringList{"--shard", "1/2"},
                                   QStringList{"--param", "near.k_v=0.3", "--shard", "2/2"}}) {
    const auto shard = runCli(lawArgs(extra));
    ASSERT_EQ(shard.exit_code, 0) << shard.err.toStdString();
    files << shards.filePath(QString("shard%1.json").arg(files.size()));
    QFile f(files.back());
    ASSERT_TRUE(f.open(QIODevice::WriteOnly));
    f.write(shard.out);
  }
  EXPECT_EQ(runCli(lawArgs({"--param", "near.k_v=0.3"})).json()["params"].toArray(),
            QJsonArray{"near.k_v=0.3"});
  const auto mixed = runCli(QStringList{"batch-merge"} + files);
  EXPECT_EQ(mixed.exit_code, 1);
  EXPECT_NE(mixed.err.indexOf("near.k_v=0.3"), -1) << mixed.err.toStdString();
  // --run I replays the run with the parameter too.
  QTemporaryDir dir;
  auto one = [&](QStringList extra) {
    const auto r = runCli(lawArgs(QStringList{"--run", "1", "--no-figures", "--out", dir.path()} + extra));
    EXPECT_EQ(r.exit_code, 0) << r.err.toStdString();
    return r.json().value("time_to_grasp_s").toDouble();
  };
  EXPECT_EQ(one({}), perRun(plain)[1].toObject().value("time_to_grasp_s").toDouble());
  EXPECT_NE(one({"--param", "behavior.latency=0"}), one({}));
  // A key of the world the mismatch draws is refused for the batch, naming it; one run replayed
  // with --run I takes it (the world changed on purpose: a failure's cause).
  const auto refused = runCli(lawArgs({"--param", "world.latency=0.3"}));
  EXPECT_EQ(refused.exit_code, 2);
  EXPECT_NE(refused.err.indexOf("world.latency"), -1) << refused.err.toStdString();
  EXPECT_NE(one({"--param", "world.latency=0.3"}), one({}));
}

TEST(BatchCli, BadShardsAndMergesAreRefusedClearly) {
  auto r = runCli({"simulate", "--batch", "4", "--shard", "5/4", "--json"});
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.indexOf("--shard"), -1);
  r = runCli({"simulate", "--batch", "4", "--mismatch", "awful"});
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.indexOf("--mismatch"), -1);
  r = runCli({"simulate", "--batch", "4", "--look", "dim"});
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.indexOf("--look"), -1);
  QTemporaryDir dir;
  QFile f(dir.filePath("bad.json"));
  ASSERT_TRUE(f.open(QIODevice::WriteOnly));
  f.write("{\"not\": 1}");
  f.close();
  r = runCli({"batch-merge", dir.filePath("bad.json")});
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.err.indexOf("bad.json"), -1);
}

}  // namespace
}  // namespace visgrasp
