#include "ggk/core/json_value.h"

#include <fmt/format.h>
#include <fmt/ranges.h>

#include <algorithm>
#include <cerrno>
#include <charconv>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <limits>
#include <sstream>
#include <unordered_set>

#include "ggk/core/error.h"
#include "ggk/core/input_file.h"

namespace ggk {

// Recursive descent over the text; positions are counted as it goes (columns in bytes).
class JsonParser {
 public:
  JsonParser(std::string_view text, const std::string& source) : text_(text), source_(source) {}

  JsonValue ParseDocument() {
    SkipSpace();
    JsonValue root = ParseValue(0);
    SkipSpace();
    if (pos_ != text_.size()) Fail("unexpected text after the JSON value");
    return root;
  }

 private:
  [[noreturn]] void Fail(const std::string& message) const {
    throw ParseError(source_, line_, column_, "not valid JSON: " + message);
  }
  [[noreturn]] void FailAt(int line, int column, const std::string& message) const {
    throw ParseError(source_, line, column, message);
  }
  bool AtEnd() const { return pos_ >= text_.size(); }
  char Peek() const { return AtEnd() ? '\0' : text_[pos_]; }
  void Advance() {
    if (text_[pos_] == '\n') {
      ++line_;
      column_ = 1;
    } else {
      ++column_;
    }
    ++pos_;
  }
  void SkipSpace() {
    while (!AtEnd() && (Peek() == ' ' || Peek() == '\t' || Peek() == '\n' || Peek() == '\r'))
      Advance();
  }
  void Expect(char c) {
    if (Peek() != c) {
      if (AtEnd()) Fail(fmt::format("expected '{}' but the text ended", c));
      Fail(fmt::format("expected '{}', found '{}'", c, Printable(std::string(1, Peek()))));
    }
    Advance();
  }
  void ExpectWord(std::string_view word) {
    for (char c : word) {
      if (Peek() != c) Fail(fmt::format("expected '{}'", word));
      Advance();
    }
  }

  JsonValue ParseValue(int depth) {
    if (depth > JsonValue::kMaxDepth)
      Fail(fmt::format("nested deeper than {} lists and objects", JsonValue::kMaxDepth));
    JsonValue v;
    v.line_ = line_;
    v.column_ = column_;
    if (AtEnd()) Fail("expected a value but the text ended");
    const char c = Peek();
    if (c == '{') {
      v.kind_ = JsonValue::Kind::kObject;
      ParseObject(v, depth);
    } else if (c == '[') {
      v.kind_ = JsonValue::Kind::kArray;
      Advance();
      SkipSpace();
      if (Peek() == ']') {
        Advance();
        return v;
      }
      for (;;) {
        SkipSpace();
        v.items_.push_back(ParseValue(depth + 1));
        SkipSpace();
        if (Peek() == ',') {
          Advance();
          continue;
        }
        Expect(']');
        break;
      }
    } else if (c == '"') {
      v.kind_ = JsonValue::Kind::kString;
      v.text_ = ParseString();
    } else if (c == 't') {
      ExpectWord("true");
      v.kind_ = JsonValue::Kind::kBoolean;
      v.boolean_ = true;
    } else if (c == 'f') {
      ExpectWord("false");
      v.kind_ = JsonValue::Kind::kBoolean;
    } else if (c == 'n') {
      ExpectWord("null");
    } else if (c == '-' || (c >= '0' && c <= '9')) {
      v.kind_ = JsonValue::Kind::kNumber;
      v.text_ = ParseNumber();
    } else {
      Fail(fmt::format("unexpected character '{}'", Printable(std::string(1, c))));
    }
    return v;
  }

  void ParseObject(JsonValue& v, int depth) {
    Advance();  // '{'
    SkipSpace();
    if (Peek() == '}') {
      Advance();
      return;
    }
    std::unordered_set<std::string> seen;
    for (;;) {
      SkipSpace();
      const int key_line = line_;
      const int key_column = column_;
      if (Peek() != '"') Fail("expected a quoted key");
      std::string key = ParseString();
      if (!seen.insert(key).second) {
        FailAt(key_line, key_column,
               fmt::format("key '{}' appears twice in one object (each key may be given once)",
                           Printable(key)));
      }
      SkipSpace();
      Expect(':');
      SkipSpace();
      JsonValue value = ParseValue(depth + 1);
      v.members_.push_back({std::move(key), std::move(value)});
      SkipSpace();
      if (Peek() == ',') {
        Advance();
        continue;
      }
      Expect('}');
      break;
    }
  }

  unsigned ParseHex4() {
    unsigned code = 0;
    for (int k = 0; k < 4; ++k) {
      const char h = Peek();
      unsigned digit;
      if (h >= '0' && h <= '9') {
        digit = static_cast<unsigned>(h - '0');
      } else if (h >= 'a' && h <= 'f') {
        digit = static_cast<unsigned>(h - 'a' + 10);
      } else if (h >= 'A' && h <= 'F') {
        digit = static_cast<unsigned>(h - 'A' + 10);
      } else {
        Fail("\\u must be followed by four hex digits");
      }
      code = code * 16 + digit;
      Advance();
    }
    return code;
  }

  static void AppendUtf8(std::string& out, unsigned code) {
    if (code < 0x80) {
      out += static_cast<char>(code);
    } else if (code < 0x800) {
      out += static_cast<char>(0xc0 | (code >> 6));
      out += static_cast<char>(0x80 | (code & 0x3f));
    } else if (code < 0x10000) {
      out += static_cast<char>(0xe0 | (code >> 12));
      out += static_cast<char>(0x80 | ((code >> 6) & 0x3f));
      out += static_cast<char>(0x80 | (code & 0x3f));
    } else {
      out += static_cast<char>(0xf0 | (code >> 18));
      out += static_cast<char>(0x80 | ((code >> 12) & 0x3f));
      out += static_cast<char>(0x80 | ((code >> 6) & 0x3f));
      out += static_cast<char>(0x80 | (code & 0x3f));
    }
  }

  // One multi-byte UTF-8 character, checked (RFC 3629: no overlong forms, no surrogates, at most
  // U+10FFFF): configs are UTF-8 text, and strings are written back as JSON.
  void AppendUtf8Sequence(std::string& out) {
    const auto lead = static_cast<unsigned char>(Peek());
    int follow = 0;
    unsigned char low = 0x80, high = 0xbf;
    if (lead >= 0xc2 && lead <= 0xdf) {
      follow = 1;
    } else if (lead >= 0xe0 && lead <= 0xef) {
      follow = 2;
      if (lead == 0xe0) low = 0xa0;
      if (lead == 0xed) high = 0x9f;
    } else if (lead >= 0xf0 && lead <= 0xf4) {
      follow = 3;
      if (lead == 0xf0) low = 0x90;
      if (lead == 0xf4) high = 0x8f;
    } else {
      Fail(fmt::format("byte {} is not valid UTF-8", Printable(std::string(1, Peek()))));
    }
    out += Peek();
    Advance();
    for (int k = 0; k < follow; ++k) {
      const auto next = static_cast<unsigned char>(Peek());
      if (AtEnd() || next < low || next > high) Fail("a string holds bytes that are not UTF-8");
      low = 0x80;
      high = 0xbf;
      out += Peek();
      Advance();
    }
  }

  std::string ParseString() {
    Advance();  // opening quote
    std::string out;
    for (;;) {
      if (AtEnd()) Fail("a string is not closed");
      const char c = Peek();
      if (c == '"') {
        Advance();
        return out;
      }
      if (static_cast<unsigned char>(c) < 0x20)
        Fail("a control character inside a string (write it as an escape such as \\n)");
      if (static_cast<unsigned char>(c) >= 0x80) {
        AppendUtf8Sequence(out);
        continue;
      }
      if (c != '\\') {
        out += c;
        Advance();
        continue;
      }
      Advance();
      if (AtEnd()) Fail("a string is not closed");
      const char e = Peek();
      Advance();
      switch (e) {
        case '"':
          out += '"';
          break;
        case '\\':
          out += '\\';
          break;
        case '/':
          out += '/';
          break;
        case 'b':
          out += '\b';
          break;
        case 'f':
          out += '\f';
          break;
        case 'n':
          out += '\n';
          break;
        case 'r':
          out += '\r';
          break;
        case 't':
          out += '\t';
          break;
        case 'u': {
          unsigned code = ParseHex4();
          if (code >= 0xd800 && code <= 0xdbff) {
            if (Peek() != '\\') Fail("a high surrogate \\u escape without its low half");
            Advance();
            if (Peek() != 'u') Fail("a high surrogate \\u escape without its low half");
            Advance();
            const unsigned low = ParseHex4();
            if (low < 0xdc00 || low > 0xdfff) Fail("a high surrogate followed by no low surrogate");
            code = 0x10000 + ((code - 0xd800) << 10) + (low - 0xdc00);
          } else if (code >= 0xdc00 && code <= 0xdfff) {
            Fail("a low surrogate \\u escape without its high half");
          }
          AppendUtf8(out, code);
          break;
        }
        default:
          Fail(fmt::format("unknown escape '\\{}'", Printable(std::string(1, e))));
      }
    }
  }

  std::string ParseNumber() {
    const std::size_t start = pos_;
    const auto digits = [&] {
      if (!(Peek() >= '0' && Peek() <= '9')) Fail("a number needs a digit here");
      while (Peek() >= '0' && Peek() <= '9') Advance();
    };
    if (Peek() == '-') Advance();
    if (Peek() == '0') {
      Advance();
      if (Peek() >= '0' && Peek() <= '9') Fail("a number must not have leading zeros");
    } else {
      digits();
    }
    if (Peek() == '.') {
      Advance();
      digits();
    }
    if (Peek() == 'e' || Peek() == 'E') {
      Advance();
      if (Peek() == '+' || Peek() == '-') Advance();
      digits();
    }
    return std::string(text_.substr(start, pos_ - start));
  }

  std::string_view text_;
  const std::string& source_;
  std::size_t pos_ = 0;
  int line_ = 1;
  int column_ = 1;
};

JsonValue JsonValue::Parse(std::string_view text, const std::string& source) {
  if (text.size() > kMaxBytes) {
    throw ParseError(source, 0, 0,
                     fmt::format("{} bytes is larger than the {} bytes a JSON config may have",
                                 text.size(), kMaxBytes));
  }
  return JsonParser(text, source).ParseDocument();
}

JsonValue JsonValue::ParseFile(const std::string& path) {
  if (CheckInputFile(path, "JSON file") > kMaxBytes) {
    throw ParseError(path, 0, 0,
                     fmt::format("is larger than the {} bytes a JSON config may have", kMaxBytes));
  }
  std::ifstream in(path, std::ios::binary);
  if (!in) throw ParseError(path, 0, 0, "cannot open the file (does it exist?)");
  std::string text;
  char buffer[65536];
  while (in.read(buffer, sizeof buffer) || in.gcount() > 0) {
    text.append(buffer, static_cast<std::size_t>(in.gcount()));
    if (text.size() > kMaxBytes) {
      throw ParseError(
          path, 0, 0, fmt::format("is larger than the {} bytes a JSON config may have", kMaxBytes));
    }
  }
  if (in.bad()) throw ParseError(path, 0, 0, "cannot read the file");
  return Parse(text, path);
}

const JsonValue* JsonValue::Find(std::string_view key) const {
  for (const Member& m : members_) {
    if (m.key == key) return &m.value;
  }
  return nullptr;
}

std::string_view ToString(JsonValue::Kind kind) {
  switch (kind) {
    case JsonValue::Kind::kNull:
      return "null";
    case JsonValue::Kind::kBoolean:
      return "boolean";
    case JsonValue::Kind::kNumber:
      return "number";
    case JsonValue::Kind::kString:
      return "string";
    case JsonValue::Kind::kArray:
      return "list";
    case JsonValue::Kind::kObject:
      return "object";
  }
  return "?";
}

namespace {
// The value as it appears in a message: strings quoted, numbers as written, containers by kind.
std::string Shown(const JsonValue& v) {
  switch (v.kind()) {
    case JsonValue::Kind::kString:
      return fmt::format("\"{}\"", Printable(v.text()));
    case JsonValue::Kind::kNumber:
      return Printable(v.text(), 40);
    case JsonValue::Kind::kBoolean:
      return v.boolean() ? "true" : "false";
    default:
      return std::string(ToString(v.kind()));
  }
}
}  // namespace

void JsonField::Fail(const std::string& message) const {
  throw ParseError(source_, value_->line(), value_->column(),
                   fmt::format("field '{}': {}", Printable(path_, 80), Printable(message, 240)));
}

// An integer literal of type T in [min, max]; from_chars refuses a '-' for unsigned T.
template <typename T>
T ReadInteger(const JsonField& f, T min, T max) {
  const JsonValue& v = f.value();
  if (v.kind() != JsonValue::Kind::kNumber)
    f.Fail(fmt::format("must be an integer, not a {} ({})", ToString(v.kind()), Shown(v)));
  const std::string& t = v.text();
  if (t.find_first_of(".eE") != std::string::npos)
    f.Fail(fmt::format("{} must be an integer (no fraction or exponent)", Shown(v)));
  T out = 0;
  const auto [end, ec] = std::from_chars(t.data(), t.data() + t.size(), out);
  if (ec != std::errc() || end != t.data() + t.size() || out < min || out > max)
    f.Fail(fmt::format("{} is outside the range {} to {}", Shown(v), min, max));
  return out;
}

std::int64_t JsonField::Integer(std::int64_t min, std::int64_t max) const {
  return ReadInteger(*this, min, max);
}

std::uint64_t JsonField::Unsigned(std::uint64_t min, std::uint64_t max) const {
  return ReadInteger(*this, min, max);
}

double JsonField::Number(double min, double max, bool max_exclusive) const {
  const JsonValue& v = *value_;
  if (v.kind() != JsonValue::Kind::kNumber)
    Fail(fmt::format("must be a number, not a {} ({})", ToString(v.kind()), Shown(v)));
  const std::string& t = v.text();
  // strtod rather than from_chars: on overflow it returns HUGE_VAL, on underflow a value of
  // magnitude below 1, so the two can be told apart (JSON numbers have no locale-dependent part).
  errno = 0;
  char* end = nullptr;
  const double out = std::strtod(t.c_str(), &end);
  const bool overflow = errno == ERANGE && std::abs(out) > 1.0;
  if (end != t.c_str() + t.size() || overflow || !std::isfinite(out))
    Fail(fmt::format("{} is not a finite double-precision number", Shown(v)));
  if (max_exclusive && (out < min || out >= max))
    Fail(fmt::format("{} must be >= {} and < {}", Shown(v), min, max));
  if (out < min || out > max)
    Fail(fmt::format("{} is outside the range {} to {}", Shown(v), min, max));
  return out;
}

double JsonField::Number(const NumberRule& rule) const {
  // Integers are read as exact literals (1.5, 1e3 and 400 digits refused as such).
  const double value =
      rule.integer
          ? static_cast<double>(Integer(std::numeric_limits<std::int64_t>::min(),
                                        std::numeric_limits<std::int64_t>::max()))
          : Number(-std::numeric_limits<double>::max(), std::numeric_limits<double>::max());
  if (!rule.Holds(value)) Fail(fmt::format("must be {}, not {}", rule.Text(), Shown(*value_)));
  return value;
}

bool JsonField::Boolean() const {
  if (value_->kind() != JsonValue::Kind::kBoolean)
    Fail(fmt::format("must be true or false, not {}", Shown(*value_)));
  return value_->boolean();
}

const std::string& JsonField::String(std::size_t max_length) const {
  if (value_->kind() != JsonValue::Kind::kString)
    Fail(fmt::format("must be a string, not a {} ({})", ToString(value_->kind()), Shown(*value_)));
  if (value_->text().size() > max_length)
    Fail(fmt::format("{} is longer than {} bytes", Shown(*value_), max_length));
  return value_->text();
}

std::vector<JsonField> JsonField::List(std::size_t min_items) const {
  if (value_->kind() != JsonValue::Kind::kArray)
    Fail(fmt::format("must be a list, not a {} ({})", ToString(value_->kind()), Shown(*value_)));
  if (value_->items().size() < min_items)
    Fail(fmt::format("has {} items; at least {} needed", value_->items().size(), min_items));
  std::vector<JsonField> out;
  for (std::size_t i = 0; i < value_->items().size(); ++i)
    out.emplace_back(value_->items()[i], source_, fmt::format("{}[{}]", path_, i));
  return out;
}

std::vector<JsonField> JsonField::ListOrOne() const {
  if (value_->kind() == JsonValue::Kind::kArray) return List(1);
  return {*this};
}

void JsonField::RequireObject() const {
  if (value_->kind() != JsonValue::Kind::kObject)
    Fail(fmt::format("must be an object {{...}}, not a {}", ToString(value_->kind())));
}

JsonField JsonField::Member(const JsonValue::Member& member) const {
  return JsonField(member.value, source_, path_.empty() ? member.key : path_ + "." + member.key);
}

void JsonField::RequireKeys(std::initializer_list<std::string_view> known) const {
  RequireObject();
  for (const JsonValue::Member& m : value_->members()) {
    if (std::find(known.begin(), known.end(), m.key) == known.end()) {
      Member(m).Fail(fmt::format("is not a known key (known: {})", fmt::join(known, ", ")));
    }
  }
}

std::optional<JsonField> JsonField::Get(std::string_view key) const {
  RequireObject();
  for (const JsonValue::Member& m : value_->members()) {
    if (m.key == key) return Member(m);
  }
  return std::nullopt;
}

JsonField JsonField::Required(std::string_view key) const {
  std::optional<JsonField> field = Get(key);
  if (!field) Fail(fmt::format("the key '{}' is required", key));
  return *field;
}

}  // namespace ggk
