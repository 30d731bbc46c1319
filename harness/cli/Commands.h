#pragma once
// One function per `velobench` subcommand; each registers its options on the app and returns
// the callback's exit code through `exitCode`.
#include <CLI/CLI.hpp>
#include <string>
#include <vector>

#include "harness/DataPath.h"

namespace velobench::cli {

struct Common {
  std::string geometryPath;
  std::vector<std::string> arguments;  // argv after the program name (for the results and child processes)
  int exitCode = 0;
};

void addImportCommand(CLI::App& app, Common& common);
void addInfoCommand(CLI::App& app, Common& common);
void addValidateCommand(CLI::App& app, Common& common);
void addRunCommand(CLI::App& app, Common& common);
void addTopologyCommand(CLI::App& app, Common& common);
void addParametersCommand(CLI::App& app, Common& common);
void addProbeCommand(CLI::App& app, Common& common);
void addMatrixCommand(CLI::App& app, Common& common);
void addKernelsCommand(CLI::App& app, Common& common);
void addReportCommand(CLI::App& app, Common& common);

}  // namespace velobench::cli
