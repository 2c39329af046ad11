#pragma once
/// \file
/// Writing files so that a reader never sees a half-written file.

#include <functional>
#include <ostream>
#include <string>

namespace ggk {

/// Calls `write` on a stream to a temporary file beside `path`, then renames it onto `path`. On any
/// failure (including an exception from `write`) the temporary file is removed, `path` is left as
/// it was, and IoError (or the callback's exception) propagates.
void WriteFileAtomically(const std::string& path, const std::function<void(std::ostream&)>& write);

}  // namespace ggk
