// ggk: the command-line front end. Parsing, printing and files only; algorithms live in the
// library.

#include <CLI/CLI.hpp>
#include <exception>
#include <iostream>
#include <new>
#include <string>

#include "command.h"
#include "ggk/core/atomic_file.h"
#include "ggk/core/error.h"
#include "ggk/validation/trial_queue.h"

namespace {

// Messages are one line of at most about 300 characters, with unprintable bytes escaped.
constexpr std::size_t kMaxMessage = 290;

// The deepest subcommand that was parsed, for "run 'ggk <command> --help'".
std::string HelpHint(const CLI::App& app) {
  for (const CLI::App* sub : app.get_subcommands()) {
    if (sub->parsed()) return "run 'ggk " + sub->get_name() + " --help'";
  }
  return "run 'ggk --help'";
}

}  // namespace

void ggk::cli::PrintError(const std::string& message) {
  std::cerr << "ggk: " << ggk::Printable(message, kMaxMessage) << "\n";
}

int main(int argc, char** argv) {
  CLI::App app{
      "ggk: geodesic Gaussian kernels for value-function approximation on graphs.\n"
      "Run 'ggk <command> --help' for the flags of a command."};
  app.require_subcommand(1);
  app.set_version_flag("--version", "ggk 0.1.0");
  ggk::cli::AddSolveCommand(app);
  ggk::cli::AddSampleCommand(app);
  ggk::cli::AddGraphCommand(app);
  ggk::cli::AddSpCommand(app);
  ggk::cli::AddBasisCommand(app);
  ggk::cli::AddLspiCommand(app);
  ggk::cli::AddExperimentCommands(app);
  ggk::cli::AddTuneCommand(app);
  ggk::cli::AddPolicyCommand(app);
  ggk::cli::AddCompareCommand(app);
  ggk::cli::AddMazeCommand(app);
  ggk::cli::AddReferenceCommand(app);
  ggk::RemoveTemporaryFilesOnSignal();
  if (argc > 1 && argv[1][0] != '-') {
    const std::string name = argv[1];
    bool known = false;
    std::string names;
    for (const CLI::App* sub : app.get_subcommands({})) {
      known = known || sub->get_name() == name;
      names += (names.empty() ? "" : ", ") + sub->get_name();
    }
    if (!known) {
      ggk::cli::PrintError("'" + name + "' is not a command (commands: " + names +
                           "; run 'ggk --help')");
      return 2;
    }
  }
  try {
    app.parse(argc, argv);
  } catch (const ggk::cli::ExitStatus& e) {
    return e.status;
  } catch (const CLI::ParseError& e) {
    if (e.get_exit_code() == 0) return app.exit(e);  // --help, --version
    ggk::cli::PrintError(std::string(e.what()) + " (" + HelpHint(app) + ")");
    return 2;
  } catch (...) {
    const auto [message, status] = ggk::FailureOf(std::current_exception());
    ggk::cli::PrintError(message);
    return status;
  }
  return 0;
}
