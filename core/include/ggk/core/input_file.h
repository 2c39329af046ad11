#pragma once
/// \file
/// The checks every reader of an input file makes before it reads a byte.

#include <cstdint>
#include <string>
#include <string_view>

namespace ggk {

/// Checks that `path` names a regular file (or a pipe or device) that can be opened for reading
/// and returns its size in bytes (0 for pipes and devices).
/// \throws ParseError(path, 0, 0, ...) when it does not exist ("cannot open WHAT (does it
///   exist?)"), is a folder ("is a folder, not a WHAT"), or cannot be opened.
std::uintmax_t CheckInputFile(const std::string& path, std::string_view what = "file");

}  // namespace ggk
