// The `jacobian` command's contract: JSON shape, agreement with the library, bad arguments.
#include <gtest/gtest.h>

#include <QJsonArray>

#include "cli/cli_fixture.h"
#include "control/control_law.h"

namespace visgrasp {
namespace {

using test::runCli;

const QStringList kState = {"jacobian", "--theta1", "0.1", "--theta2", "-0.2", "--features",
                            "300,200,360,260", "--depths", "1.0,1.1"};

TEST(JacobianCli, PrintsTheMatricesOfTheLibrary) {
  const auto r = runCli(kState + QStringList{"--param", "robot.L1=0.35", "--param", "camera.lx=600"});
  ASSERT_EQ(r.exit_code, 0) << r.err.toStdString();
  const QJsonObject o = r.json();
  ParamSet p;
  p.applyOverride("robot.L1=0.35");
  p.applyOverride("camera.lx=600");
  const CameraModel cam = CameraModel::fromParams(p);
  const auto fj = featureJacobian(RobotModel::fromParams(p), cam, {0.1, -0.2},
                                  centerFeatures({300, 200, 360, 260}, cam), {1.0, 1.1});
  ASSERT_EQ(o["J"].toArray().size(), 4);
  ASSERT_EQ(o["J_image"].toArray().size(), 4);
  ASSERT_EQ(o["J_image"].toArray()[0].toArray().size(), 6);
  ASSERT_EQ(o["J_robot"].toArray().size(), 6);
  ASSERT_EQ(o["J_robot"].toArray()[0].toArray().size(), 4);
  for (int i = 0; i < 4; ++i)
    for (int j = 0; j < 4; ++j)
      EXPECT_NEAR(o["J"].toArray()[i].toArray()[j].toDouble(), fj.J(i, j), 1e-9 * (1 + std::abs(fj.J(i, j))));
  EXPECT_GT(o["cond"].toDouble(), 1.0);
  EXPECT_FALSE(o.contains("u"));
}

TEST(JacobianCli, ThesisModelPrintsADifferentJacobian) {
  const auto exact = runCli(kState).json();
  const auto thesis = runCli(kState + QStringList{"--model", "thesis"}).json();
  EXPECT_EQ(thesis["model"].toString(), "thesis");
  EXPECT_NE(exact["J"].toArray()[0].toArray()[2].toDouble(),
            thesis["J"].toArray()[0].toArray()[2].toDouble());
}

TEST(JacobianCli, WithDesiredFeaturesPrintsOneControlStep) {
  for (const char* law : {"thesis", "dls", "augmented"}) {
    const auto r = runCli(kState + QStringList{"--desired", "290,190,370,270", "--law", law,
                                               "--gains", "0.5,0.5,0.5,0.5"});
    ASSERT_EQ(r.exit_code, 0) << r.err.toStdString();
    const QJsonObject o = r.json();
    EXPECT_EQ(o["law"].toString(), law);
    ASSERT_EQ(o["u"].toArray().size(), 4);
    EXPECT_FALSE(o["status"].toString().isEmpty());
    // The target grows in the image: the base must drive forward.
    EXPECT_GT(o["u"].toArray()[0].toDouble(), 0.0) << law;
  }
}

TEST(JacobianCli, BadArgumentsExitWithCodeTwoAndAMessage) {
  const QList<QStringList> bad = {
      {"jacobian"},
      {"jacobian", "--theta1", "x", "--theta2", "0", "--features", "1,2,3,4", "--depths", "1,1"},
      {"jacobian", "--theta1", "0", "--theta2", "0", "--features", "1,2,3", "--depths", "1,1"},
      {"jacobian", "--theta1", "0", "--theta2", "0", "--features", "1,2,3,4", "--depths", "1,-1"},
      kState + QStringList{"--model", "magic"},
      kState + QStringList{"--param", "robot.L1=99"},
      kState + QStringList{"--param", "nosuch.key=1"},
      kState + QStringList{"--robot", "/nonexistent/robot.yaml"},
      kState + QStringList{"--desired", "1,2", "--law", "dls"},
      kState + QStringList{"--bogus"},
  };
  for (const auto& args : bad) {
    const auto r = runCli(args);
    EXPECT_EQ(r.exit_code, 2) << args.join(' ').toStdString();
    EXPECT_FALSE(r.err.isEmpty()) << args.join(' ').toStdString();
  }
}

TEST(ParamsCli, WritesAProfileThatLoadsBack) {
  const QString path = QString("/tmp/visgrasp_params_cli_%1.yaml").arg(::getpid());
  const auto r = runCli({"params", "--prefix", "robot.", "--param", "robot.L2=0.31", "--out", path});
  ASSERT_EQ(r.exit_code, 0) << r.err.toStdString();
  ParamSet p;
  p.loadFile(path.toStdString(), {"robot."});
  EXPECT_DOUBLE_EQ(p.get("robot.L2"), 0.31);
  std::remove(path.toStdString().c_str());
}

}  // namespace
}  // namespace visgrasp
