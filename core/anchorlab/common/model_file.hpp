#pragma once

#include <string>

#include <opencv2/core.hpp>
#include <opencv2/ml.hpp>

namespace anchorlab {

/// Saves an OpenCV `ml` model at `path` with its JSON sidecar at `sidecar_path`: the model goes
/// to a temporary file in the same directory (keeping the extension, from which OpenCV picks
/// the format), the sidecar is written atomically, then the model is renamed into place, so a
/// failure leaves any earlier model and sidecar as they were. Throws InputError naming `path`.
void saveModelWithSidecar(const cv::Ptr<cv::ml::StatModel>& model, const std::string& path,
                          const std::string& sidecar_path, const std::string& sidecar_text);

}  // namespace anchorlab
