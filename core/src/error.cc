#include "ggk/core/error.h"

#include <fmt/format.h>

namespace ggk {
namespace {
std::string FormatPosition(const std::string& file, int line, int column,
                           const std::string& message) {
  if (line <= 0) return fmt::format("{}: {}", file, message);
  if (column <= 0) return fmt::format("{}:{}: {}", file, line, message);
  return fmt::format("{}:{}:{}: {}", file, line, column, message);
}
}  // namespace

ParseError::ParseError(std::string file, int line, int column, const std::string& message)
    : Error(FormatPosition(file, line, column, message)),
      file_(std::move(file)),
      line_(line),
      column_(column),
      reason_(message) {}

namespace internal {
void CheckFailed(const char* condition, const char* file, int line) {
  throw InternalError(
      fmt::format("internal check failed: {} at {}:{} (a bug in ggk; please report it)", condition,
                  file, line));
}
}  // namespace internal
}  // namespace ggk
