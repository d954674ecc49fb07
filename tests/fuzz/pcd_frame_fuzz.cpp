// Fuzzes reading a PCD frame as a recorded sequence or `--pcd` plays it: the quick header check
// (cloud::checkPcdFrameFile), then, when that passes, PCL's reader and the conversion to an
// organized frame (cloud::readPcdFrame). Both report a problem as text, so any exception, crash
// or sanitizer report is a finding.
#include <opencv2/core/mat.hpp>

#include <anchorlab/cloud/pcd_frame_file.hpp>

#include "fuzz_support.hpp"
#include "temp_file.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string path =
      anchorlab::fuzz::scratchFile("frame.pcd", anchorlab::fuzz::text(data, size));
  if (!anchorlab::cloud::checkPcdFrameFile(path).problem.empty()) {
    return 0;
  }
  cv::Mat points;
  cv::Mat bgr;
  if (anchorlab::cloud::readPcdFrame(path, points, bgr).empty()) {
    anchorlab::cloud::depthFromPoints(points);
  }
  return 0;
}
