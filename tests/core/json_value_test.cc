#include "ggk/core/json_value.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "ggk/core/error.h"

namespace ggk {
namespace {

using ::testing::HasSubstr;

std::string Error(const std::string& text) {
  try {
    JsonValue::Parse(text, "t.json");
  } catch (const ParseError& e) {
    return e.what();
  }
  return "no error";
}

// The reader against nlohmann::json as the oracle: the same structure and values for valid text.
void ExpectSameAs(const JsonValue& v, const nlohmann::json& j) {
  switch (v.kind()) {
    case JsonValue::Kind::kNull:
      EXPECT_TRUE(j.is_null());
      break;
    case JsonValue::Kind::kBoolean:
      EXPECT_EQ(v.boolean(), j.get<bool>());
      break;
    case JsonValue::Kind::kString:
      EXPECT_EQ(v.text(), j.get<std::string>());
      break;
    case JsonValue::Kind::kNumber:
      EXPECT_EQ(std::stod(v.text()), j.get<double>());
      break;
    case JsonValue::Kind::kArray:
      ASSERT_TRUE(j.is_array());
      ASSERT_EQ(v.items().size(), j.size());
      for (std::size_t i = 0; i < v.items().size(); ++i) ExpectSameAs(v.items()[i], j[i]);
      break;
    case JsonValue::Kind::kObject:
      ASSERT_TRUE(j.is_object());
      ASSERT_EQ(v.members().size(), j.size());
      for (const auto& m : v.members()) ExpectSameAs(m.value, j.at(m.key));
      break;
  }
}

TEST(JsonValue, ReadsWhatNlohmannReads) {
  for (const std::string text :
       {"{\"a\": [1, -2.5e3, true, false, null, \"x\\n\\u00e9\\ud83d\\ude00\"], \"b\": {}}", "[]",
        "  \"plain\"  ", "0", "-0.0", "[[[[]]]]", "{\"k\": {\"k\": {\"k\": 1e-300}}}"}) {
    SCOPED_TRACE(text);
    ExpectSameAs(JsonValue::Parse(text, "t.json"), nlohmann::json::parse(text));
  }
}

TEST(JsonValue, KeepsPositionsAndOrder) {
  const JsonValue v = JsonValue::Parse("{\"b\": 1,\n  \"a\": [2,\n 3]}", "t.json");
  ASSERT_EQ(v.members().size(), 2u);
  EXPECT_EQ(v.members()[0].key, "b");
  EXPECT_EQ(v.members()[1].key, "a");
  const JsonValue& list = v.members()[1].value;
  EXPECT_EQ(list.line(), 2);
  EXPECT_EQ(list.column(), 8);
  EXPECT_EQ(list.items()[1].line(), 3);
  EXPECT_EQ(list.items()[1].column(), 2);
  EXPECT_EQ(list.items()[1].text(), "3");
}

TEST(JsonValue, RefusesWhatIsNotStrictJson) {
  EXPECT_THAT(Error("{\"a\": 1, \"a\": 2}"), HasSubstr("t.json:1:10: key 'a' appears twice"));
  EXPECT_THAT(Error("[1,]"), HasSubstr("not valid JSON"));
  EXPECT_THAT(Error("{\"a\" 1}"), HasSubstr("expected ':'"));
  EXPECT_THAT(Error("[01]"), HasSubstr("leading zeros"));
  EXPECT_THAT(Error("[1.]"), HasSubstr("a number needs a digit"));
  EXPECT_THAT(Error("\"a\tb\""), HasSubstr("control character"));
  EXPECT_THAT(Error("\"\\ud800\""), HasSubstr("surrogate"));
  EXPECT_THAT(Error("[1] 2"), HasSubstr("unexpected text after"));
  EXPECT_THAT(Error(""), HasSubstr("expected a value"));
  EXPECT_THAT(Error(std::string(100, '[') + std::string(100, ']')), HasSubstr("nested deeper"));
  EXPECT_THAT(Error("[\"\x01\"]"), HasSubstr("control character"));
  EXPECT_THAT(Error("\x7f"), HasSubstr("unexpected character '\\x7f'"));
  // Strings must be UTF-8 (a fuzzer found that nlohmann then throws when writing them back).
  EXPECT_THAT(Error("\"a\x93"
                    "b\""),
              HasSubstr("byte \\x93 is not valid UTF-8"));
  EXPECT_THAT(Error("\"\xc3\""), HasSubstr("not UTF-8"));
  EXPECT_THAT(Error("\"\xe0\x80\xaf\""), HasSubstr("not UTF-8"));      // overlong
  EXPECT_THAT(Error("\"\xed\xa0\x80\""), HasSubstr("not UTF-8"));      // a surrogate
  EXPECT_THAT(Error("\"\xf4\x90\x80\x80\""), HasSubstr("not UTF-8"));  // above U+10FFFF
  EXPECT_EQ(JsonValue::Parse("\"\xc3\xa9\xe2\x82\xac\xf0\x9f\x98\x80\"", "t").text(),
            "\xc3\xa9\xe2\x82\xac\xf0\x9f\x98\x80");
}

TEST(JsonField, TypedReadsAreExact) {
  const JsonValue v =
      JsonValue::Parse("[3, 3.0, 1e2, -4, 18446744073709551615, 1e400, 1e-400]", "t.json");
  const JsonField root(v, "t.json", "x");
  const auto items = root.List(1);
  EXPECT_EQ(items[0].Integer(0, 10), 3);
  EXPECT_THROW(items[1].Integer(0, 10), ParseError);
  EXPECT_THROW(items[2].Integer(0, 1000), ParseError);
  EXPECT_EQ(items[2].Number(0, 1000), 100.0);
  EXPECT_THROW(items[3].Unsigned(0, 10), ParseError);
  EXPECT_EQ(items[4].Unsigned(0, UINT64_MAX), UINT64_MAX);
  EXPECT_THROW(items[4].Integer(INT64_MIN, INT64_MAX), ParseError);
  EXPECT_THROW(items[5].Number(-1e308, 1e308), ParseError);
  EXPECT_EQ(items[6].Number(0, 1), 0.0);  // underflow is zero, not an error
  try {
    items[0].Integer(5, 9);
    FAIL();
  } catch (const ParseError& e) {
    EXPECT_STREQ(e.what(), "t.json:1:2: field 'x[0]': 3 is outside the range 5 to 9");
  }
}

TEST(Printable, EscapesAndCuts) {
  EXPECT_EQ(Printable("ab\ncd\x01\xff"), "ab\\ncd\\x01\\xff");
  EXPECT_EQ(Printable(std::string(100, 'x'), 10), std::string(10, 'x') + "...");
  EXPECT_EQ(Printable("short", 10), "short");
}

}  // namespace
}  // namespace ggk
