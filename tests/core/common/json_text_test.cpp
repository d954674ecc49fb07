#include <gtest/gtest.h>

#include <anchorlab/common/json_text.hpp>

namespace anchorlab {
namespace {

using nlohmann::ordered_json;

TEST(CompactJsonText, ShortListsAndFlatObjectsOnOneLineTheRestOneMemberPerLine) {
  const ordered_json value = {{"name", "t"},
                              {"camera", {{"preset", "qhd"}, {"position", {0.0, -0.9, 0.6}}}},
                              {"objects", {{{"id", "a"}, {"size", {0.09, 0.1}}}, {{"id", "b"}}}},
                              {"empty", ordered_json::array()},
                              {"nested", {{1, 2}, {3}}}};
  EXPECT_EQ(compactJsonText(value),
            "{\n"
            "  \"name\": \"t\",\n"
            "  \"camera\": {\"preset\": \"qhd\", \"position\": [0.0, -0.9, 0.6]},\n"
            "  \"objects\": [\n"
            "    {\"id\": \"a\", \"size\": [0.09, 0.1]},\n"
            "    {\"id\": \"b\"}\n"
            "  ],\n"
            "  \"empty\": [],\n"
            "  \"nested\": [\n"
            "    [1, 2],\n"
            "    [3]\n"
            "  ]\n"
            "}");
  EXPECT_EQ(ordered_json::parse(compactJsonText(value)), value);
}

TEST(CompactJsonText, LinesLongerThanTheWidthAreSplitButStringsNever) {
  const ordered_json value = {{"list", {1, 2, 3}}, {"text", std::string(150, 'x')}};
  EXPECT_EQ(compactJsonText(value, 8),
            "{\n  \"list\": [\n    1,\n    2,\n    3\n  ],\n  \"text\": \"" +
                std::string(150, 'x') + "\"\n}");
  EXPECT_EQ(compactJsonText(ordered_json{{"list", {1, 2, 3}}}, 40), "{\"list\": [1, 2, 3]}");
  EXPECT_EQ(ordered_json::parse(compactJsonText(value, 8)), value);
}

}  // namespace
}  // namespace anchorlab
