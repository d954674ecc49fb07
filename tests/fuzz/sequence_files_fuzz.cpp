// Fuzzes the two text files of a recorded sequence directory: camera.yaml and frames.csv
// (cloud::readCameraFile, cloud::readIndexFile), given as one input split at a line `%%%%`.
#include <vector>

#include <anchorlab/cloud/sequence_layout.hpp>

#include "fuzz_support.hpp"
#include "temp_file.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const auto [camera, index] = anchorlab::fuzz::twoParts(anchorlab::fuzz::text(data, size));
  const std::string camera_path = anchorlab::fuzz::scratchFile("camera.yaml", camera);
  const std::string index_path = anchorlab::fuzz::scratchFile("frames.csv", index);
  anchorlab::cloud::isSequenceCameraFile(camera_path);
  anchorlab::fuzz::refusesOnlyClearly([&] { anchorlab::cloud::readCameraFile(camera_path); });
  anchorlab::fuzz::refusesOnlyClearly([&] {
    std::vector<std::string> warnings;
    anchorlab::cloud::readIndexFile(index_path, warnings);
  });
  return 0;
}
