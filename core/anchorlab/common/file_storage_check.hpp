#pragma once

#include <string>

#include <opencv2/core/persistence.hpp>

namespace anchorlab {

/// What is wrong with the matrices of an OpenCV FileStorage tree before OpenCV reads them, or
/// empty: a matrix (a map with rows, cols and data) must not claim more elements than its data
/// holds, since OpenCV allocates what it claims first (found by fuzzing a model: a claimed
/// matrix of many gigabytes). A matrix must have whole-number rows and cols, a dt and its data,
/// and only two dimensions. Nesting deeper than 64 levels is refused too.
std::string fileStorageMatrixProblem(const cv::FileNode& node);

}  // namespace anchorlab
