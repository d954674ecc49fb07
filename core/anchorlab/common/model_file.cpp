#include <filesystem>

#include <unistd.h>

#include <anchorlab/common/atomic_file.hpp>
#include <anchorlab/common/error.hpp>
#include <anchorlab/common/model_file.hpp>

namespace anchorlab {

void saveModelWithSidecar(const cv::Ptr<cv::ml::StatModel>& model, const std::string& path,
                          const std::string& sidecar_path, const std::string& sidecar_text) {
  namespace fs = std::filesystem;
  const fs::path target(path);
  const fs::path temporary = target.parent_path() / ("." + target.stem().string() + ".tmp" +
                                                     std::to_string(static_cast<long>(::getpid())) +
                                                     target.extension().string());
  std::error_code ignored;
  try {
    model->save(temporary.string());
  } catch (const cv::Exception& e) {
    fs::remove(temporary, ignored);
    throw InputError(path + ": cannot write model (" + e.err + ")");
  }
  try {
    writeFileAtomically(sidecar_path, sidecar_text);
  } catch (...) {
    fs::remove(temporary, ignored);
    throw;
  }
  std::error_code error;
  fs::rename(temporary, target, error);
  if (error) {
    fs::remove(temporary, ignored);
    throw InputError(path + ": cannot write model (" + error.message() + ")");
  }
}

}  // namespace anchorlab
