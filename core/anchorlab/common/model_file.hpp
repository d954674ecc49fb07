#pragma once

#include <string>

#include <opencv2/core.hpp>
#include <opencv2/ml.hpp>

namespace anchorlab {

/// Saves an OpenCV `ml` model at `path` with its JSON sidecar at `sidecar_path`, so that a
/// process killed at any moment leaves either the previous pair or the new one, never a model
/// with the other's sidecar. Both are written to temporary files first; the sidecar, which gets
/// the model's digest as `model_digest`, is renamed to `sidecar_path` + ".next", then the model
/// into place, then the sidecar into place. settleInterruptedSave() sorts out a save killed
/// between those renames. Throws InputError naming `path`.
void saveModelWithSidecar(const cv::Ptr<cv::ml::StatModel>& model, const std::string& path,
                          const std::string& sidecar_path, const std::string& sidecar_text);

/// Called before a model and its sidecar are read: when a save was killed between its renames
/// (a `sidecar_path`.next is left), keeps the pair that belongs together. If the model in place
/// is the one `.next` describes (its digest matches), `.next` becomes the sidecar; otherwise the
/// model in place is the previous one and `.next` is removed. Never throws.
void settleInterruptedSave(const std::string& path, const std::string& sidecar_path);

/// FNV-1a (64 bit) of the file's bytes, as 16 hex digits; empty when it cannot be read.
std::string fileDigest(const std::string& path);

}  // namespace anchorlab
