// visgrasp-cli: the headless front end of the visgrasp engine.
#include <QCoreApplication>
#include <QTextStream>
#include <cstdio>

#include "command.h"
#include "visgrasp_paths.h"

namespace visgrasp::cli {

std::map<QString, Command>& commands() {
  static std::map<QString, Command> table;
  return table;
}

int usageError(const QString& name, const QString& message) {
  QTextStream(stderr) << "visgrasp-cli " << name << ": " << message << "\n";
  return 2;
}

}  // namespace visgrasp::cli

int main(int argc, char** argv) {
  using namespace visgrasp::cli;
  QCoreApplication::setApplicationName("visgrasp-cli");
  QCoreApplication::setApplicationVersion(VISGRASP_VERSION);
  QStringList args;
  for (int i = 1; i < argc; ++i) args << QString::fromLocal8Bit(argv[i]);
  QTextStream out(stdout);
  if (args.isEmpty() || args.first() == "--help" || args.first() == "-h" ||
      args.first() == "help") {
    out << "usage: visgrasp-cli COMMAND [options]   (visgrasp-cli COMMAND --help for more)\n\n";
    for (const auto& [name, cmd] : commands()) out << "  " << name.leftJustified(12) << cmd.summary << "\n";
    return args.isEmpty() ? 2 : 0;
  }
  if (args.first() == "--version") {
    out << "visgrasp-cli " << VISGRASP_VERSION << "\n";
    return 0;
  }
  const QString name = args.takeFirst();
  auto it = commands().find(name);
  if (it == commands().end()) return usageError(name, "unknown command (see visgrasp-cli --help)");
  return it->second.run(args);
}
