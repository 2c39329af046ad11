#pragma once
/// \file
/// A small reader for unquoted numeric CSV files that tracks line and column for error messages.

#include <cstdint>
#include <fstream>
#include <string>
#include <string_view>
#include <vector>

namespace ggk {

/// Reads comma-separated rows. Blank lines are skipped; fields are not quoted; a trailing '\r' is
/// removed. Every accessor throws ParseError with file, line and the field's column.
class CsvReader {
 public:
  /// Opens the file; throws ParseError (line 0) when it cannot be opened.
  explicit CsvReader(const std::string& path);

  /// Reads the next non-blank row; false at end of file.
  bool NextRow();
  /// Number of fields of the current row.
  int num_fields() const { return static_cast<int>(fields_.size()); }
  std::string_view field(int i) const { return fields_[i]; }
  /// 1-based line of the current row.
  int line() const { return line_; }
  /// 1-based column where field i starts.
  int column(int i) const { return columns_[i]; }
  const std::string& path() const { return path_; }

  /// Field i as an integer; `name` is used in the message.
  std::int64_t Int(int i, std::string_view name) const;
  /// Field i as a finite double.
  double Double(int i, std::string_view name) const;
  /// Field i as a finite double of magnitude at most `max_magnitude`; beyond it, a ParseError at
  /// the field that names the value and `rule`.
  double Double(int i, std::string_view name, double max_magnitude, std::string_view rule) const;
  /// Throws ParseError at field i (column of that field) with `message`.
  [[noreturn]] void Fail(int i, const std::string& message) const;

 private:
  std::string path_;
  std::ifstream in_;
  std::string text_;
  std::vector<std::string_view> fields_;
  std::vector<int> columns_;
  int line_ = 0;
};

}  // namespace ggk
