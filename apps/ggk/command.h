#pragma once
// Registration of the ggk subcommands: one file per subcommand, each adding itself to the app.

#include <CLI/CLI.hpp>

namespace ggk::cli {

void AddSolveCommand(CLI::App& app);
void AddSampleCommand(CLI::App& app);
void AddGraphCommand(CLI::App& app);
void AddSpCommand(CLI::App& app);
void AddBasisCommand(CLI::App& app);
void AddLspiCommand(CLI::App& app);
void AddExperimentCommands(CLI::App& app);
void AddTuneCommand(CLI::App& app);
void AddPolicyCommand(CLI::App& app);
void AddCompareCommand(CLI::App& app);

}  // namespace ggk::cli
