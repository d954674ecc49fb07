#include <anchorlab/common/file_storage_check.hpp>

namespace anchorlab {
namespace {

// A map OpenCV would read as a matrix: any of the keys cv::read(Mat) looks at.
bool isMatrix(const cv::FileNode& node) {
  for (const char* key : {"rows", "cols", "dt", "data", "sizes"}) {
    if (!node[key].empty()) {
      return true;
    }
  }
  return false;
}

std::string problemAt(const cv::FileNode& node, int depth) {
  if (depth > 64) {
    return "nested deeper than 64 levels";
  }
  if (node.isMap() && isMatrix(node)) {
    const cv::FileNode rows = node["rows"];
    const cv::FileNode cols = node["cols"];
    const cv::FileNode data = node["data"];
    if (!node["sizes"].empty()) {
      return "matrix '" + node.name() + "' has more than two dimensions";
    }
    if (!rows.isInt() || !cols.isInt() || !node["dt"].isString() || data.empty()) {
      // OpenCV reads a missing or non-numeric size as whatever it happens to be, and allocates
      // that before it looks at the data (found by fuzzing: an 8 GB matrix without data).
      return "matrix '" + node.name() + "' lacks a whole-number rows, cols, a dt or its data";
    }
    const double claimed = static_cast<double>(static_cast<int>(rows)) *
                           static_cast<double>(static_cast<int>(cols));
    const double held = data.isSeq() ? static_cast<double>(data.size()) : 1.0;
    if (static_cast<int>(rows) < 0 || static_cast<int>(cols) < 0 || claimed > held) {
      return "matrix '" + node.name() + "' claims " + std::to_string(static_cast<int>(rows)) +
             "×" + std::to_string(static_cast<int>(cols)) + " elements but holds " +
             std::to_string(data.isSeq() ? data.size() : 1);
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
