// The foreign predicates of reasoning/ddc_foreign.cpp, called through the embedded Prolog.
#include <cmath>
#include <string>

#include <gtest/gtest.h>

#include <anchorlab/reasoning/prolog_engine.hpp>

#include "prolog_test_support.hpp"

namespace anchorlab::reasoning {
namespace {

bool succeeds(const std::string& goal) {
  return !PrologEngine::instance().solutions(goal).empty();
}

// A correlated 3-D covariance, its determinant and inverse worked out by hand.
const char* const kCov = "[4, 2, 0.6, 2, 2, 0.5, 0.6, 0.5, 1]";

TEST(DdcForeignTest, TheDensityIsTheClosedForm) {
  // det = 4(2·1 − 0.25) − 2(2·1 − 0.3) + 0.6(1 − 1.2) = 7 − 3.4 − 0.12 = 3.48.
  const double det = 3.48;
  // Σ⁻¹ by cofactors (symmetric).
  const double inv[3][3] = {{1.75 / det, -1.7 / det, -0.2 / det},
                            {-1.7 / det, 3.64 / det, -0.8 / det},
                            {-0.2 / det, -0.8 / det, 4.0 / det}};
  const double d[3] = {1.0 - 0.5, -1.0 - 0.0, 2.0 - 1.0};
  double quad = 0.0;
  for (int i = 0; i < 3; ++i) {
    for (int j = 0; j < 3; ++j) {
      quad += d[i] * inv[i][j] * d[j];
    }
  }
  const double expected = std::exp(-quad / 2) / (std::pow(2 * M_PI, 1.5) * std::sqrt(det));
  EXPECT_NEAR(test::numberOf(std::string("ddc_foreign:ddc_mvn_density([0.5, 0, 1], ") + kCov +
                                 ", [1, -1, 2], P)",
                             "P"),
              expected, 1e-12);
  // Through ddc_density/3, which uses it; again from the cached factor.
  for (int i = 0; i < 2; ++i) {
    EXPECT_NEAR(test::numberOf(std::string("ddc_distributions:ddc_density(gaussian([0.5, 0, 1], ") +
                                   kCov + "), [1, -1, 2], P)",
                               "P"),
                expected, 1e-12);
  }
}

TEST(DdcForeignTest, SamplesHaveTheMeanAndCovariance) {
  const std::string goal =
      std::string(
          "ddc_distributions:ddc_seed(11), findall(V, (between(1, 40000, _), "
          "ddc_foreign:ddc_mvn_sample([1, -2, 0.5], ") +
      kCov +
      ", V)), Vs), length(Vs, N), "
      "foldl([[A, B, C], [SA0, SB0, SC0], [SA, SB, SC]]>>(SA is SA0 + A, SB is SB0 + B, "
      "SC is SC0 + C), Vs, [0, 0, 0], [SA, SB, SC]), MA is SA / N, MB is SB / N, MC is SC / N, "
      "foldl([[A, B, C], [Q0, R0, S0], [Q, R, S]]>>(Q is Q0 + (A - MA) * (B - MB), "
      "R is R0 + (A - MA) * (C - MC), S is S0 + (B - MB) ** 2), Vs, [0, 0, 0], [QAB, QAC, QBB]), "
      "CAB is QAB / (N - 1), CAC is QAC / (N - 1), CBB is QBB / (N - 1)";
  EXPECT_NEAR(test::numberOf(goal, "MA"), 1.0, 0.03);
  EXPECT_NEAR(test::numberOf(goal, "MB"), -2.0, 0.03);
  EXPECT_NEAR(test::numberOf(goal, "MC"), 0.5, 0.02);
  EXPECT_NEAR(test::numberOf(goal, "CAB"), 2.0, 0.08);
  EXPECT_NEAR(test::numberOf(goal, "CAC"), 0.6, 0.05);
  EXPECT_NEAR(test::numberOf(goal, "CBB"), 2.0, 0.08);
}

TEST(DdcForeignTest, ASeedRepeatsTheDraws) {
  const std::string goal =
      "ddc_distributions:ddc_seed(5), findall(V, (between(1, 3, _), "
      "ddc_distributions:ddc_sample(gaussian([0, 0, 0], [1, 0, 0, 0, 1, 0, 0, 0, 1]), V)), L)";
  const auto first = PrologEngine::instance().solutions(goal);
  EXPECT_EQ(first, PrologEngine::instance().solutions(goal));
  const std::string other =
      "ddc_distributions:ddc_seed(6), findall(V, (between(1, 3, _), "
      "ddc_distributions:ddc_sample(gaussian([0, 0, 0], [1, 0, 0, 0, 1, 0, 0, 0, 1]), V)), L)";
  EXPECT_NE(first, PrologEngine::instance().solutions(other));
}

TEST(DdcForeignTest, MalformedArgumentsFailSoThatPrologRaises) {
  EXPECT_FALSE(succeeds("ddc_foreign:ddc_mvn_sample([0, 0], [1, 0], _)"));
  EXPECT_FALSE(succeeds("ddc_foreign:ddc_mvn_sample([0, 0], [1, 2, 2, 1], _)"));  // not PD
  EXPECT_FALSE(succeeds("ddc_foreign:ddc_mvn_sample([0, a], [1, 0, 0, 1], _)"));
  EXPECT_FALSE(succeeds("ddc_foreign:ddc_mvn_sample([0|_], [1], _)"));
  EXPECT_FALSE(succeeds("ddc_foreign:ddc_mvn_density([0, 0], [1, 0, 0, 1], [1], _)"));
  EXPECT_FALSE(succeeds("ddc_foreign:ddc_mvn_sample([], [], _)"));
}

}  // namespace
}  // namespace anchorlab::reasoning
