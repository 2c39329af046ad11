#pragma once
// Where this build's source tree, ggk binary and mpiexec are. The paths live in one generated
// source file (tests/CMakeLists.txt), not in compile definitions, so that every other test unit
// compiles to the same command in any checkout and a second clone hits the compiler cache.

#include <string>

namespace ggk::testing {

/// Absolute path of the checkout the tests were configured from.
const std::string& SourceDir();

/// Absolute path of this build's ggk command-line binary.
const std::string& GgkBinary();

/// mpiexec of the Open MPI this build found (empty in builds without MPI).
const std::string& MpiExec();

}  // namespace ggk::testing
