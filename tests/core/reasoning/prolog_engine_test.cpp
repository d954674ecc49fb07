#include <filesystem>
#include <thread>

#include <gtest/gtest.h>

#include <anchorlab/common/error.hpp>
#include <anchorlab/reasoning/prolog_engine.hpp>

#include "prolog_test_support.hpp"

namespace anchorlab::reasoning {
namespace {

namespace fs = std::filesystem;

TEST(PrologEngineTest, AnswersEveryBindingOfAGoal) {
  PrologEngine& prolog = PrologEngine::instance();
  const std::vector<Bindings> rows = prolog.solutions("member(X-Y, [a-1, 'cup-2'-\"two\"])");
  ASSERT_EQ(rows.size(), 2u);
  EXPECT_EQ(rows[0], (Bindings{{"X", "a"}, {"Y", "1"}}));
  EXPECT_EQ(rows[1], (Bindings{{"X", "'cup-2'"}, {"Y", "\"two\""}}));
  EXPECT_TRUE(prolog.solutions("fail").empty());
  EXPECT_EQ(prolog.solutions("between(1, inf, N)", 3).size(), 3u);
  EXPECT_EQ(prolog.solutions("true"), (std::vector<Bindings>{Bindings{}}));
}

TEST(PrologEngineTest, ConsultsAFileAndQueriesIt) {
  const std::string path = test::writeTempFile("model.pl",
                                               "under(block, 'cup-b').\nunder(ball, 'cup-a').\n"
                                               "hidden(X) :- under(X, _).\n");
  PrologEngine& prolog = PrologEngine::instance();
  prolog.consult(path);
  const std::vector<Bindings> rows = prolog.solutions("hidden(X), under(X, C)");
  ASSERT_EQ(rows.size(), 2u);
  EXPECT_EQ(rows[0], (Bindings{{"X", "block"}, {"C", "'cup-b'"}}));
  fs::remove(path);
}

TEST(PrologEngineTest, ASyntaxErrorNamesTheFileAndLine) {
  const std::string path = test::writeTempFile("broken.pl", "ok(1).\nbad(X :- .\nok(2).\n");
  try {
    PrologEngine::instance().consult(path);
    FAIL() << "a broken file loaded";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find(path + ":2:"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("Syntax error"), std::string::npos) << e.what();
  }
  fs::remove(path);
}

TEST(PrologEngineTest, AMissingFileIsNamed) {
  try {
    PrologEngine::instance().consult("/no/such/model.pl");
    FAIL() << "a missing file loaded";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("/no/such/model.pl"), std::string::npos) << e.what();
  }
}

TEST(PrologEngineTest, BadGoalsAndExceptionsAreMessagesNotCrashes) {
  PrologEngine& prolog = PrologEngine::instance();
  EXPECT_THROW(prolog.solutions("foo("), std::runtime_error);
  try {
    prolog.solutions("X is 1 / 0");
    FAIL() << "a division by zero answered";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("zero_divisor"), std::string::npos) << e.what();
  }
  try {
    prolog.solutions("no_such_predicate(1)");
    FAIL() << "an unknown predicate answered";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("no_such_predicate/1"), std::string::npos) << e.what();
  }
  EXPECT_EQ(prolog.solutions("X = 1").size(), 1u);  // still usable afterwards
}

TEST(PrologEngineTest, AnotherThreadGetsItsOwnEngine) {
  std::size_t answers = 0;
  std::thread worker(
      [&] { answers = PrologEngine::instance().solutions("member(_, [a, b, c])").size(); });
  worker.join();
  EXPECT_EQ(answers, 3u);
}

}  // namespace
}  // namespace anchorlab::reasoning
