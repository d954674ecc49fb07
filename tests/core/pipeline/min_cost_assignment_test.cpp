#include <algorithm>
#include <numeric>
#include <random>
#include <vector>

#include <gtest/gtest.h>

#include <anchorlab/pipeline/min_cost_assignment.hpp>

namespace anchorlab::pipeline {
namespace {

double totalCost(const std::vector<std::vector<double>>& cost,
                 const std::vector<std::ptrdiff_t>& column_of) {
  double total = 0.0;
  for (std::size_t i = 0; i < column_of.size(); ++i) {
    if (column_of[i] != kUnassigned) {
      total += cost[i][static_cast<std::size_t>(column_of[i])];
    }
  }
  return total;
}

// The least cost over every injection of the smaller side into the larger, by enumeration.
double bruteForce(const std::vector<std::vector<double>>& cost) {
  const std::size_t rows = cost.size(), columns = cost[0].size();
  std::vector<std::size_t> order(std::max(rows, columns));
  std::iota(order.begin(), order.end(), 0);
  double best = 1e300;
  do {
    double total = 0.0;
    for (std::size_t k = 0; k < std::min(rows, columns); ++k) {
      total += rows <= columns ? cost[k][order[k]] : cost[order[k]][k];
    }
    best = std::min(best, total);
  } while (std::next_permutation(order.begin(), order.end()));
  return best;
}

TEST(MinCostAssignment, SmallKnownCase) {
  // Row 0 prefers column 0 (1 vs 2), but row 1 needs it more (1 vs 10): the optimum is the
  // anti-diagonal, 2 + 1 = 3.
  const std::vector<std::ptrdiff_t> a = assignMinCost({{1, 2}, {1, 10}});
  EXPECT_EQ(a, (std::vector<std::ptrdiff_t>{1, 0}));
}

TEST(MinCostAssignment, MatchesBruteForceOnRandomRectangles) {
  std::mt19937 rng(7);
  std::uniform_int_distribution<int> size(1, 6), value(-20, 20);
  for (int trial = 0; trial < 300; ++trial) {
    const std::size_t rows = static_cast<std::size_t>(size(rng));
    const std::size_t columns = static_cast<std::size_t>(size(rng));
    std::vector<std::vector<double>> cost(rows, std::vector<double>(columns));
    for (auto& row : cost) {
      for (double& c : row) {
        c = value(rng);
      }
    }
    const std::vector<std::ptrdiff_t> a = assignMinCost(cost);
    ASSERT_EQ(a.size(), rows);
    std::vector<std::ptrdiff_t> used;
    for (const std::ptrdiff_t column : a) {
      if (column != kUnassigned) {
        used.push_back(column);
      }
    }
    EXPECT_EQ(used.size(), std::min(rows, columns));
    std::sort(used.begin(), used.end());
    EXPECT_EQ(std::adjacent_find(used.begin(), used.end()), used.end());
    EXPECT_DOUBLE_EQ(totalCost(cost, a), bruteForce(cost)) << "trial " << trial;
  }
}

TEST(MinCostAssignment, EmptyAndBadInput) {
  EXPECT_TRUE(assignMinCost({}).empty());
  EXPECT_EQ(assignMinCost({{}, {}}), (std::vector<std::ptrdiff_t>{kUnassigned, kUnassigned}));
  EXPECT_THROW(assignMinCost({{1, 2}, {3}}), std::invalid_argument);
}

}  // namespace
}  // namespace anchorlab::pipeline
