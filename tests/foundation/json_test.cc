// at::json::dump: nlohmann's layout, doubles with the document's precision.
#include "json/json.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

namespace at {
namespace {

TEST(Json, LayoutIsTwoSpaceIndentedInInsertionOrder) {
  json::Value j;
  j["b"] = 1;
  j["a"] = {1, 2};
  j["e"] = json::Value::object();
  j["l"] = json::Value::array();
  EXPECT_EQ(json::dump(j, 7),
            "{\n  \"b\": 1,\n  \"a\": [\n    1,\n    2\n  ],\n  \"e\": {},\n"
            "  \"l\": []\n}\n");
}

TEST(Json, DoublesPrintLikePrintfG) {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const double inf = std::numeric_limits<double>::infinity();
  const struct {
    double v;
    int digits;
    const char* text;
  } cases[] = {
      {12.4321, 4, "12.43"},
      {100.0, 7, "100"},
      {-0.0, 7, "0"},
      {0.0, 9, "0"},
      {1.5e8, 7, "1.5e+08"},
      {12345678.0, 7, "1.234568e+07"},
      {1.73566e-05, 7, "1.73566e-05"},
      {0.0001, 7, "0.0001"},
      {-3.25, 7, "-3.25"},
      // nlohmann alone prints the nearest double to this as 0.0014814883500000001.
      {0.00148148835, 9, "0.00148148835"},
      {nan, 7, "null"},
      {inf, 7, "null"},
      {1e300, 7, "1e+300"},
  };
  for (const auto& c : cases) {
    json::Value j = {{"x", c.v}};
    EXPECT_EQ(json::dump(j, c.digits), std::string("{\n  \"x\": ") + c.text + "\n}\n") << c.v;
  }
}

TEST(Json, IntegersAndStringsAreLeftAlone) {
  json::Value j = {int64_t(123456789012), -7, "v1.5e3", "q\"2.5\"\\", "tab\there"};
  EXPECT_EQ(
      json::dump(j, 3),
      "[\n  123456789012,\n  -7,\n  \"v1.5e3\",\n  \"q\\\"2.5\\\"\\\\\",\n  \"tab\\there\"\n]\n");
}

TEST(Json, InvalidUtf8BecomesReplacementCharacter) {
  EXPECT_EQ(json::dump(json::Value("a\xff"), 7), "\"a\xef\xbf\xbd\"\n");
}

}  // namespace
}  // namespace at
