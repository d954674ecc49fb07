#include <algorithm>
#include <filesystem>

#include <gtest/gtest.h>

#include <anchorlab/common/error.hpp>
#include <anchorlab/reasoning/builtin_models.hpp>
#include <anchorlab/reasoning/ddc_filter.hpp>
#include <anchorlab/reasoning/prolog_engine.hpp>

#include "prolog_test_support.hpp"

namespace anchorlab::reasoning {
namespace {

namespace fs = std::filesystem;

// Weighted mean and variance of x over the particles.
std::pair<double, double> beliefOfX(const std::string& model) {
  const std::string goal =
      "ddc_filter:ddc_query(" + model +
      ", x ~= _, A), foldl([(_ ~= X)-W, S0, S]>>(S is S0 + X * W), A, 0.0, M), "
      "foldl([(_ ~= X)-W, S0, S]>>(S is S0 + (X - M)**2 * W), A, 0.0, V)";
  return {std::stod(test::bindingOf(goal, "M")), std::stod(test::bindingOf(goal, "V"))};
}

// A random walk observed with noise: the particle filter's belief must match the Kalman
// filter's, which is exact for this model.
TEST(DdcFilterTest, ARandomWalkMatchesTheKalmanFilter) {
  const std::string path = test::writeTempFile("walk.pl", R"(x:t+1 ~ gaussian(X, 0.1) <- x:t ~= X.
x:t+1 ~ gaussian(0, 1) <- \+ x:t ~= _.
observation(x):t+1 ~ gaussian(X, 0.5) <- x:t+1 ~= X.
)");
  PrologEngine& prolog = PrologEngine::instance();
  EXPECT_EQ(test::bindingOf("ddc_model:ddc_load_model('" + path + "', walk, P)", "P"), "[]");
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
  // The gaussian is kept unsampled (Kalman-updated), so the 5000 particles stay one.
  EXPECT_EQ(test::bindingOf("ddc_filter:ddc_groups(walk, G)", "G"), "1");
  fs::remove(path);
}

// A kept gaussian that a body reads as a value is sampled from its belief, once per particle:
// the fact and the composed gaussian after it agree with the sample.
TEST(DdcFilterClassTest, AKeptGaussianReadAsAValueIsSampledFromItsBelief) {
  const std::string path =
      test::writeTempFile("sampled.pl", R"(x:t+1 ~ gaussian(0, 1) <- \+ x:t ~= _.
x:t+1 ~ gaussian(X, 0.5) <- x:t ~= X.
positive:t+1 ~ val(B) <- x:t ~= V, ( V > 1 -> B = yes ; B = no ).
)");
  DdcFilter filter(path, {4000, 7, 0.5});
  filter.step({});
  EXPECT_EQ(filter.distinctParticles(), 1u);  // nothing read x as a value yet
  filter.step({});
  // P(x_1 > 1) for x_1 ~ N(0, 1): 0.1587. Reading it split the particles.
  double yes = 0.0;
  for (const QueryAnswer& answer : filter.query("positive ~= yes")) {
    yes += answer.probability;
  }
  EXPECT_NEAR(yes, 0.1587, 0.02);
  EXPECT_GT(filter.distinctParticles(), 3000u);
  // x_2 ~ N(x_1, 0.5) around each particle's sample: overall N(0, 1.5), and x_2 > x_1 - 1
  // nearly always where x_1 > 1.
  double mean = 0.0, square = 0.0;
  for (const QueryAnswer& answer : filter.query("x ~= X")) {
    const double x = std::stod(answer.instance.substr(answer.instance.find("=") + 1));
    mean += answer.probability * x;
    square += answer.probability * x * x;
  }
  EXPECT_NEAR(mean, 0.0, 0.06);
  EXPECT_NEAR(square - mean * mean, 1.5, 0.1);
  fs::remove(path);
}

// Past max_distinct distinct particles, the filter resamples to that many draws: a step then
// costs at most that many calls of the model, and the belief keeps its shape — the mean and
// spread of a sampled gaussian, a discrete choice's probabilities to within 1 / max_distinct.
TEST(DdcFilterClassTest, AtMostMaxDistinctParticlesAreKeptAndTheBeliefKeepsItsShape) {
  const std::string path =
      test::writeTempFile("bounded.pl", R"(x:t+1 ~ gaussian(0, 1) <- \+ x:t ~= _.
x:t+1 ~ gaussian(X, 0.5) <- x:t ~= X.
positive:t+1 ~ val(B) <- x:t ~= V, ( V > 1 -> B = yes ; B = no ).
pick:t+1 ~ finite([0.7:left, 0.2:middle, 0.1:right]) <- \+ pick:t ~= _.
pick:t+1 ~ val(P) <- pick:t ~= P.
)");
  DdcFilter::Params params{4000, 7, 0.5};
  params.max_distinct = 50;
  DdcFilter filter(path, params);
  double mean = 0.0, square = 0.0;
  for (int step = 0; step < 6; ++step) {
    filter.step({});
    EXPECT_LE(filter.distinctParticles(), 50u) << "step " << step;
  }
  EXPECT_EQ(filter.particleCount(), 4000u);
  for (const QueryAnswer& answer : filter.query("pick ~= P")) {
    const double expected = answer.instance.find("left") != std::string::npos     ? 0.7
                            : answer.instance.find("middle") != std::string::npos ? 0.2
                                                                                  : 0.1;
    EXPECT_NEAR(answer.probability, expected, 1.0 / 50 + 0.03) << answer.instance;
  }
  // x after six steps: N(0, 1 + 5 * 0.5) = N(0, 3.5), whatever was kept of its samples.
  for (const QueryAnswer& answer : filter.query("x ~= X")) {
    const double x = std::stod(answer.instance.substr(answer.instance.find("=") + 1));
    mean += answer.probability * x;
    square += answer.probability * x * x;
  }
  EXPECT_NEAR(mean, 0.0, 0.6);
  EXPECT_NEAR(square - mean * mean, 3.5, 1.2);
  // Without the bound the same steps split the particles into thousands.
  DdcFilter unbounded(path, {4000, 7, 0.5});
  for (int step = 0; step < 3; ++step) {
    unbounded.step({});
  }
  EXPECT_GT(unbounded.distinctParticles(), 3000u);
  fs::remove(path);
}

// Blocks of particles stepped on several threads give the very same beliefs as one thread, and
// equal particles are joined into one whatever stepped them.
TEST(DdcFilterClassTest, TheThreadCountDoesNotChangeTheBeliefs) {
  const std::string path = test::writeTempFile("threads.pl", R"(coin(a).
coin(b).
coin(c).
side(C):t+1 ~ finite([0.5:heads, 0.5:tails]) <- coin(C), \+ side(C):t ~= _.
side(C):t+1 ~ finite([0.9:S, 0.1:flipped]) <- side(C):t ~= S, S \== flipped.
side(C):t+1 ~ val(flipped) <- side(C):t ~= flipped.
drift:t+1 ~ gaussian(0, 1) <- \+ drift:t ~= _.
drift:t+1 ~ gaussian(D1, 0.01) <- drift:t ~= D, D1 is D * 0.9.
observation(seen(C)):t+1 ~ finite([0.8:S, 0.2:other]) <- side(C):t+1 ~= S.
)");
  const auto run = [&](std::size_t threads) {
    DdcFilter filter(path, {600, 11, 0.5, threads});
    std::vector<std::string> beliefs;
    for (int step = 0; step < 4; ++step) {
      filter.step({"observation(seen(a)) ~= heads", "observation(seen(b)) ~= tails"});
      for (const std::string goal : {"side(C) ~= S", "drift ~= D"}) {
        for (const QueryAnswer& answer : filter.query(goal)) {
          beliefs.push_back(answer.instance + " " + std::to_string(answer.probability));
        }
      }
      beliefs.push_back("distinct " + std::to_string(filter.distinctParticles()));
    }
    return beliefs;
  };
  const std::vector<std::string> one = run(1);
  EXPECT_EQ(run(2), one);
  EXPECT_EQ(run(3), one);
  EXPECT_GT(one.size(), 100u);
  fs::remove(path);
}

// A relation the shipped models never use, with its own transition: the engine is not a
// pattern match of the shipped rules.
TEST(DdcFilterTest, ARelationOfItsOwnIsTrackedWithItsProbability) {
  const std::string path = test::writeTempFile("stack.pl", R"(box(a).
box(b).
on_top_of(X, Y):t+1 ~ finite([0.9:true, 0.1:false]) <- on_top_of(X, Y):t ~= true.
on_top_of(a, b):t+1 ~ finite([0.5:true, 0.5:false]) <- \+ on_top_of(a, b):t ~= _.
observation(seen_on(X, Y)):t+1 ~ finite([0.8:yes, 0.2:no]) <- on_top_of(X, Y):t+1 ~= true.
observation(seen_on(X, Y)):t+1 ~ finite([0.3:yes, 0.7:no]) <- on_top_of(X, Y):t+1 ~= false.
)");
  PrologEngine& prolog = PrologEngine::instance();
  EXPECT_EQ(test::bindingOf("ddc_model:ddc_load_model('" + path + "', stack, P)", "P"), "[]");
  prolog.solutions("ddc_filter:ddc_init(stack, 4000, 3)");
  prolog.solutions("ddc_filter:ddc_step(stack, [observation(seen_on(a, b)) ~= yes], [])");
  // P(on | yes) = 0.5·0.8 / (0.5·0.8 + 0.5·0.3) = 0.727.
  const std::string answer = test::bindingOf(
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
  const std::string path = test::writeTempFile("class.pl", R"(container(cup_a).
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
      test::writeTempFile("ite.pl", R"(coin:t+1 ~ finite([0.3:heads, 0.7:tails]) <- true.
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

// Bodies are compiled into Prolog clauses per model: a goal is a static_det helper only if one
// of the helper's heads unifies with it when it runs (else it is plain Prolog, here the fact
// kind(b)), a cut in a plain goal stays local to it, and disjunctions, negations and
// findall_forward/3 read random variables as before.
TEST(DdcFilterClassTest, CompiledBodiesKeepTheInterpretersMeaning) {
  const std::string path = test::writeTempFile("compiled.pl", R"(item(a).
item(b).
item(c).
kind(a) := true.
kind(b).
first_item(I) :- item(I), !.
flag(I):t+1 <- item(I), kind(I).
first(I):t+1 <- first_item(J), I = J.
mark(I):t+1 <- item(I), ( flag(I):t+1 ; I == c ), \+ first(I):t+1.
count:t+1 ~ val(N) <- findall_forward(I, mark(I):t+1, Is), length(Is, N).
)");
  DdcFilter filter(path, {10, 1, 0.5});
  filter.step({});
  const auto instances = [&](const std::string& goal) {
    std::vector<std::string> out;
    for (const QueryAnswer& answer : filter.query(goal)) {
      EXPECT_NEAR(answer.probability, 1.0, 1e-9) << answer.instance;
      out.push_back(answer.instance);
    }
    std::sort(out.begin(), out.end());
    return out;
  };
  EXPECT_EQ(instances("flag(I)"), (std::vector<std::string>{"flag(a)", "flag(b)"}));
  EXPECT_EQ(instances("first(I)"), (std::vector<std::string>{"first(a)"}));
  EXPECT_EQ(instances("mark(I)"), (std::vector<std::string>{"mark(b)", "mark(c)"}));
  EXPECT_EQ(instances("count ~= N"), (std::vector<std::string>{"count~=2"}));
  fs::remove(path);
}

// assoc_range/3 (partly bound reads of a state) gives gen_assoc/3's answers in its order, for
// patterns bound in any argument and keys of every type.
TEST(DdcFilterTest, AssocRangeMatchesGenAssoc) {
  const std::string goal =
      "Keys = [a, b, 1, 2.0, 3, \"s\", f(1), f(2), f(a), g(1), f(1, 2), f(a, b), f(b, a), "
      "h(f(1), x), h(f(2), y), h(g(1), y), h(f(1), z), observation(pos(c)), "
      "observation(pos(d)), observation(attributes(c)), observation(unseen(c)), "
      "pos(c), pos(d), hidden(c)], "
      "findall(K-v(K), member(K, Keys), Pairs), list_to_assoc(Pairs, A), "
      "Patterns = [_, f(_), f(_, _), f(a, _), f(_, a), h(f(_), _), h(_, y), h(f(1), _), "
      "h(f(X), X), observation(pos(_)), observation(_), pos(_), q(_), g(_), f(1, _)], "
      "findall(P, ( member(P, Patterns), findall(P-V, gen_assoc(P, A, V), L1), "
      "findall(P-V, ddc_particle:assoc_range(P, A, V), L2), L1 \\== L2 ), Bad), "
      "length(Bad, N)";
  EXPECT_EQ(test::bindingOf(goal, "N"), "0");
}

TEST(DdcFilterClassTest, AModelThatDoesNotLoadIsAnInputErrorWithItsLine) {
  const std::string path = test::writeTempFile("broken.pl", "a ~ val(1).\nb ~ poisson(2).\n");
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
  const std::string path =
      test::writeTempFile("raises.pl", "x:t+1 ~ gaussian(M, 1) <- M is 1 / 0.\n");
  DdcFilter filter(path, {100, 1, 0.5});
  EXPECT_THROW(filter.step({}), std::runtime_error);
  fs::remove(path);
}

// Found by the fuzzer: every model load left five to seven of SWI-Prolog's temporary strings
// stacked (a call from C is not a foreign predicate, whose return releases them), and after
// some 190 000 loads SWI-Prolog aborted the process with "Too many stacked strings". Loads
// that succeed, loads refused, a model raising while sampled, and a query that raises now
// leave the stack where they found it.
TEST(DdcFilterClassTest, LoadsAndQueriesLeaveNoStackedStringsOfProlog) {
  PrologEngine& prolog = PrologEngine::instance();
  const std::string refused = std::string(ANCHORLAB_SOURCE_DIR) +
                              "/tests/fuzz/corpus/ddc_model/errors.pl";  // many problems
  const std::string raising =
      test::writeTempFile("raising.pl", "x:t+1 ~ gaussian(M, 1) <- M is 1 / 0.\n");
  const std::string bad_text = test::writeTempFile("bad-text.pl", std::string("po\0l(0)ru\xff.", 11));
  const auto load = [](const std::string& path) {
    try {
      DdcFilter filter(path, {8, 1, 0.5});
      filter.step({});
    } catch (const std::exception&) {
      // refused or raised: what this test checks is what the attempt left behind
    }
  };
  const std::uintptr_t mark = prolog.stackedStringsMark();
  for (int round = 0; round < 3; ++round) {
    for (const std::string& path :
         {std::string(kDefaultModelName), refused, raising, bad_text}) {
      load(path);
      EXPECT_EQ(prolog.stackedStringsMark(), mark) << "after loading " << path;
    }
    EXPECT_THROW(prolog.solutions("atom_length(X, _)"), std::runtime_error);
    EXPECT_EQ(prolog.stackedStringsMark(), mark) << "after a query that raised";
  }
  fs::remove(raising);
  fs::remove(bad_text);
}

}  // namespace
}  // namespace anchorlab::reasoning
