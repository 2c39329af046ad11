#pragma once
/// \file
/// A strict JSON reader that keeps where every value was read, and a cursor that turns the values
/// into typed fields with messages naming the file, the JSON path and line:column.
///
/// Why not nlohmann::json for reading: configs must refuse duplicate keys (nlohmann keeps the last
/// one), read integers exactly (no float-to-int, no wrap-around) and point at the line and column
/// of a bad value; nlohmann keeps no positions. nlohmann is still used for writing.

#include <cstdint>
#include <initializer_list>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "ggk/core/number_rule.h"

namespace ggk {

/// One JSON value (RFC 8259) with its 1-based position in the text.
///
/// Numbers keep their literal text, so a reader decides whether 3, 3.0 or 1e400 is acceptable.
/// Objects keep their members in file order; a repeated key is a parse error.
/// Thread-safety: immutable after Parse; share freely.
class JsonValue {
 public:
  enum class Kind { kNull, kBoolean, kNumber, kString, kArray, kObject };
  struct Member;

  /// Parses `text` (the whole text must be one value, surrounded only by white space).
  /// \throws ParseError(source, line, column, ...) on a syntax error, a repeated key, a control
  ///   character in a string, invalid UTF-8 escapes, or nesting deeper than kMaxDepth.
  static JsonValue Parse(std::string_view text, const std::string& source);
  /// Reads and parses a file. \throws ParseError (line 0) when it cannot be read.
  static JsonValue ParseFile(const std::string& path);

  /// Deepest nesting of arrays and objects accepted (guards the recursive reader).
  static constexpr int kMaxDepth = 64;
  /// Longest text accepted, in bytes (a config is a few kilobytes).
  static constexpr std::size_t kMaxBytes = 16u << 20;

  Kind kind() const { return kind_; }
  int line() const { return line_; }
  int column() const { return column_; }
  /// kBoolean only.
  bool boolean() const { return boolean_; }
  /// kString: the decoded string; kNumber: the literal as written.
  const std::string& text() const { return text_; }
  /// kArray: the items.
  const std::vector<JsonValue>& items() const { return items_; }
  /// kObject: the members in file order.
  const std::vector<Member>& members() const { return members_; }
  /// kObject: the member named `key`, or nullptr.
  const JsonValue* Find(std::string_view key) const;

 private:
  friend class JsonParser;
  Kind kind_ = Kind::kNull;
  int line_ = 0;
  int column_ = 0;
  bool boolean_ = false;
  std::string text_;
  std::vector<JsonValue> items_;
  std::vector<Member> members_;
};

struct JsonValue::Member {
  std::string key;
  JsonValue value;
};

/// "null", "boolean", "number", "string", "list", "object".
std::string_view ToString(JsonValue::Kind kind);

/// A value being read as a field: knows its file and JSON path (`methods[2].kernels[0]`) so every
/// typed accessor fails with "FILE:LINE:COLUMN: field 'PATH': VALUE RULE".
class JsonField {
 public:
  JsonField(const JsonValue& value, std::string source, std::string path)
      : value_(&value), source_(std::move(source)), path_(std::move(path)) {}

  const JsonValue& value() const { return *value_; }
  const std::string& path() const { return path_; }
  const std::string& source() const { return source_; }

  /// An integer literal (no fraction, no exponent) in [min, max].
  std::int64_t Integer(std::int64_t min, std::int64_t max) const;
  /// A non-negative integer literal in [min, max], exact over the whole uint64 range.
  std::uint64_t Unsigned(std::uint64_t min, std::uint64_t max) const;
  /// A finite number in [min, max]; `max_exclusive` makes the upper bound open.
  double Number(double min, double max, bool max_exclusive = false) const;
  /// A value following `rule` (an integer literal when rule.integer): "must be RULE, not X".
  double Number(const NumberRule& rule) const;
  bool Boolean() const;
  /// A string of at most `max_length` bytes.
  const std::string& String(std::size_t max_length = 4096) const;
  /// A list of at least `min_items` items (an object or scalar is an error).
  std::vector<JsonField> List(std::size_t min_items = 1) const;
  /// A list, or a single value read as a list of one.
  std::vector<JsonField> ListOrOne() const;
  /// Fails unless the value is an object.
  void RequireObject() const;
  /// The member `key` of an object (path `PATH.key`).
  JsonField Member(const JsonValue::Member& member) const;
  /// Fails unless the value is an object whose keys are all in `known` (the message lists them).
  void RequireKeys(std::initializer_list<std::string_view> known) const;
  /// The member `key` of an object, or nullopt when it is absent.
  std::optional<JsonField> Get(std::string_view key) const;
  /// The member `key` of an object; fails "the key 'KEY' is required" when it is absent.
  JsonField Required(std::string_view key) const;

  /// Throws ParseError at this value: "field 'PATH': message".
  [[noreturn]] void Fail(const std::string& message) const;

 private:
  const JsonValue* value_;
  std::string source_;
  std::string path_;
};

}  // namespace ggk
