#pragma once
// Private: line reading and whitespace tokenising with columns, for the graph file readers.

#include <fmt/format.h>

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdint>
#include <fstream>
#include <string>
#include <string_view>
#include <vector>

#include "ggk/core/error.h"
#include "ggk/core/input_file.h"
#include "ggk/core/memory_budget.h"

namespace ggk::internal {

struct Token {
  std::string_view text;
  int column;  // 1-based
};

/// Reads a text file line by line, splitting each line into whitespace-separated tokens.
class TextLines {
 public:
  explicit TextLines(const std::string& path)
      : path_(path), file_bytes_(CheckInputFile(path, "file for reading")) {
    in_.open(path, std::ios::binary);
    if (!in_) throw ParseError(path, 0, 0, "cannot open file for reading (does it exist?)");
  }

  /// Size of the file in bytes (0 for a pipe): bounds what its header may ask to allocate.
  std::uintmax_t file_bytes() const { return file_bytes_; }

  /// Next line, tokenised; false at end of file.
  bool Next() {
    if (!std::getline(in_, text_)) return false;
    ++line_;
    if (!text_.empty() && text_.back() == '\r') text_.pop_back();
    tokens_.clear();
    std::size_t i = 0;
    while (i < text_.size()) {
      while (i < text_.size() && (text_[i] == ' ' || text_[i] == '\t')) ++i;
      if (i >= text_.size()) break;
      const std::size_t start = i;
      while (i < text_.size() && text_[i] != ' ' && text_[i] != '\t') ++i;
      tokens_.push_back(
          {std::string_view(text_).substr(start, i - start), static_cast<int>(start) + 1});
    }
    return true;
  }

  const std::string& text() const { return text_; }
  const std::vector<Token>& tokens() const { return tokens_; }
  int line() const { return line_; }
  const std::string& path() const { return path_; }

  [[noreturn]] void Fail(int column, const std::string& message) const {
    throw ParseError(path_, line_, column, message);
  }
  /// Refuses a header's node count (token i) that would make a small file allocate a lot: more
  /// than max(2^20, 16 per byte of the file) nodes, or more memory than MemoryBudget() for the
  /// graph and an engine's per-node workspace (about 48 bytes a node).
  void CheckNodeCount(std::size_t i, std::uint64_t nodes) const {
    const std::uint64_t plausible = std::max<std::uint64_t>(1u << 20, 16 * file_bytes_);
    if (file_bytes_ > 0 && nodes > plausible) {
      Fail(tokens_[i].column,
           fmt::format("{} nodes declared in a file of {} bytes: at most {} (16 a byte) are "
                       "accepted",
                       nodes, file_bytes_, plausible));
    }
    try {
      CheckMemory(fmt::format("{} nodes", nodes), nodes * 48);
    } catch (const InvalidArgument& e) {
      Fail(tokens_[i].column, e.what());
    }
  }
  /// Refuses a header's count of entry lines (token i) that the file is far too short to hold
  /// (each line takes at least `min_line_bytes`; a few thousand lines of slack keep the precise
  /// "truncated file" message of the reader for small files), or whose arcs exceed
  /// MemoryBudget(). What is reserved from the count is then bounded by the file's size.
  void CheckEntryCount(std::size_t i, std::uint64_t entries, std::uint64_t min_line_bytes,
                       std::string_view what) const {
    constexpr std::uint64_t kSlack = 4096;
    if (file_bytes_ > 0 && entries > file_bytes_ / min_line_bytes + kSlack) {
      Fail(tokens_[i].column,
           fmt::format("{} {} declared, but a file of {} bytes holds at most {} (truncated file?)",
                       entries, what, file_bytes_, file_bytes_ / min_line_bytes));
    }
    try {
      CheckMemory(fmt::format("{} {}", entries, what), entries * 32);
    } catch (const InvalidArgument& e) {
      Fail(tokens_[i].column, e.what());
    }
  }

  /// Token i as an unsigned integer.
  std::uint64_t Unsigned(std::size_t i, std::string_view what) const {
    const Token& t = tokens_[i];
    std::uint64_t value = 0;
    const auto [ptr, ec] = std::from_chars(t.text.data(), t.text.data() + t.text.size(), value);
    if (ec != std::errc() || ptr != t.text.data() + t.text.size()) {
      Fail(t.column, fmt::format("{} '{}' is not a non-negative integer", what, t.text));
    }
    return value;
  }
  /// Token i as a 1-based node id in [1, n], returned 0-based.
  std::uint32_t NodeId(std::size_t i, std::uint64_t n, std::string_view what) const {
    const std::uint64_t id = Unsigned(i, what);
    if (id < 1 || id > n) {
      Fail(tokens_[i].column,
           fmt::format("{} {} is outside [1, {}] (ids in this file are 1-based)", what, id, n));
    }
    return static_cast<std::uint32_t>(id - 1);
  }
  /// Token i as a finite weight >= 0.
  double Weight(std::size_t i) const {
    const Token& t = tokens_[i];
    double value = 0.0;
    const auto [ptr, ec] = std::from_chars(t.text.data(), t.text.data() + t.text.size(), value);
    if (ec != std::errc() || ptr != t.text.data() + t.text.size()) {
      Fail(t.column, fmt::format("weight '{}' is not a number", t.text));
    }
    if (!std::isfinite(value)) Fail(t.column, fmt::format("weight '{}' is not finite", t.text));
    if (value < 0.0)
      Fail(t.column, fmt::format("weight {} is negative; weights must be >= 0", t.text));
    return value;
  }

 private:
  std::string path_;
  std::uintmax_t file_bytes_ = 0;
  std::ifstream in_;
  std::string text_;
  std::vector<Token> tokens_;
  int line_ = 0;
};

}  // namespace ggk::internal
