#include <anchorlab/common/file_storage_check.hpp>

namespace anchorlab {
namespace {

std::string problemAt(const cv::FileNode& node, int depth) {
  if (depth > 64) {
    return "nested deeper than 64 levels";
  }
  if (node.isMap()) {
    const cv::FileNode rows = node["rows"];
    const cv::FileNode cols = node["cols"];
    const cv::FileNode data = node["data"];
    if ((!rows.empty() || !cols.empty()) && !data.empty() && (!rows.isInt() || !cols.isInt())) {
      // OpenCV reads a size that is not a number as whatever it happens to be.
      return "matrix '" + node.name() + "' has a size that is not a whole number";
    }
    if (rows.isInt() && cols.isInt() && !data.empty()) {
      const double claimed = static_cast<double>(static_cast<int>(rows)) *
                             static_cast<double>(static_cast<int>(cols));
      const double held = data.isSeq() ? static_cast<double>(data.size()) : 1.0;
      if (static_cast<int>(rows) < 0 || static_cast<int>(cols) < 0 || claimed > held) {
        return "matrix '" + node.name() + "' claims " + std::to_string(static_cast<int>(rows)) +
               "×" + std::to_string(static_cast<int>(cols)) + " elements but holds " +
               std::to_string(data.isSeq() ? data.size() : 1);
      }
    }
  }
  if (node.isMap() || node.isSeq()) {
    for (const cv::FileNode& child : node) {
      if (std::string problem = problemAt(child, depth + 1); !problem.empty()) {
        return problem;
      }
    }
  }
  return {};
}

}  // namespace

std::string fileStorageMatrixProblem(const cv::FileNode& node) {
  return problemAt(node, 0);
}

}  // namespace anchorlab
