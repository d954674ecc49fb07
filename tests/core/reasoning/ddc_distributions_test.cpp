#include <cmath>
#include <string>

#include <gtest/gtest.h>

#include <anchorlab/reasoning/prolog_engine.hpp>

#include "prolog_test_support.hpp"

namespace anchorlab::reasoning {
namespace {

double density(const std::string& distribution, const std::string& value) {
  return test::numberOf("ddc_distributions:ddc_density(" + distribution + ", " + value + ", P)",
                        "P");
}

// Mean and variance of component `index` of 20000 draws, seeded.
std::pair<double, double> moments(const std::string& distribution, const std::string& pick) {
  const std::string goal =
      "ddc_distributions:ddc_seed(7), findall(X, (between(1, 20000, _), "
      "ddc_distributions:ddc_sample(" +
      distribution + ", V), " + pick +
      "), Xs), sum_list(Xs, S), length(Xs, N), M is S / N, "
      "foldl([X, A0, A]>>(A is A0 + (X - M)**2), Xs, 0.0, Q), Var is Q / (N - 1)";
  return {test::numberOf(goal, "M"), test::numberOf(goal, "Var")};
}

TEST(DdcDistributionsTest, DensitiesMatchTheirFormulas) {
  EXPECT_NEAR(density("gaussian(0, 1)", "0"), 1.0 / std::sqrt(2 * M_PI), 1e-12);
  EXPECT_NEAR(density("gaussian(1, 4)", "3"), std::exp(-0.5) / std::sqrt(8 * M_PI), 1e-12);
  EXPECT_NEAR(density("gaussian([0, 0], [1, 0, 0, 1])", "[0, 0]"), 1 / (2 * M_PI), 1e-12);
  // A correlated 2-D gaussian: det = 2·1 − 0.5² = 1.75, Σ⁻¹ = [1, −0.5; −0.5, 2] / 1.75.
  const double quad = (1 * 1 - 2 * 0.5 * 1 * 1 + 2 * 1 * 1) / 1.75;
  EXPECT_NEAR(density("gaussian([0, 0], [2, 0.5, 0.5, 1])", "[1, 1]"),
              std::exp(-quad / 2) / (2 * M_PI * std::sqrt(1.75)), 1e-12);
  EXPECT_NEAR(density("beta(2, 3)", "0.5"), 12 * 0.5 * 0.25, 1e-12);
  EXPECT_EQ(density("beta(2, 3)", "1.5"), 0.0);
  EXPECT_NEAR(density("finite([0.2:red, 0.6:blue, 0.2:red])", "red"), 0.4, 1e-12);
  EXPECT_NEAR(density("finite([1:a, 3:b])", "b"), 0.75, 1e-12);  // normalised
  EXPECT_NEAR(density("uniform([a, b, c, d])", "c"), 0.25, 1e-12);
  EXPECT_EQ(density("val(cup)", "cup"), 1.0);
  EXPECT_EQ(density("val(cup)", "ball"), 0.0);
  EXPECT_NEAR(density("indepGaussians([([0, 0], [1, 0, 0, 1]), (5, 0.1)])", "[0, 0, 5]"),
              1 / (2 * M_PI) / std::sqrt(2 * M_PI * 0.1), 1e-12);
}

TEST(DdcDistributionsTest, SamplesHaveTheRightMoments) {
  const auto [m, v] = moments("gaussian(2, 0.25)", "X = V");
  EXPECT_NEAR(m, 2.0, 0.02);
  EXPECT_NEAR(v, 0.25, 0.01);
  const auto [m1, v1] = moments("gaussian([1, 2], [1, 0.5, 0.5, 2])", "V = [_, X]");
  EXPECT_NEAR(m1, 2.0, 0.04);
  EXPECT_NEAR(v1, 2.0, 0.08);
  // Beta(2, 3): mean 0.4, variance 2·3 / (25 · 6) = 0.04.
  const auto [mb, vb] = moments("beta(2, 3)", "X = V");
  EXPECT_NEAR(mb, 0.4, 0.01);
  EXPECT_NEAR(vb, 0.04, 0.003);
  const auto [ms, vs] = moments("beta(0.5, 0.5)", "X = V");
  EXPECT_NEAR(ms, 0.5, 0.01);
  EXPECT_NEAR(vs, 0.125, 0.005);
  // finite: the share of blue.
  const auto [mf, vf] = moments("finite([0.3:red, 0.7:blue])", "(V == blue -> X = 1 ; X = 0)");
  EXPECT_NEAR(mf, 0.7, 0.01);
  (void)vf;
}

TEST(DdcDistributionsTest, ASeedRepeatsTheDraws) {
  const std::string goal =
      "ddc_distributions:ddc_seed(42), findall(V, (between(1, 5, _), "
      "ddc_distributions:ddc_sample(gaussian([0, 0], [1, 0, 0, 1]), V)), L)";
  EXPECT_EQ(PrologEngine::instance().solutions(goal), PrologEngine::instance().solutions(goal));
}

TEST(DdcDistributionsTest, MalformedDistributionsAreErrors) {
  PrologEngine& prolog = PrologEngine::instance();
  EXPECT_THROW(prolog.solutions("ddc_distributions:ddc_sample(gaussian([0, 0], [1, 0]), _)"),
               std::runtime_error);
  EXPECT_THROW(prolog.solutions("ddc_distributions:ddc_sample(gaussian([0, 0], [1, 2, 2, 1]), _)"),
               std::runtime_error);  // not positive definite
  EXPECT_THROW(prolog.solutions("ddc_distributions:ddc_sample(finite([a, b]), _)"),
               std::runtime_error);
  EXPECT_THROW(prolog.solutions("ddc_distributions:ddc_sample(beta(0, 1), _)"), std::runtime_error);
  EXPECT_THROW(prolog.solutions("ddc_distributions:ddc_sample(poisson(3), _)"), std::runtime_error);
}

}  // namespace
}  // namespace anchorlab::reasoning
