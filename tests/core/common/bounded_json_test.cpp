#include <string>

#include <gtest/gtest.h>

#include <anchorlab/common/bounded_json.hpp>
#include <anchorlab/common/error.hpp>

namespace anchorlab {
namespace {

std::string refusalOf(const std::string& text, JsonBounds bounds = {}) {
  try {
    parseBoundedJson(text, bounds, "req");
  } catch (const InputError& e) {
    return e.what();
  }
  return {};
}

TEST(BoundedJson, ReadsADocumentWithinItsBounds) {
  const nlohmann::json document = parseBoundedJson(R"({"a": [1, {"b": "ü"}]})", {}, "req");
  EXPECT_EQ(document["a"][1]["b"], "ü");
}

TEST(BoundedJson, RefusesALongTextBeforeParsingIt) {
  JsonBounds bounds;
  bounds.max_bytes = 16;
  EXPECT_EQ(refusalOf(std::string(17, ' '), bounds), "req: 17 bytes, more than the 16 allowed");
  EXPECT_EQ(refusalOf(std::string(200000, '['), {}), "req: 200000 bytes, more than the 65536 allowed");
}

TEST(BoundedJson, RefusesNestingDeeperThanAllowed) {
  JsonBounds bounds;
  bounds.max_depth = 3;
  EXPECT_EQ(refusalOf("[[[1]]]", bounds), "");
  EXPECT_EQ(refusalOf("[[[[1]]]]", bounds), "req: nested deeper than 3 levels");
  EXPECT_EQ(refusalOf(R"({"a": {"b": {"c": {}}}})", bounds), "req: nested deeper than 3 levels");
  // Deep enough to overflow a recursive destructor, were it ever built.
  EXPECT_EQ(refusalOf(std::string(30000, '[') + std::string(30000, ']')),
            "req: nested deeper than 8 levels");
}

TEST(BoundedJson, RefusesInvalidUtf8WithoutQuotingIt) {
  for (const std::string bad : {std::string("{\"a\": \"\xff\"}"), std::string("\"\xc0\xaf\""),
                                std::string("\"\xed\xa0\x80\""), std::string("\"\xf4\x90\x80\x80\""),
                                std::string("\"\xe2\x82\"")}) {
    EXPECT_EQ(refusalOf(bad), "req: not UTF-8") << bad;
  }
  EXPECT_TRUE(isUtf8("a\xc3\xbc\xe2\x82\xac\xf0\x9f\x98\x80"));  // a ü € 😀
}

TEST(BoundedJson, SaysWhereTheSyntaxBreaksButNotWhatItRead) {
  const std::string refusal = refusalOf("{\"a\": \x1b[31mred}");
  EXPECT_EQ(refusal.rfind("req: not JSON (syntax error at byte ", 0), 0u) << refusal;
  EXPECT_EQ(refusal.find('\x1b'), std::string::npos);
  EXPECT_EQ(refusalOf("[1e999999]"), "req: not JSON (a number out of range)");
}

TEST(BoundedJson, PrintableLineMasksControlCharacters) {
  EXPECT_EQ(printableLine("a\x1b[2Jb\nc\x7f"), "a?[2Jb?c?");
  EXPECT_EQ(printableLine("\xc3\xbc\xc3\xbc", 3), "\xc3\xbc");  // not cut inside ü
}

}  // namespace
}  // namespace anchorlab
