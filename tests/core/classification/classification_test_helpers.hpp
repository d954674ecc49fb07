#pragma once

#include <filesystem>
#include <fstream>
#include <functional>
#include <string>

#include <gtest/gtest.h>
#include <opencv2/core.hpp>
#include <unistd.h>

#include <anchorlab/classification/labelled_segment.hpp>
#include <anchorlab/common/error.hpp>

// Helpers of the classification tests: a per-test temporary folder, one-line InputError checks
// and hand-made segments.
namespace anchorlab::classification::test {

/// A fresh folder per test, removed afterwards.
class TempDirTest : public ::testing::Test {
 protected:
  void SetUp() override {
    const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
    dir_ = std::filesystem::temp_directory_path() /
           ("anchorlab_classification_" + std::string(info->test_suite_name()) + "_" +
            info->name() + "_" + std::to_string(::getpid()));
    std::filesystem::remove_all(dir_);
    std::filesystem::create_directories(dir_);
  }
  void TearDown() override { std::filesystem::remove_all(dir_); }
  std::string path(const std::string& name) const { return (dir_ / name).string(); }
  void write(const std::string& name, const std::string& text) const {
    std::ofstream(path(name), std::ios::binary) << text;
  }

  std::filesystem::path dir_;
};

/// `action` throws an InputError whose one-line message contains every one of `texts`.
inline void expectInputError(const std::function<void()>& action,
                             std::initializer_list<std::string> texts) {
  try {
    action();
    ADD_FAILURE() << "no InputError; expected one mentioning " << *texts.begin();
  } catch (const InputError& e) {
    const std::string message = e.what();
    for (const std::string& text : texts) {
      EXPECT_NE(message.find(text), std::string::npos) << message << " lacks " << text;
    }
    EXPECT_EQ(message.find('\n'), std::string::npos) << "one line: " << message;
  }
}

/// A segment of one flat colour whose mask covers the whole `rows` × `cols` patch.
inline LabelledSegment flatSegment(const cv::Scalar& bgr, int rows, int cols,
                                   const Eigen::Vector3d& size_m, const std::string& label) {
  LabelledSegment segment;
  segment.bgr_patch = cv::Mat(rows, cols, CV_8UC3, bgr);
  segment.mask_patch = cv::Mat(rows, cols, CV_8UC1, cv::Scalar(255));
  segment.attributes.size_m = size_m;
  segment.label = label;
  segment.source = "test " + label;
  return segment;
}

}  // namespace anchorlab::classification::test
