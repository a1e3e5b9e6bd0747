#pragma once
// Helpers shared by visgrasp-cli commands: parsing, model loading, JSON of Eigen matrices.
#include <Eigen/Core>
#include <QCommandLineParser>
#include <QJsonArray>
#include <QStringList>
#include <optional>
#include <vector>

#include "config/params.h"
#include "vision/target_spec.h"

namespace visgrasp::cli {

// Parses "a,b,c" into exactly n finite numbers; nullopt on any error.
std::optional<std::vector<double>> parseList(const QString& text, int n);

// Adds --robot FILE, --camera FILE and --param KEY=VALUE (repeatable) to a parser.
void addModelOptions(QCommandLineParser& parser);
// Loads the parameter set: defaults, then --robot (robot.* required), --camera (camera.*
// required), then each --param. Throws ConfigError with the file, key and allowed range.
ParamSet loadModelOptions(const QCommandLineParser& parser);

// Runs parser.process-like parsing on args (without program name); on failure prints the
// parser's error and returns false. Handles --help (prints and returns false, exit 0 via code).
bool parseArgs(QCommandLineParser& parser, const QString& command, const QStringList& args,
               int& exit_code);

// The target family of --target FILE, else resources/targets/family.yaml (all shipped IDs).
// Throws ConfigError naming the file.
TargetFamily loadTargetOption(const QCommandLineParser& parser);

QJsonArray toJson(const Eigen::MatrixXd& m);  // rows of columns (a vector is one row)

}  // namespace visgrasp::cli
