#pragma once
// Registration of the ggk subcommands: one file per subcommand, each adding itself to the app.

#include <CLI/CLI.hpp>
#include <string>

namespace ggk::cli {

/// Prints "ggk: MESSAGE" on stderr as one line, main's format for every error.
void PrintError(const std::string& message);

/// Thrown to end ggk with `status` when the message has been printed already (MPI ranks print
/// before MPI_Finalize, docs/distributed.md).
struct ExitStatus {
  int status = 1;
};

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
void AddMazeCommand(CLI::App& app);
void AddReferenceCommand(CLI::App& app);

}  // namespace ggk::cli
