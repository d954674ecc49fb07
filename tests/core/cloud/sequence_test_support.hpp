#pragma once

#include <cmath>
#include <cstring>
#include <filesystem>
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <unistd.h>

#include <anchorlab/sensing/rgbd_frame.hpp>
#include <anchorlab/sim/builtin_scenarios.hpp>
#include <anchorlab/sim/scenario_frame_source.hpp>

namespace anchorlab::cloud::test {

namespace fs = std::filesystem;

/// PCL's milk_cartoon_all_small_clorox.pcd (BSD-3-Clause, © Willow Garage / Open Perception),
/// a real organized Kinect v1 frame, copied into tests/data (tests/data/README.md).
inline fs::path realKinectFrame() {
  return fs::path(ANCHORLAB_SOURCE_DIR) / "tests/data/pcl/milk_cartoon_all_small_clorox.pcd";
}

/// A fresh directory per test, removed afterwards.
class SequenceTest : public ::testing::Test {
 protected:
  void SetUp() override {
    root_ = fs::temp_directory_path() /
            ("anchorlab_sequence_" + std::to_string(static_cast<long>(::getpid())) + "_" +
             ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::remove_all(root_);
    fs::create_directories(root_);
  }
  void TearDown() override { fs::remove_all(root_); }
  std::string path(const std::string& name) const { return (root_ / name).string(); }
  /// Copies realKinectFrame() into the directory, which then plays as a PCD sequence; use
  /// inside ASSERT_NO_FATAL_FAILURE.
  void copyRealKinectFrame() const {
    const fs::path real = realKinectFrame();
    ASSERT_TRUE(fs::exists(real)) << real;
    fs::copy_file(real, root_ / real.filename());
  }

  fs::path root_;
};

/// The first `count` frames of the shell game, rendered with noise by the `preset` camera.
inline std::vector<sensing::RgbdFrame> shellGameFrames(std::size_t count,
                                                       const std::string& preset = "sd") {
  sim::Scenario scenario = sim::builtinScenario("shell-game");
  scenario.camera_preset = preset;
  sim::ScenarioFrameSource source(scenario, std::nullopt);
  std::vector<sensing::RgbdFrame> frames(count);
  for (sensing::RgbdFrame& frame : frames) {
    EXPECT_TRUE(source.next(frame));
  }
  return frames;
}

/// True when both images are the same type, size and bytes (NaN points compare by bits).
inline bool sameBytes(const cv::Mat& a, const cv::Mat& b) {
  if (a.type() != b.type() || a.size() != b.size()) {
    return false;
  }
  for (int r = 0; r < a.rows; ++r) {
    if (std::memcmp(a.ptr(r), b.ptr(r), a.cols * a.elemSize()) != 0) {
      return false;
    }
  }
  return true;
}

/// Pixels where both have no return (NaN z), or the same x, y, z bit for bit; counts the valid.
inline ::testing::AssertionResult samePoints(const cv::Mat& a, const cv::Mat& b,
                                             std::size_t* valid = nullptr) {
  if (a.type() != CV_32FC3 || b.type() != CV_32FC3 || a.size() != b.size()) {
    return ::testing::AssertionFailure() << "not two CV_32FC3 of one size";
  }
  std::size_t count = 0;
  for (int v = 0; v < a.rows; ++v) {
    for (int u = 0; u < a.cols; ++u) {
      const cv::Vec3f& p = a.at<cv::Vec3f>(v, u);
      const cv::Vec3f& q = b.at<cv::Vec3f>(v, u);
      if (std::isnan(p[2]) && std::isnan(q[2])) {
        continue;
      }
      if (!(p == q)) {
        return ::testing::AssertionFailure() << "point (" << u << ", " << v << ") differs";
      }
      ++count;
    }
  }
  if (valid != nullptr) {
    *valid = count;
  }
  return ::testing::AssertionSuccess();
}

}  // namespace anchorlab::cloud::test
