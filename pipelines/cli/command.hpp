#pragma once
// Each subcommand of `lidarmesh` lives in its own file and adds itself to the app with an
// add<Name>Command function; after parsing, main() calls the chosen command's action and turns
// lidarmesh errors into exit codes (0 ok, 2 usage or configuration error, 1 data or runtime
// error).

#include <functional>
#include <string>

#include <CLI/CLI.hpp>

namespace lidarmesh::cli {

using Action = std::function<int()>;

// The command line as typed, for run.json.
const std::string& invocation();

void addRunCommand(CLI::App& app, Action& action);
void addSimulateCommand(CLI::App& app, Action& action);
void addEvaluateCommand(CLI::App& app, Action& action);
void addBenchCommand(CLI::App& app, Action& action);
void addStagesCommand(CLI::App& app, Action& action);
void addExperimentCommand(CLI::App& app, Action& action);
void addDecimateCommand(CLI::App& app, Action& action);
void addViewCommand(CLI::App& app, Action& action);
// `evaluate consistency`, under the evaluate command.
void addEvaluateConsistency(CLI::App* evaluate, Action& action);

}  // namespace lidarmesh::cli
