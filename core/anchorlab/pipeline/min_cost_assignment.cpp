#include <cmath>
#include <limits>
#include <stdexcept>

#include <anchorlab/pipeline/min_cost_assignment.hpp>

namespace anchorlab::pipeline {
namespace {

// The Hungarian method for n ≤ m, with potentials u (rows) and v (columns) and one shortest
// augmenting path per row (Jonker–Volgenant's form of Kuhn–Munkres). Index 0 is a virtual
// column that roots each search, so rows and columns are 1-based inside.
std::vector<std::ptrdiff_t> assignRows(const std::vector<std::vector<double>>& a, std::size_t n,
                                       std::size_t m) {
  const double kInf = std::numeric_limits<double>::infinity();
  std::vector<double> u(n + 1, 0.0), v(m + 1, 0.0);
  std::vector<std::size_t> row_of(m + 1, 0), way(m + 1, 0);
  for (std::size_t i = 1; i <= n; ++i) {
    row_of[0] = i;
    std::size_t j0 = 0;
    std::vector<double> min_slack(m + 1, kInf);
    std::vector<bool> used(m + 1, false);
    do {
      used[j0] = true;
      const std::size_t i0 = row_of[j0];
      double delta = kInf;
      std::size_t j1 = 0;
      for (std::size_t j = 1; j <= m; ++j) {
        if (used[j]) {
          continue;
        }
        const double slack = a[i0 - 1][j - 1] - u[i0] - v[j];
        if (slack < min_slack[j]) {
          min_slack[j] = slack;
          way[j] = j0;
        }
        if (min_slack[j] < delta) {
          delta = min_slack[j];
          j1 = j;
        }
      }
      for (std::size_t j = 0; j <= m; ++j) {
        if (used[j]) {
          u[row_of[j]] += delta;
          v[j] -= delta;
        } else {
          min_slack[j] -= delta;
        }
      }
      j0 = j1;
    } while (row_of[j0] != 0);
    do {
      const std::size_t j1 = way[j0];
      row_of[j0] = row_of[j1];
      j0 = j1;
    } while (j0 != 0);
  }
  std::vector<std::ptrdiff_t> column_of(n, kUnassigned);
  for (std::size_t j = 1; j <= m; ++j) {
    if (row_of[j] != 0) {
      column_of[row_of[j] - 1] = static_cast<std::ptrdiff_t>(j - 1);
    }
  }
  return column_of;
}

}  // namespace

std::vector<std::ptrdiff_t> assignMinCost(const std::vector<std::vector<double>>& cost) {
  const std::size_t rows = cost.size();
  const std::size_t columns = rows == 0 ? 0 : cost.front().size();
  for (const std::vector<double>& row : cost) {
    if (row.size() != columns) {
      throw std::invalid_argument("assignMinCost: rows of different lengths");
    }
    for (const double c : row) {
      if (!std::isfinite(c)) {
        throw std::invalid_argument("assignMinCost: non-finite cost");
      }
    }
  }
  if (rows == 0 || columns == 0) {
    return std::vector<std::ptrdiff_t>(rows, kUnassigned);
  }
  if (rows <= columns) {
    return assignRows(cost, rows, columns);
  }
  // More rows than columns: solve the transpose, whose every row (a column here) is assigned.
  std::vector<std::vector<double>> transposed(columns, std::vector<double>(rows));
  for (std::size_t i = 0; i < rows; ++i) {
    for (std::size_t j = 0; j < columns; ++j) {
      transposed[j][i] = cost[i][j];
    }
  }
  const std::vector<std::ptrdiff_t> row_of_column = assignRows(transposed, columns, rows);
  std::vector<std::ptrdiff_t> column_of(rows, kUnassigned);
  for (std::size_t j = 0; j < columns; ++j) {
    column_of[static_cast<std::size_t>(row_of_column[j])] = static_cast<std::ptrdiff_t>(j);
  }
  return column_of;
}

}  // namespace anchorlab::pipeline
