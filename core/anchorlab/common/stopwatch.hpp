#pragma once

#include <chrono>

namespace anchorlab {

/// Wall-clock milliseconds since `start`, for the per-stage times pipelines report.
inline double msSince(std::chrono::steady_clock::time_point start) {
  return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start)
      .count();
}

}  // namespace anchorlab
