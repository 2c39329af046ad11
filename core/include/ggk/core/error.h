#pragma once
/// \file
/// The ggk::Error family. Caller mistakes (bad file, bad option, bad data) throw one of these; the
/// message says what went wrong, where (file:line:column or option field), the offending value, the
/// rule it broke and how to fix it. Expected outcomes (no convergence, singular system) are not
/// errors: they are reported in a solver's Summary.

#include <cstddef>
#include <stdexcept>
#include <string>
#include <string_view>

namespace ggk {

/// Base of every exception ggk throws on purpose.
class Error : public std::runtime_error {
 public:
  explicit Error(const std::string& message) : std::runtime_error(message) {}
};

/// An option, argument or data value breaks a documented rule.
class InvalidArgument : public Error {
 public:
  explicit InvalidArgument(const std::string& message) : Error(message) {}
};

/// A file or text could not be parsed. Carries the position; line and column are 1-based, 0 when
/// not applicable (for example a file that is empty as a whole). what() reads
/// "file:line:column: message".
class ParseError : public Error {
 public:
  ParseError(std::string file, int line, int column, const std::string& message);

  const std::string& file() const { return file_; }
  int line() const { return line_; }
  int column() const { return column_; }
  /// The message without the position prefix.
  const std::string& reason() const { return reason_; }

 private:
  std::string file_;
  int line_;
  int column_;
  std::string reason_;
};

/// A file could not be opened, read, written or renamed.
class IoError : public Error {
 public:
  explicit IoError(const std::string& message) : Error(message) {}
};

/// A request needs more memory than ggk may use (MemoryBudget(), GGK_MEMORY_LIMIT) or than the
/// machine has; the message names the estimate and the limit. The command line exits 3 on it.
class ResourceExhausted : public Error {
 public:
  explicit ResourceExhausted(const std::string& message) : Error(message) {}
};

/// A computation produced a non-finite value or broke down numerically.
class NumericalError : public Error {
 public:
  explicit NumericalError(const std::string& message) : Error(message) {}
};

/// Thrown by GGK_CHECK: a broken internal invariant, that is, a bug in ggk.
class InternalError : public Error {
 public:
  explicit InternalError(const std::string& message) : Error(message) {}
};

/// `text` made safe to quote in a one-line message: bytes that are not printable ASCII are written
/// as \xNN (a newline as \n), and a text longer than `max_length` is cut there with "...".
std::string Printable(std::string_view text, std::size_t max_length = 60);

namespace internal {
[[noreturn]] void CheckFailed(const char* condition, const char* file, int line);
}  // namespace internal

}  // namespace ggk

/// Always-on invariant check (kept in Release builds). Use for ggk's own invariants, never to
/// validate user input (throw InvalidArgument or ParseError for that).
#define GGK_CHECK(condition)                                                        \
  do {                                                                              \
    if (!(condition)) ::ggk::internal::CheckFailed(#condition, __FILE__, __LINE__); \
  } while (false)
