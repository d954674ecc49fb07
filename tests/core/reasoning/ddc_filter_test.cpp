#include <filesystem>
#include <fstream>

#include <gtest/gtest.h>
#include <unistd.h>

#include <anchorlab/common/error.hpp>
#include <anchorlab/reasoning/ddc_filter.hpp>
#include <anchorlab/reasoning/prolog_engine.hpp>

namespace anchorlab::reasoning {
namespace {

namespace fs = std::filesystem;

std::string writeModel(const std::string& name, const std::string& text) {
  const fs::path path =
      fs::temp_directory_path() / ("anchorlab_filter_" + std::to_string(::getpid()) + "_" + name);
  std::ofstream(path) << text;
  return path.string();
}

std::string valueOf(const std::string& goal, const std::string& variable) {
  const std::vector<Bindings> rows = PrologEngine::instance().solutions(goal);
  EXPECT_EQ(rows.size(), 1u) << goal;
  for (const auto& [name, value] : rows.at(0)) {
    if (name == variable) {
      return value;
    }
  }
  ADD_FAILURE() << variable << " not bound by " << goal;
  return "";
}

// Weighted mean and variance of x over the particles.
std::pair<double, double> beliefOfX(const std::string& model) {
  const std::string goal =
      "ddc_filter:ddc_query(" + model +
      ", x ~= _, A), foldl([(_ ~= X)-W, S0, S]>>(S is S0 + X * W), A, 0.0, M), "
      "foldl([(_ ~= X)-W, S0, S]>>(S is S0 + (X - M)**2 * W), A, 0.0, V)";
  return {std::stod(valueOf(goal, "M")), std::stod(valueOf(goal, "V"))};
}

// A random walk observed with noise: the particle filter's belief must match the Kalman
// filter's, which is exact for this model.
TEST(DdcFilterTest, ARandomWalkMatchesTheKalmanFilter) {
  const std::string path = writeModel("walk.pl", R"(x:t+1 ~ gaussian(X, 0.1) <- x:t ~= X.
x:t+1 ~ gaussian(0, 1) <- \+ x:t ~= _.
observation(x):t+1 ~ gaussian(X, 0.5) <- x:t+1 ~= X.
)");
  PrologEngine& prolog = PrologEngine::instance();
  EXPECT_EQ(valueOf("ddc_model:ddc_load_model('" + path + "', walk, P)", "P"), "[]");
  prolog.solutions("ddc_filter:ddc_init(walk, 5000, 1)");
  prolog.solutions("ddc_filter:ddc_step(walk, [observation(x) ~= 1.0], [])");
  // Prior N(0, 1), observation 1.0 with variance 0.5: posterior N(2/3, 1/3).
  auto [mean, variance] = beliefOfX("walk");
  EXPECT_NEAR(mean, 2.0 / 3.0, 0.03);
  EXPECT_NEAR(variance, 1.0 / 3.0, 0.02);
  prolog.solutions("ddc_filter:ddc_step(walk, [observation(x) ~= 1.2], [])");
  // Predicted variance 1/3 + 0.1, gain 0.4333 / 0.9333.
  const double predicted = 1.0 / 3.0 + 0.1;
  const double gain = predicted / (predicted + 0.5);
  std::tie(mean, variance) = beliefOfX("walk");
  EXPECT_NEAR(mean, 2.0 / 3.0 + gain * (1.2 - 2.0 / 3.0), 0.03);
  EXPECT_NEAR(variance, (1 - gain) * predicted, 0.02);
  // Without evidence the belief only spreads.
  prolog.solutions("ddc_filter:ddc_step(walk, [], [])");
  const auto [mean3, variance3] = beliefOfX("walk");
  EXPECT_NEAR(mean3, mean, 0.03);
  EXPECT_NEAR(variance3, variance + 0.1, 0.03);
  fs::remove(path);
}

// A relation the shipped models never use, with its own transition: the engine is not a
// pattern match of the shipped rules.
TEST(DdcFilterTest, ARelationOfItsOwnIsTrackedWithItsProbability) {
  const std::string path = writeModel("stack.pl", R"(box(a).
box(b).
on_top_of(X, Y):t+1 ~ finite([0.9:true, 0.1:false]) <- on_top_of(X, Y):t ~= true.
on_top_of(a, b):t+1 ~ finite([0.5:true, 0.5:false]) <- \+ on_top_of(a, b):t ~= _.
observation(seen_on(X, Y)):t+1 ~ finite([0.8:yes, 0.2:no]) <- on_top_of(X, Y):t+1 ~= true.
observation(seen_on(X, Y)):t+1 ~ finite([0.3:yes, 0.7:no]) <- on_top_of(X, Y):t+1 ~= false.
)");
  PrologEngine& prolog = PrologEngine::instance();
  EXPECT_EQ(valueOf("ddc_model:ddc_load_model('" + path + "', stack, P)", "P"), "[]");
  prolog.solutions("ddc_filter:ddc_init(stack, 4000, 3)");
  prolog.solutions("ddc_filter:ddc_step(stack, [observation(seen_on(a, b)) ~= yes], [])");
  // P(on | yes) = 0.5·0.8 / (0.5·0.8 + 0.5·0.3) = 0.727.
  const std::string answer = valueOf(
      "ddc_filter:ddc_query(stack, on_top_of(a, b) ~= true, A), "
      "(A = [_-P] -> true ; P = 0)",
      "P");
  EXPECT_NEAR(std::stod(answer), 0.8 / 1.1, 0.03);
  fs::remove(path);
}

}  // namespace
}  // namespace anchorlab::reasoning

namespace anchorlab::reasoning {
namespace {

TEST(DdcFilterClassTest, StepsAndQueriesThroughTheCppInterface) {
  const std::string path = writeModel("class.pl", R"(container(cup_a).
container(cup_b).
under(block, C):t+1 ~ val(true) <- under(block, C):t ~= true.
hider:t+1 ~ uniform([cup_a, cup_b]) <- \+ hider:t ~= _.
hider:t+1 ~ val(C) <- hider:t ~= C.
under(block, C):t+1 ~ val(true) <- hider:t+1 ~= C.
observation(lifted(C)):t+1 ~ finite([0.95:empty, 0.05:block]) <- container(C), \+ hider:t+1 ~= C.
observation(lifted(C)):t+1 ~ finite([0.05:empty, 0.95:block]) <- hider:t+1 ~= C.
)");
  DdcFilter filter(path, {2000, 5, 0.5});
  filter.step({});
  std::vector<QueryAnswer> answers = filter.query("under(block, C)");
  ASSERT_EQ(answers.size(), 2u);
  EXPECT_NEAR(answers[0].probability + answers[1].probability, 1.0, 1e-9);
  EXPECT_NEAR(answers[0].probability, 0.5, 0.05);
  // Lifting cup_a and finding it empty moves the belief to cup_b: 0.95 / (0.95 + 0.05).
  filter.step({"observation(lifted(cup_a)) ~= empty"});
  answers = filter.query("under(block, C)");
  ASSERT_FALSE(answers.empty());
  EXPECT_EQ(answers[0].instance, "under(block,cup_b)");
  EXPECT_NEAR(answers[0].probability, 0.95, 0.02);
  EXPECT_EQ(filter.steps(), 2u);
  EXPECT_GT(filter.effectiveSampleSize(), 0.0);
  EXPECT_LE(filter.effectiveSampleSize(), 2000.0 + 1e-6);
  fs::remove(path);
}

// If-then-else in a body: its condition reads random variables (here one at t+1), and only the
// branch it picks runs.
TEST(DdcFilterClassTest, IfThenElseConditionsReadRandomVariables) {
  const std::string path =
      writeModel("ite.pl", R"(coin:t+1 ~ finite([0.3:heads, 0.7:tails]) <- true.
bet:t+1 ~ val(W) <- ( coin:t+1 ~= heads -> W = won ; W = lost ).
half:t+1 <- ( coin:t+1 ~= heads -> true ).
)");
  DdcFilter filter(path, {4000, 3, 0.5});
  filter.step({});
  double won = 0.0, lost = 0.0;
  for (const QueryAnswer& answer : filter.query("bet ~= W")) {
    (answer.instance == "bet~=won" ? won : lost) += answer.probability;
  }
  EXPECT_NEAR(won, 0.3, 0.03);
  EXPECT_NEAR(won + lost, 1.0, 1e-9);
  const std::vector<QueryAnswer> half = filter.query("half");
  ASSERT_EQ(half.size(), 1u);
  EXPECT_NEAR(half[0].probability, won, 1e-9);
  fs::remove(path);
}

TEST(DdcFilterClassTest, AModelThatDoesNotLoadIsAnInputErrorWithItsLine) {
  const std::string path = writeModel("broken.pl", "a ~ val(1).\nb ~ poisson(2).\n");
  try {
    DdcFilter filter(path, {});
    FAIL() << "a broken model loaded";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find(path + ":2: unknown distribution poisson/1"),
              std::string::npos)
        << e.what();
  }
  EXPECT_THROW(DdcFilter("/no/such/model.pl", {}), InputError);
  fs::remove(path);
}

TEST(DdcFilterClassTest, AnErrorInsideTheModelAtRunTimeIsAMessage) {
  const std::string path = writeModel("raises.pl", "x:t+1 ~ gaussian(M, 1) <- M is 1 / 0.\n");
  DdcFilter filter(path, {100, 1, 0.5});
  EXPECT_THROW(filter.step({}), std::runtime_error);
  fs::remove(path);
}

}  // namespace
}  // namespace anchorlab::reasoning
