#include <string>

#include <gtest/gtest.h>

#include <anchorlab/pipeline/request_gate.hpp>

namespace anchorlab::pipeline {
namespace {

using nlohmann::json;

json decide() {
  return json::parse(R"({"op": "decide", "client": "monitor-1", "id": 4, "frame": 12,
    "percept": "p0", "count": 3, "window_k": null, "chosen": "cup-1", "k": 0.5,
    "shown": [{"anchor": "cup-1", "score": 0.4, "similarities":
      {"class": 1, "color": 0.9, "position": 0.8, "size": 1, "time": 1}}]})");
}

struct RequestGateTest : ::testing::Test {
  std::optional<AnnotationRequest> admit(const std::string& text, double now_s = 0.0,
                                         const std::string& publisher = "/monitor") {
    return gate.admit(text, publisher, now_s, "/anchorlab/annotation/request", refusal);
  }
  RequestGate gate;
  std::string refusal;
};

TEST_F(RequestGateTest, AdmitsWhatAWindowSends) {
  const auto request = admit(decide().dump());
  ASSERT_TRUE(request) << refusal;
  EXPECT_EQ(request->op, "decide");
  EXPECT_EQ(request->chosen, "cup-1");
  ASSERT_EQ(request->shown.size(), 1u);
  EXPECT_DOUBLE_EQ(request->shown[0].similarities[1], 0.9);  // class, color, …
  EXPECT_TRUE(refusal.empty());
}

TEST_F(RequestGateTest, RefusesWrongTypesAndValuesByTheSchema) {
  struct Case {
    const char* pointer;
    json value;
    const char* where;
  };
  for (const Case& bad : {Case{"/id", -1, "id:"}, Case{"/id", "4", "id:"},
                          Case{"/frame", 1.5, "frame:"}, Case{"/op", "delete", "op:"},
                          Case{"/count", 0, "count:"}, Case{"/count", 1000000, "count:"},
                          Case{"/client", std::string(500, 'c'), "client:"},
                          Case{"/shown/0/similarities/class", 2, "shown[0].similarities.class:"},
                          Case{"/shown/0/anchor", json::array(), "shown[0].anchor:"},
                          Case{"/chosen", 7, "chosen:"}}) {
    json document = decide();
    document[json::json_pointer(bad.pointer)] = bad.value;
    EXPECT_FALSE(admit(document.dump())) << bad.pointer;
    EXPECT_NE(refusal.find(std::string("not a valid annotation request: ") + bad.where),
              std::string::npos)
        << refusal;
  }
}

TEST_F(RequestGateTest, RefusesFieldsTheProtocolDoesNotHave) {
  // Nothing a request says can name a file or a command: such fields are refused, not ignored.
  for (const char* field : {"path", "store", "model", "command", "exec"}) {
    json document = decide();
    document[field] = "/etc/passwd";
    EXPECT_FALSE(admit(document.dump()));
    EXPECT_NE(refusal.find(field), std::string::npos) << refusal;
  }
  json missing = decide();
  missing.erase("k");
  EXPECT_FALSE(admit(missing.dump()));
  EXPECT_FALSE(admit("[]"));
  EXPECT_FALSE(admit("null"));
}

TEST_F(RequestGateTest, RefusesHugeDeepAndBrokenMessagesInOneLine) {
  json huge = decide();
  huge["shown"] = json::array();
  for (int i = 0; i < 100; ++i) {
    huge["shown"].push_back(decide()["shown"][0]);
  }
  huge["percept"] = std::string(60000, 'p');
  EXPECT_FALSE(admit(huge.dump()));
  EXPECT_NE(refusal.find("more than the 65536 allowed"), std::string::npos) << refusal;
  EXPECT_FALSE(admit(std::string(5000, '[') + std::string(5000, ']')));
  EXPECT_NE(refusal.find("nested deeper than 8 levels"), std::string::npos) << refusal;
  EXPECT_FALSE(admit("{\"op\": \"\xfe\xff\"}"));
  EXPECT_NE(refusal.find("not UTF-8"), std::string::npos) << refusal;
  json hostile_name = decide();
  hostile_name["\x1b]0;owned\x07"] = 1;
  EXPECT_FALSE(admit(hostile_name.dump()));
  EXPECT_EQ(refusal.find('\x1b'), std::string::npos) << refusal;
  EXPECT_EQ(refusal.find('\n'), std::string::npos);
}

TEST_F(RequestGateTest, AFloodFromOnePublisherIsCutToItsRateAndOthersStillGetIn) {
  const std::string text = decide().dump();
  int admitted = 0;
  for (int i = 0; i < 1000; ++i) {
    admitted += admit(text, 0.001 * i, "/flooder") ? 1 : 0;  // 1000 a second for 1 s
  }
  // The burst of 40, then 20 a second.
  EXPECT_GE(admitted, 40 + 19);
  EXPECT_LE(admitted, 40 + 21);
  EXPECT_NE(refusal.find("more than 20 requests a second from /flooder"), std::string::npos);
  EXPECT_TRUE(admit(text, 1.0, "/monitor")) << refusal;
  // The flooder's bucket refills while it is quiet.
  EXPECT_TRUE(admit(text, 3.0, "/flooder")) << refusal;
  EXPECT_EQ(gate.refusedCount(), 1000u - static_cast<std::size_t>(admitted));
}

TEST_F(RequestGateTest, ManyPublisherNamesDoNotGrowWithoutBound) {
  const std::string text = decide().dump();
  for (int i = 0; i < 5000; ++i) {
    ASSERT_TRUE(admit(text, i * 0.01, "/node" + std::to_string(i))) << refusal;
  }
}

}  // namespace
}  // namespace anchorlab::pipeline
