#include "marionette_fw/json_reader.h"

#include <cmath>
#include <cstring>
#include <utility>
#include <vector>
#include <string>

#include <gtest/gtest.h>

namespace marionette_fw {
namespace {

int Tokenise(const std::string& s, JsonToken* t, int capacity = 32) { return TokeniseJson(s.data(), s.size(), t, capacity); }

TEST(JsonReader, TokenisesNestedValuesAndFindsKeys) {
  const std::string s = R"( {"a": [1, -2.5e1, {"b": true}], "c": "x\"y", "d": null, "e": {}} )";
  JsonToken t[32];
  const int n = Tokenise(s, t);
  ASSERT_GT(n, 0);
  EXPECT_EQ(t[0].type, JsonType::kObject);
  EXPECT_EQ(t[0].size, 4);
  EXPECT_EQ(t[0].next, n);
  const int a = JsonFind(s.data(), t, 0, "a");
  ASSERT_GE(a, 0);
  EXPECT_EQ(t[a].type, JsonType::kArray);
  EXPECT_EQ(t[a].size, 3);
  double v = 0.0;
  ASSERT_TRUE(JsonNumber(s.data(), t[a + 2], &v));
  EXPECT_DOUBLE_EQ(v, -25.0);
  const int c = JsonFind(s.data(), t, 0, "c");
  ASSERT_GE(c, 0);
  EXPECT_EQ(std::string(s.data() + t[c].start, t[c].end - t[c].start), "x\\\"y");
  EXPECT_EQ(t[JsonFind(s.data(), t, 0, "d")].type, JsonType::kNull);
  EXPECT_EQ(t[JsonFind(s.data(), t, 0, "e")].size, 0);
  EXPECT_EQ(JsonFind(s.data(), t, 0, "b"), -1);  // only the top level
}

TEST(JsonReader, RejectsMalformedText) {
  JsonToken t[32];
  for (const char* bad : {"", "{", "{\"a\":}", "{\"a\" 1}", "{\"a\":1,}", "[1 2]", "{\"a\":01}", "{\"a\":1.}",
                          "{\"a\":tru}", "{\"a\":\"\\u0041\"}", "{a:1}", "{\"a\":1} x", "{\"a\":\"line\nbreak\"}",
                          "[[[[[[[[[[1]]]]]]]]]]", "{\"a\":-}", "\"unterminated"}) {
    EXPECT_LT(Tokenise(bad, t), 0) << bad;
  }
  EXPECT_LT(Tokenise("[1,2,3,4,5]", t, 3), 0);  // over capacity
}

TEST(JsonReader, NumbersAreCorrectlyRoundedAndNestingCountsContainers) {
  JsonToken t[32];
  for (const auto& [text, expected] : std::vector<std::pair<std::string, double>>{
           {"0.29e2", 29.0}, {"0e400", 0.0}, {"-0", 0.0}, {"1E+2", 100.0}, {"12.5", 12.5}}) {
    ASSERT_EQ(Tokenise(text, t), 1) << text;
    double v = -1.0;
    ASSERT_TRUE(JsonNumber(text.data(), t[0], &v));
    EXPECT_EQ(v, expected) << text;
  }
  const std::string huge = "1e999";
  ASSERT_EQ(Tokenise(huge, t), 1);
  double v = 0.0;
  JsonNumber(huge.data(), t[0], &v);
  EXPECT_TRUE(std::isinf(v));
  EXPECT_GT(Tokenise("[[[[[[[[1]]]]]]]]", t), 0);   // 8 containers deep
  EXPECT_LT(Tokenise("[[[[[[[[[]]]]]]]]]", t), 0);  // 9
}

TEST(JsonReader, DuplicateKeysAreReported) {
  const std::string s = R"({"a":1,"a":2})";
  JsonToken t[8];
  ASSERT_GT(Tokenise(s, t, 8), 0);
  EXPECT_EQ(JsonFind(s.data(), t, 0, "a"), -2);
}

}  // namespace
}  // namespace marionette_fw
