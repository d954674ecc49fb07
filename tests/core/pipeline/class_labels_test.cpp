#include <filesystem>

#include <gtest/gtest.h>
#include <opencv2/imgproc.hpp>
#include <unistd.h>

#include <anchorlab/common/error.hpp>
#include <anchorlab/pipeline/class_labels.hpp>

namespace anchorlab::pipeline {
namespace {

// A 40 × 30 frame, grey, with a red disc of radius 6 at (20, 12): percept p1.
Snapshot snapshotWithDisc() {
  auto view = std::make_shared<FrameView>();
  view->bgr = cv::Mat(30, 40, CV_8UC3, cv::Scalar(128, 128, 128));
  cv::Mat mask = cv::Mat::zeros(30, 40, CV_8UC1);
  cv::circle(view->bgr, {20, 12}, 6, cv::Scalar(0, 0, 255), cv::FILLED);
  cv::circle(mask, {20, 12}, 6, cv::Scalar(255), cv::FILLED);
  addOutline(*view, "p0", cv::Mat::zeros(30, 40, CV_8UC1));
  addOutline(*view, "p1", mask);
  Snapshot snapshot;
  snapshot.frame = 4;
  snapshot.time_s = 2.0;
  snapshot.percepts = {{"p0", std::nullopt, "cup-1", anchoring::AnchoringAction::kReacquire, {}},
                       {"p1", std::nullopt, "ball-1", anchoring::AnchoringAction::kReacquire,
                        Eigen::Vector3d(0.06, 0.06, 0.065)}};
  snapshot.view = view;
  return snapshot;
}

TEST(ClassLabels, APerceptsPatchComesFromTheFrameShown) {
  const Snapshot snapshot = snapshotWithDisc();
  const auto segment = segmentOfPercept(snapshot, "p1", "tennis-ball");
  ASSERT_TRUE(segment.has_value());
  EXPECT_EQ(segment->bgr_patch.size(), cv::Size(13, 13));
  EXPECT_EQ(segment->mask_patch.size(), cv::Size(13, 13));
  EXPECT_EQ(segment->mask_patch.at<std::uint8_t>(6, 6), 255);
  EXPECT_EQ(segment->mask_patch.at<std::uint8_t>(0, 0), 0);  // the corner is background
  EXPECT_EQ(segment->bgr_patch.at<cv::Vec3b>(6, 6), cv::Vec3b(0, 0, 255));
  EXPECT_DOUBLE_EQ(segment->attributes.size_m.z(), 0.065);
  EXPECT_EQ(segment->label, "tennis-ball");
  EXPECT_EQ(segment->source, "frame 5 p1");

  // Without masks (a view from the node), the outline's contours filled give nearly the same.
  Snapshot remote = snapshot;
  auto view = std::make_shared<FrameView>(*snapshot.view);
  view->outlines[1].mask.release();
  remote.view = view;
  const auto filled = segmentOfPercept(remote, "p1", "tennis-ball");
  ASSERT_TRUE(filled.has_value());
  EXPECT_NEAR(cv::countNonZero(filled->mask_patch), cv::countNonZero(segment->mask_patch), 12);

  EXPECT_FALSE(segmentOfPercept(snapshot, "p0", "cup"));  // an empty outline
  EXPECT_FALSE(segmentOfPercept(snapshot, "p7", "cup"));
  Snapshot no_view = snapshot;
  no_view.view.reset();
  EXPECT_FALSE(segmentOfPercept(no_view, "p1", "cup"));
}

TEST(ClassLabels, AStoreGivesBackTheSegmentsItWasGiven) {
  const std::string path = (std::filesystem::temp_directory_path() /
                            ("anchorlab-class-labels-" + std::to_string(::getpid()) + ".sqlite"))
                               .string();
  std::filesystem::remove(path);
  {
    learning::LabelStore store = learning::LabelStore::open(path);
    const auto segment = segmentOfPercept(snapshotWithDisc(), "p1", "tennis-ball");
    ASSERT_TRUE(segment.has_value());
    store.addClassLabel(classLabelOf(*segment, "p1", 2.0, "ada", "desk"));
    const std::vector<classification::LabelledSegment> back = segmentsOfStore(store);
    ASSERT_EQ(back.size(), 1u);
    EXPECT_EQ(back[0].label, "tennis-ball");
    EXPECT_EQ(cv::norm(back[0].bgr_patch, segment->bgr_patch, cv::NORM_INF), 0.0);
    EXPECT_EQ(cv::countNonZero(back[0].mask_patch != segment->mask_patch), 0);
    EXPECT_DOUBLE_EQ(back[0].attributes.size_m.x(), 0.06);
    EXPECT_EQ(back[0].source, path + ": class label 1 (p1 at 2.00 s)");

    // A patch damaged by another tool: one line naming the store and the label.
    learning::ClassLabel broken = classLabelOf(*segment, "p2", 3.0, "ada", "desk");
    broken.patch_png.resize(20);
    store.addClassLabel(broken);
    try {
      segmentsOfStore(store);
      ADD_FAILURE() << "a broken patch was read";
    } catch (const InputError& e) {
      EXPECT_EQ(std::string(e.what()).rfind(path + ": class label 2 (p2 at 3.00 s): ", 0), 0u)
          << e.what();
    }
  }
  for (const char* suffix : {"", "-wal", "-shm"}) {
    std::filesystem::remove(path + suffix);
  }
}

}  // namespace
}  // namespace anchorlab::pipeline
