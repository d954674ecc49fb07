#pragma once

#include <cstddef>
#include <vector>

namespace anchorlab::pipeline {

/// Marks a row left without a column by assignMinCost (more rows than columns).
inline constexpr std::ptrdiff_t kUnassigned = -1;

/// The one-to-one assignment of rows to columns of `cost` (rows × columns, every row of the same
/// length, finite values) with the least total cost, by the Hungarian method with shortest
/// augmenting paths, O(n² m) for n = min(rows, columns). Every row gets a column when there are
/// at least as many columns as rows, otherwise every column gets a row. Returns, per row, its
/// column or kUnassigned. Throws std::invalid_argument for ragged or non-finite input.
std::vector<std::ptrdiff_t> assignMinCost(const std::vector<std::vector<double>>& cost);

}  // namespace anchorlab::pipeline
