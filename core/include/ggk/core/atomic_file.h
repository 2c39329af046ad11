#pragma once
/// \file
/// Writing files so that a reader never sees a half-written file, even after a crash or kill -9.

#include <functional>
#include <ostream>
#include <string>
#include <string_view>

namespace ggk {

/// Calls `write` on a stream to a temporary file `PATH.tmp-HOST-PID-N` beside `path`, flushes it to
/// disk (fsync), renames it onto `path` and syncs the folder, so that after a crash `path` holds
/// either the old or the new content, complete. On any failure (including an exception from
/// `write`) the temporary file is removed, `path` is left as it was, and IoError (or the
/// callback's exception) propagates. Stale temporary files of `path` left by a killed process
/// of this machine (HOST is its name; one whose PID no longer runs) are removed first; other
/// machines' temporaries in a shared folder are left to them. While a write is in progress its
/// temporary file is registered, so RemoveTemporaryFilesOnSignal can delete it when the process is
/// interrupted. Thread-safe.
void WriteFileAtomically(const std::string& path, const std::function<void(std::ostream&)>& write);

/// Removes, in `folder` (not recursively), every temporary file `NAME.tmp-HOST-PID-N` of
/// WriteFileAtomically written on this machine whose process PID no longer runs (and those of the
/// older form `NAME.tmp-PID-N`). Returns how many were removed.
int RemoveStaleTemporaryFiles(const std::string& folder);

/// Installs SIGINT and SIGTERM handlers that delete the temporary files of the writes in progress,
/// then re-raise the signal with its default action (the exit status stays that of the signal).
void RemoveTemporaryFilesOnSignal();

/// The line those handlers write to stderr before re-raising, for example how to resume the work
/// the signal stopped (at most 1,023 bytes are kept; empty: none). Set it before the work starts:
/// the handler reads it without locking.
void SetSignalMessage(std::string_view line);

}  // namespace ggk
