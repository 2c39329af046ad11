// ggk: the command-line front end. Parsing, printing and files only; algorithms live in the
// library.

#include <CLI/CLI.hpp>
#include <exception>
#include <iostream>

#include "command.h"
#include "ggk/core/error.h"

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
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    if (e.get_exit_code() == 0) return app.exit(e);  // --help, --version
    std::cerr << "ggk: " << e.what() << " (run 'ggk --help')\n";
    return 2;
  } catch (const ggk::Error& e) {
    std::cerr << "ggk: " << e.what() << "\n";
    return 2;
  } catch (const std::exception& e) {
    std::cerr << "ggk: unexpected error: " << e.what() << "\n";
    return 1;
  }
  return 0;
}
