#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <fstream>

#include <nlohmann/json.hpp>
#include <unistd.h>

#include <anchorlab/common/atomic_file.hpp>
#include <anchorlab/common/error.hpp>
#include <anchorlab/common/model_file.hpp>

namespace anchorlab {
namespace {

namespace fs = std::filesystem;

std::string nextPath(const std::string& sidecar_path) {
  return sidecar_path + ".next";
}

}  // namespace

std::string fileDigest(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) {
    return {};
  }
  std::uint64_t hash = 1469598103934665603ull;
  char buffer[1 << 16];
  while (in.read(buffer, sizeof buffer) || in.gcount() > 0) {
    for (std::streamsize i = 0; i < in.gcount(); ++i) {
      hash = (hash ^ static_cast<unsigned char>(buffer[i])) * 1099511628211ull;
    }
  }
  char text[17];
  std::snprintf(text, sizeof text, "%016llx", static_cast<unsigned long long>(hash));
  return text;
}

void saveModelWithSidecar(const cv::Ptr<cv::ml::StatModel>& model, const std::string& path,
                          const std::string& sidecar_path, const std::string& sidecar_text) {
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
  nlohmann::json sidecar = nlohmann::json::parse(sidecar_text);
  sidecar["model_digest"] = fileDigest(temporary.string());
  try {
    writeFileAtomically(nextPath(sidecar_path), sidecar.dump(2) + "\n");
  } catch (...) {
    fs::remove(temporary, ignored);
    throw;
  }
  std::error_code error;
  fs::rename(temporary, target, error);
  if (error) {
    fs::remove(temporary, ignored);
    fs::remove(nextPath(sidecar_path), ignored);
    throw InputError(path + ": cannot write model (" + error.message() + ")");
  }
  fs::rename(nextPath(sidecar_path), sidecar_path, error);
  if (error) {
    throw InputError(sidecar_path + ": cannot write the model's sidecar (" + error.message() + ")");
  }
}

void settleInterruptedSave(const std::string& path, const std::string& sidecar_path) {
  const std::string next = nextPath(sidecar_path);
  std::error_code error;
  if (!fs::exists(next, error)) {
    return;
  }
  std::string described;
  try {
    std::ifstream in(next);
    described = nlohmann::json::parse(in).value("model_digest", "");
  } catch (const std::exception&) {
    // A .next that does not parse was cut short: the save never reached the model.
  }
  if (!described.empty() && described == fileDigest(path)) {
    fs::rename(next, sidecar_path, error);  // the model was renamed: finish the save
  } else {
    fs::remove(next, error);  // the model in place is the previous one
  }
}

}  // namespace anchorlab
