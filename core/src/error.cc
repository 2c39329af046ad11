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

std::string Printable(std::string_view text, std::size_t max_length) {
  std::string out;
  for (std::size_t i = 0; i < text.size(); ++i) {
    if (out.size() >= max_length) {
      out += "...";
      break;
    }
    const auto c = static_cast<unsigned char>(text[i]);
    if (c == '\n') {
      out += "\\n";
    } else if (c < 0x20 || c >= 0x7f) {
      out += fmt::format("\\x{:02x}", c);
    } else {
      out += static_cast<char>(c);
    }
  }
  return out;
}

namespace internal {
void CheckFailed(const char* condition, const char* file, int line) {
  throw InternalError(
      fmt::format("internal check failed: {} at {}:{} (a bug in ggk; please report it)", condition,
                  file, line));
}
}  // namespace internal
}  // namespace ggk
