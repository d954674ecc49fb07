#include <gtest/gtest.h>
#include <opencv2/imgcodecs.hpp>

#include <anchorlab/classification/classifier_trainer.hpp>
#include <anchorlab/classification/segment_directory.hpp>
#include <anchorlab/classification/segment_features.hpp>

#include "classification_test_helpers.hpp"

namespace anchorlab::classification {
namespace {

class SegmentDirectory : public test::TempDirTest {
 protected:
  // A 6 × 4 RGBA PNG whose left half is in the mask.
  void writePng(const std::string& name) const {
    cv::Mat bgra(6, 4, CV_8UC4, cv::Scalar(10, 20, 200, 0));
    bgra.colRange(0, 2).setTo(cv::Scalar(10, 20, 200, 255));
    cv::imwrite(path(name), bgra);
  }
};

TEST_F(SegmentDirectory, WriteReadRoundTrip) {
  std::vector<LabelledSegment> segments = {
      test::flatSegment({0, 0, 255}, 10, 20, {0.1, 0.2, 0.3}, "cup"),
      test::flatSegment({255, 0, 0}, 7, 5, {0.05, 0.05, 0.05}, "ball")};
  segments[1].mask_patch.row(0).setTo(0);
  writeSegmentDirectory(path("set"), segments);
  const auto read = readSegmentDirectory(path("set"));
  ASSERT_EQ(read.size(), 2u);
  for (std::size_t i = 0; i < 2; ++i) {
    EXPECT_EQ(read[i].label, segments[i].label);
    EXPECT_TRUE(read[i].attributes.size_m.isApprox(segments[i].attributes.size_m));
    EXPECT_EQ(cv::norm(read[i].bgr_patch, segments[i].bgr_patch, cv::NORM_INF), 0.0);
    EXPECT_EQ(cv::countNonZero(read[i].mask_patch != segments[i].mask_patch), 0);
    EXPECT_EQ(segmentFeatures(read[i].input()), segmentFeatures(segments[i].input()));
  }
}

TEST_F(SegmentDirectory, ReadsAHandWrittenDirectory) {
  writePng("a.png");
  write("segments.csv",
        "file,label,size_x_m,size_y_m,size_z_m\n"
        "a.png, mug ,0.08,0.08,0.1\n\n"
        "a.png,bowl,0.15,0.15,0.06\n");
  const auto read = readSegmentDirectory(dir_.string());
  ASSERT_EQ(read.size(), 2u);
  EXPECT_EQ(read[0].label, "mug");
  EXPECT_EQ(cv::countNonZero(read[0].mask_patch), 12);
  EXPECT_EQ(read[0].bgr_patch.at<cv::Vec3b>(0, 0), cv::Vec3b(10, 20, 200));
  EXPECT_DOUBLE_EQ(read[1].attributes.size_m.z(), 0.06);
  EXPECT_EQ(labelsOf(read), (std::vector<std::string>{"bowl", "mug"}));
}

TEST_F(SegmentDirectory, BadDirectoriesAreExplained) {
  const std::string index = path("segments.csv");
  test::expectInputError([&] { readSegmentDirectory(path("none")); },
                         {path("none"), "no such segment directory"});
  test::expectInputError([&] { readSegmentDirectory(dir_.string()); }, {index, "missing"});
  write("segments.csv", "file,label,size\n");
  test::expectInputError([&] { readSegmentDirectory(dir_.string()); }, {index + ":1", "header"});
  write("segments.csv", "file,label,size_x_m,size_y_m,size_z_m\n");
  test::expectInputError([&] { readSegmentDirectory(dir_.string()); }, {index, "no segments"});
  writePng("a.png");
  write("segments.csv", "file,label,size_x_m,size_y_m,size_z_m\na.png,cup,0.1,wide,0.1\n");
  test::expectInputError([&] { readSegmentDirectory(dir_.string()); },
                         {index + ":2", "size_y_m", "'wide'"});
  write("segments.csv", "file,label,size_x_m,size_y_m,size_z_m\na.png,cup,0.1,-1,0.1\n");
  test::expectInputError([&] { readSegmentDirectory(dir_.string()); }, {index + ":2", "size_y_m"});
  write("segments.csv", "file,label,size_x_m,size_y_m,size_z_m\na.png,cup,0.1\n");
  test::expectInputError([&] { readSegmentDirectory(dir_.string()); },
                         {index + ":2", "expected 5 columns"});
  write("segments.csv", "file,label,size_x_m,size_y_m,size_z_m\na.png,,0.1,0.1,0.1\n");
  test::expectInputError([&] { readSegmentDirectory(dir_.string()); }, {index + ":2", "label"});
  write("segments.csv", "file,label,size_x_m,size_y_m,size_z_m\nb.png,cup,0.1,0.1,0.1\n");
  test::expectInputError([&] { readSegmentDirectory(dir_.string()); },
                         {path("b.png"), "no such image", index + ":2"});
  write("c.png", "not a png");
  write("segments.csv", "file,label,size_x_m,size_y_m,size_z_m\nc.png,cup,0.1,0.1,0.1\n");
  test::expectInputError([&] { readSegmentDirectory(dir_.string()); }, {path("c.png"), "image"});
  cv::imwrite(path("rgb.png"), cv::Mat(4, 4, CV_8UC3, cv::Scalar(1, 2, 3)));
  write("segments.csv", "file,label,size_x_m,size_y_m,size_z_m\nrgb.png,cup,0.1,0.1,0.1\n");
  test::expectInputError([&] { readSegmentDirectory(dir_.string()); },
                         {path("rgb.png"), "3 channels", "alpha"});
  cv::imwrite(path("clear.png"), cv::Mat(4, 4, CV_8UC4, cv::Scalar(1, 2, 3, 0)));
  write("segments.csv", "file,label,size_x_m,size_y_m,size_z_m\nclear.png,cup,0.1,0.1,0.1\n");
  test::expectInputError([&] { readSegmentDirectory(dir_.string()); },
                         {path("clear.png"), "mask (alpha) is empty"});
}

TEST_F(SegmentDirectory, RefusesLabelsTheFormatCannotHold) {
  const std::vector<LabelledSegment> segments = {
      test::flatSegment({0, 0, 255}, 4, 4, {0.1, 0.1, 0.1}, "cup, red")};
  test::expectInputError([&] { writeSegmentDirectory(path("set"), segments); }, {"cup, red"});
}

}  // namespace
}  // namespace anchorlab::classification
