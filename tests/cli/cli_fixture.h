#pragma once
// Runs the real visgrasp-cli binary and captures its output and exit code.
#include <QJsonDocument>
#include <QJsonObject>
#include <QProcess>
#include <QStringList>
#include "visgrasp_test_paths.h"

namespace visgrasp::test {

struct CliResult {
  int exit_code = -1;
  QByteArray out, err;
  QJsonObject json() const { return QJsonDocument::fromJson(out).object(); }
};

inline CliResult runCli(const QStringList& args, int timeout_ms = 120000) {
  QProcess p;
  p.start(VISGRASP_CLI_PATH, args);
  CliResult r;
  if (!p.waitForFinished(timeout_ms)) {
    p.kill();
    p.waitForFinished();
    r.err = "timed out";
    return r;
  }
  r.exit_code = p.exitStatus() == QProcess::NormalExit ? p.exitCode() : -1;
  r.out = p.readAllStandardOutput();
  r.err = p.readAllStandardError();
  return r;
}

}  // namespace visgrasp::test
