#include "predictors/json_reader.h"

#include <string>
#include <vector>

#include "framework/input_error.h"
#include "gmock/gmock.h"
#include "gtest/gtest.h"

namespace mpteb {
namespace {

using ::testing::HasSubstr;

std::string ParseError(const std::string& text) {
  try {
    ParseJson(text, "x.json");
  } catch (const InputError& e) {
    return e.what();
  }
  return "(no InputError)";
}

TEST(JsonReaderTest, ParsesValues) {
  const JsonValue v = ParseJson(
      R"({"a": [1, -2.5e-3, 3], "b": {"c": "d\"\n\u0041"}, "e": [true, null, [1]],
          "f": false, "g": []})",
      "x.json");
  ASSERT_TRUE(v.IsObject());
  const JsonValue* a = v.Find("a");
  ASSERT_NE(a, nullptr);
  ASSERT_TRUE(a->IsNumberArray());
  EXPECT_EQ(a->numbers(), (std::vector<double>{1, -2.5e-3, 3}));
  EXPECT_EQ(v.Find("b")->Find("c")->string(), "d\"\nA");
  const JsonValue* e = v.Find("e");
  ASSERT_FALSE(e->IsNumberArray());
  ASSERT_EQ(e->size(), 3u);
  EXPECT_TRUE(e->items()[0].boolean());
  EXPECT_TRUE(e->items()[1].IsNull());
  EXPECT_FALSE(v.Find("f")->boolean());
  EXPECT_TRUE(v.Find("g")->IsNumberArray());
  EXPECT_EQ(v.Find("nope"), nullptr);
}

TEST(JsonReaderTest, FlattensNestedArrays) {
  const JsonValue v = ParseJson("[[[1, 2], [3, 4], [5, 6]]]", "x.json");
  std::vector<int> shape;
  std::vector<double> data;
  FlattenJsonNumbers(v, "x.json", "k", &shape, &data);
  EXPECT_EQ(shape, (std::vector<int>{1, 3, 2}));
  EXPECT_EQ(data, (std::vector<double>{1, 2, 3, 4, 5, 6}));
  EXPECT_THROW(FlattenJsonNumbers(ParseJson("[[1, 2], [3]]", "x.json"),
                                  "x.json", "k", &shape, &data),
               InputError);
}

TEST(JsonReaderTest, ErrorsNameTheKey) {
  EXPECT_THAT(ParseError(R"({"t": {"w": {"data": [1, 2,)"),
              HasSubstr("x.json: JSON error at byte"));
  EXPECT_THAT(ParseError(R"({"t": {"w": {"data": [1, 2,)"),
              HasSubstr("in key 't.w.data[2]'"));
  EXPECT_THAT(ParseError(R"({"t": {"w": {"data": [1, 2,)"),
              HasSubstr("truncated"));
  EXPECT_THAT(ParseError(R"({"a": NaN})"), HasSubstr("NaN"));
  EXPECT_THAT(ParseError(R"({"a": 1} x)"), HasSubstr("after the document"));
  EXPECT_THAT(ParseError(R"({"a" 1})"), HasSubstr("expected ':'"));
  EXPECT_THAT(ParseError(R"([1 2])"), HasSubstr("expected ',' or ']'"));
  EXPECT_THAT(ParseError(R"({"a": 1e999})"), HasSubstr("out of range"));
}

TEST(JsonReaderTest, WritesStrings) {
  std::string out;
  AppendJsonString("a\"b\\c\n", &out);
  EXPECT_EQ(out, "\"a\\\"b\\\\c\\n\"");
  EXPECT_EQ(ParseJson(out, "x").string(), "a\"b\\c\n");
}

}  // namespace
}  // namespace mpteb
