#pragma once
// Subcommand registry of visgrasp-cli: each cmd_*.cpp registers one command at static init.
#include <QStringList>
#include <functional>
#include <map>
#include <string>

namespace visgrasp::cli {

// A command gets its arguments (without the program and command names) and returns the exit
// code: 0 success, 1 failure of the work, 2 bad arguments.
using CommandFn = std::function<int(const QStringList& args)>;

struct Command {
  CommandFn run;
  QString summary;
};

std::map<QString, Command>& commands();

struct Registrar {
  Registrar(const QString& name, const QString& summary, CommandFn fn) {
    commands()[name] = Command{std::move(fn), summary};
  }
};

// Prints "visgrasp-cli NAME: message" to stderr and returns 2 (bad arguments).
int usageError(const QString& name, const QString& message);

}  // namespace visgrasp::cli
