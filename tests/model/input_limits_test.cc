// Deep and huge inputs (model/exact_json.h, model/input_error.h): values
// nested beyond kMaxJsonDepth are refused while parsing, naming the
// top-level key; a message quotes a long token by its Excerpt; Describe
// reads only what it shows. The expected texts are written out by hand.
#include <chrono>
#include <string>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "model/exact_json.h"
#include "model/input_error.h"
#include "model/rational.h"
#include "model/scenario_json.h"

namespace dpmsr {
namespace {

using internal::Describe;
using internal::ParseExactJson;
using internal::ParseJson;

std::string Nested(int depth, const std::string& inner = "1") {
  return std::string(depth, '[') + inner + std::string(depth, ']');
}

// The message `parse` throws, or "accepted".
template <typename Parse>
std::string Refusal(Parse parse) {
  try {
    parse();
  } catch (const InputError& e) {
    return e.what();
  }
  return "accepted";
}

TEST(InputLimits, ExcerptKeepsShortTokensAndCutsLongOnes) {
  EXPECT_EQ(Excerpt("12345"), "12345");
  const std::string sixty(60, 'a');
  EXPECT_EQ(Excerpt(sixty), sixty);
  EXPECT_EQ(Excerpt(sixty + "b"), sixty + "... (61 bytes)");
  // 59 bytes and a two-byte character across the cut: the character is
  // left out whole.
  EXPECT_EQ(Excerpt(std::string(59, 'a') + "\xc3\xa9" + "zz"),
            std::string(59, 'a') + "... (63 bytes)");
}

TEST(InputLimits, NestingUpToTheLimitIsReadAndBeyondItRefused) {
  // kMaxJsonDepth = 100 lists, the deepest holding 1.
  EXPECT_EQ(ParseExactJson(Nested(100), "t.json").size(), 1U);
  EXPECT_EQ(Refusal([] { ParseExactJson(Nested(101), "t.json"); }),
            "t.json: lists and objects nested deeper than 100 levels (the reader's limit)");
  EXPECT_EQ(Refusal([] { ParseExactJson(R"({"a": 1, "x0": )" + Nested(1000000) + "}", "t"); }),
            "x0: lists and objects nested deeper than 100 levels (the reader's limit)");
  EXPECT_EQ(Refusal([] { ParseJson(R"({"gap": )" + Nested(1000000) + "}", "f:3"); }),
            "f:3: lists and objects nested deeper than 100 levels (the reader's limit)");
  EXPECT_EQ(ParseJson(Nested(100), "f:3").size(), 1U);
}

TEST(InputLimits, DeepScenarioFilesAreRefusedNamingTheFile) {
  std::string objects;
  for (int k = 0; k < 1000000; ++k) objects += R"({"a":)";
  objects += "1" + std::string(1000000, '}');
  EXPECT_EQ(Refusal([&] { ParseScenario(objects, "deep.json"); }),
            "a: lists and objects nested deeper than 100 levels (the reader's limit)");
  EXPECT_EQ(Refusal([] { ParseScenario(Nested(1000000, ""), "deep.json"); }),
            "deep.json: lists and objects nested deeper than 100 levels (the reader's limit)");
}

TEST(InputLimits, DescribeShowsFortyCharactersOfAnyValue) {
  EXPECT_EQ(Describe(nlohmann::json::parse(R"({"a":[1,2],"b":"x"})")), R"({"a":[1,2],"b":"x"})");
  // 41 characters: 37 and "...".
  EXPECT_EQ(Describe(nlohmann::json::parse("[1111111111,2222222222,3333333333,444444]")),
            "[1111111111,2222222222,3333333333,444...");
  // A million entries, and a 10 MB string: read only as far as shown.
  const auto start = std::chrono::steady_clock::now();
  const nlohmann::json many(1'000'000, 7);
  std::string sevens = "[";
  for (int k = 0; k < 18; ++k) sevens += "7,";
  EXPECT_EQ(Describe(many), sevens + "...");
  EXPECT_EQ(Describe(nlohmann::json(std::string(10'000'000, 'q'))),
            "\"" + std::string(36, 'q') + "...");
  EXPECT_EQ(Describe(nlohmann::json::parse(Nested(99))), std::string(37, '[') + "...");
  // A two-byte character across the cut of a long string is left out.
  EXPECT_EQ(Describe(nlohmann::json(std::string(40, 'e') + "\xc3\xa9")),
            "\"" + std::string(36, 'e') + "...");
  EXPECT_LT(std::chrono::steady_clock::now() - start, std::chrono::seconds(10));
}

TEST(InputLimits, LongTokensAreQuotedByTheirExcerpt) {
  const std::string digits(1'000'001, '7');
  const std::string shown = std::string(60, '7') + "... (1000001 bytes)";
  EXPECT_EQ(Refusal([&] {
              try {
                ParseRational(digits);
              } catch (const std::invalid_argument& e) {
                throw InputError("x", e.what());
              }
            }),
            "x: \"" + shown + "\" is not an exact number: longer than 1000000 characters");
  const std::string key(1'000'001, 'k');
  const std::string unknown = std::string(60, 'k') + "... (1000001 bytes): unknown key";
  EXPECT_EQ(
      Refusal([&] { ParseScenario(R"({")" + key + R"(": 1})", "t"); }).substr(0, unknown.size()),
      unknown);
  EXPECT_EQ(KeyField("malicious", "a." + std::string(70, 'b')),
            "malicious.\"a." + std::string(58, 'b') + "\"... (72 bytes)");
  // A JSON number beyond the double range is a syntax error quoting it.
  const std::string refused = Refusal([&] { ParseExactJson("[" + digits + "]", "t"); });
  EXPECT_LT(refused.size(), 300U) << refused.substr(0, 300);
  // The token and its closing quote, 1000002 bytes.
  EXPECT_NE(refused.find("parsing '" + std::string(60, '7') + "... (1000002 bytes)"),
            std::string::npos)
      << refused.substr(0, 300);
}

}  // namespace
}  // namespace dpmsr
