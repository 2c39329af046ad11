#pragma once
// Running the ggk binary (and other commands) from end-to-end tests.

#include <sys/wait.h>

#include <cstdlib>
#include <fstream>
#include <sstream>
#include <string>

#include "testing/test_support.h"

namespace ggk::testing {

/// The whole content of a text file ("" when it cannot be read).
inline std::string ReadAll(const std::string& path) {
  std::ifstream in(path);
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

/// Exit status and captured output of a command.
struct CommandResult {
  int status;
  std::string out;
  std::string err;
};

/// Runs `command_line` through the shell, capturing stdout and stderr.
inline CommandResult Shell(const std::string& command_line) {
  TemporaryFolder folder;
  const std::string command = command_line + " >" + folder.File("out") + " 2>" + folder.File("err");
  const int raw = std::system(command.c_str());
  return {WIFEXITED(raw) ? WEXITSTATUS(raw) : -1, ReadAll(folder.File("out")),
          ReadAll(folder.File("err"))};
}

/// Runs the ggk binary of this build with `arguments`.
inline CommandResult Ggk(const std::string& arguments) {
  return Shell(ggk::testing::GgkBinary() + " " + arguments);
}

}  // namespace ggk::testing
