#include "ggk/core/csv_reader.h"

#include <fmt/format.h>

#include <charconv>
#include <cmath>

#include "ggk/core/error.h"
#include "ggk/core/input_file.h"

namespace ggk {

CsvReader::CsvReader(const std::string& path) : path_(path) {
  CheckInputFile(path, "file for reading");
  in_.open(path);
  if (!in_) throw ParseError(path, 0, 0, "cannot open file for reading (does it exist?)");
}

bool CsvReader::NextRow() {
  while (std::getline(in_, text_)) {
    ++line_;
    if (!text_.empty() && text_.back() == '\r') text_.pop_back();
    if (text_.find_first_not_of(" \t") == std::string::npos) continue;
    fields_.clear();
    columns_.clear();
    std::size_t start = 0;
    while (true) {
      const std::size_t comma = text_.find(',', start);
      const std::size_t end = comma == std::string::npos ? text_.size() : comma;
      fields_.emplace_back(text_.data() + start, end - start);
      columns_.push_back(static_cast<int>(start) + 1);
      if (comma == std::string::npos) break;
      start = comma + 1;
    }
    return true;
  }
  return false;
}

void CsvReader::Fail(int i, const std::string& message) const {
  throw ParseError(path_, line_, i < static_cast<int>(columns_.size()) ? columns_[i] : 0, message);
}

std::int64_t CsvReader::Int(int i, std::string_view name) const {
  const std::string_view text = fields_[i];
  std::int64_t value = 0;
  const auto [ptr, ec] = std::from_chars(text.data(), text.data() + text.size(), value);
  if (text.empty() || ec != std::errc() || ptr != text.data() + text.size()) {
    Fail(i, fmt::format("field '{}' = '{}' is not an integer", name, text));
  }
  return value;
}

double CsvReader::Double(int i, std::string_view name) const {
  const std::string_view text = fields_[i];
  double value = 0.0;
  const auto [ptr, ec] = std::from_chars(text.data(), text.data() + text.size(), value);
  if (text.empty() || ec != std::errc() || ptr != text.data() + text.size()) {
    Fail(i, fmt::format("field '{}' = '{}' is not a number", name, text));
  }
  if (!std::isfinite(value)) Fail(i, fmt::format("field '{}' = '{}' is not finite", name, text));
  return value;
}

double CsvReader::Double(int i, std::string_view name, double max_magnitude,
                         std::string_view rule) const {
  const double value = Double(i, name);
  if (std::abs(value) > max_magnitude) {
    Fail(i, fmt::format("field '{}' = '{}' is outside {}", name, fields_[i], rule));
  }
  return value;
}

}  // namespace ggk
