#include <cmath>
#include <cstdio>
#include <limits>

#include <gtest/gtest.h>
#include <opencv2/imgproc.hpp>

#include <anchorlab/cloud/naive_segmenter.hpp>
#include <anchorlab/cloud/organized_segmenter.hpp>
#include <anchorlab/cloud/pcd_sequence_source.hpp>
#include <anchorlab/common/error.hpp>
#include <anchorlab/perception/segmentation_quality.hpp>
#include <anchorlab/sim/builtin_scenarios.hpp>
#include <anchorlab/sim/renderer.hpp>
#include <anchorlab/sim/scenario_frame_source.hpp>

#include "sequence_test_support.hpp"

namespace anchorlab::cloud {
namespace {

perception::SegmentationParams tableParams() {
  perception::SegmentationParams params;
  params.workspace.min_m = Eigen::Vector3d(-0.65, -0.45, -0.02);
  params.workspace.max_m = Eigen::Vector3d(0.65, 0.45, 0.8);
  return params;
}

sensing::RgbdFrame renderedFrame(const std::string& scenario, std::size_t index,
                                 const std::string& preset = "qhd") {
  sim::Scenario s = sim::builtinScenario(scenario);
  s.camera_preset = preset;
  sim::ScenarioFrameSource source(std::move(s), std::nullopt);
  sensing::RgbdFrame frame;
  source.renderFrame(index, frame);
  return frame;
}

void expectEveryVisibleObjectFound(const perception::Segmenter& segmenter,
                                   const sensing::RgbdFrame& frame, std::size_t objects) {
  const perception::SegmentationResult result = segmenter.segment(frame);
  const perception::SegmentationQuality quality =
      perception::scoreSegmentation(frame, result.segments);
  EXPECT_EQ(quality.expected, objects);
  EXPECT_EQ(quality.found, quality.expected) << segmenter.name();
  EXPECT_EQ(quality.merged, 0u);
  EXPECT_EQ(quality.spurious, 0u);
  EXPECT_EQ(result.segments.size(), objects);
  ASSERT_FALSE(result.plane_inliers.empty());
  for (const perception::Segment& segment : result.segments) {
    EXPECT_GE(perception::majorityObject(frame.truth, segment), 0);
    EXPECT_EQ(segment.mask.size(), frame.bgr.size());
    EXPECT_EQ(cv::countNonZero(segment.mask), static_cast<int>(segment.pixel_indices.size()));
    EXPECT_EQ(cv::boundingRect(segment.mask), segment.box);
  }
}

TEST(OrganizedSegmenterTest, FindsEveryObjectOfASimulatedTableAtBothResolutions) {
  // simple-occlusion at 0 s: cup, ball and block in full view on the table.
  for (const std::string preset : {"qhd", "sd"}) {
    SCOPED_TRACE(preset);
    expectEveryVisibleObjectFound(OrganizedSegmenter(tableParams()),
                                  renderedFrame("simple-occlusion", 0, preset), 3);
  }
}

TEST(OrganizedSegmenterTest, FullResolutionPlanesFindTheSameObjects) {
  perception::SegmentationParams params = tableParams();
  params.plane_decimation = 1;
  expectEveryVisibleObjectFound(OrganizedSegmenter(params), renderedFrame("simple-occlusion", 0),
                                3);
}

TEST(OrganizedSegmenterTest, AFragmentCutOffFromItsObjectJoinsIt) {
  // unexpected-reveal's first second: the cupped hand's hollow cuts a piece of it off the palm
  // in some frames. Joined, the hand is one segment in every frame.
  perception::SegmentationParams params = tableParams();
  perception::SegmentationParams apart_params = params;
  apart_params.fragment_join_m = 0.0;
  const OrganizedSegmenter joining(params);
  const OrganizedSegmenter apart(apart_params);
  std::size_t split_frames = 0;
  for (std::size_t index = 0; index < 30; index += 3) {
    const sensing::RgbdFrame frame = renderedFrame("unexpected-reveal", index);
    auto handSegments = [&](const perception::SegmentationResult& result) {
      std::size_t count = 0;
      for (const perception::Segment& segment : result.segments) {
        const int object = perception::majorityObject(frame.truth, segment);
        count += object >= 0 && frame.truth.object_ids[static_cast<std::size_t>(object)] == "hand";
      }
      return count;
    };
    split_frames += handSegments(apart.segment(frame)) > 1 ? 1 : 0;
    EXPECT_EQ(handSegments(joining.segment(frame)), 1u) << "frame " << index;
  }
  EXPECT_GT(split_frames, 0u);
}

TEST(OrganizedSegmenterTest, TheUnorganizedPipelineFindsThemToo) {
  NaiveSegmenter::Params params;
  params.workspace = tableParams().workspace;
  expectEveryVisibleObjectFound(NaiveSegmenter(params), renderedFrame("simple-occlusion", 0), 3);
}

TEST(OrganizedSegmenterTest, WithoutAWorkspaceTheTableIsStillNotAnObject) {
  // No box: floor and wall are in view, are planes, and must not become segments either.
  perception::SegmentationParams params;
  const sensing::RgbdFrame frame = renderedFrame("simple-occlusion", 0);
  const perception::SegmentationResult result = OrganizedSegmenter(params).segment(frame);
  const perception::SegmentationQuality quality =
      perception::scoreSegmentation(frame, result.segments);
  EXPECT_EQ(quality.found, 3u);
  EXPECT_GE(result.plane_inliers.size(), 2u);  // table and wall at least
}

TEST(OrganizedSegmenterTest, AnAllNanFrameGivesNoSegmentsAndSaysWhy) {
  sensing::RgbdFrame frame = renderedFrame("simple-occlusion", 0, "sd");
  frame.points.setTo(cv::Scalar::all(std::numeric_limits<float>::quiet_NaN()));
  perception::SegmentationParams params = tableParams();
  const perception::SegmentationResult in_box = OrganizedSegmenter(params).segment(frame);
  EXPECT_TRUE(in_box.segments.empty());
  EXPECT_EQ(in_box.warning, "no valid 3-D point inside the workspace");
  params.workspace.frame = "elsewhere";
  const perception::SegmentationResult whole = OrganizedSegmenter(params).segment(frame);
  EXPECT_TRUE(whole.segments.empty());
  EXPECT_EQ(whole.warning, "the frame has no valid 3-D points");
  EXPECT_TRUE(NaiveSegmenter().segment(frame).segments.empty());
}

TEST(OrganizedSegmenterTest, AFrameWithNoPlaneSaysSoAndStillClusters) {
  // Only the ball, with everything else removed: nothing planar is left.
  sensing::RgbdFrame frame = renderedFrame("simple-occlusion", 0, "sd");
  const std::size_t ball = 1;  // cup, ball, block
  ASSERT_EQ(frame.truth.object_ids[ball], "ball");
  for (int v = 0; v < frame.points.rows; ++v) {
    for (int u = 0; u < frame.points.cols; ++u) {
      if (frame.truth.instance.at<std::uint16_t>(v, u) != ball + 1) {
        frame.points.at<cv::Vec3f>(v, u) = cv::Vec3f::all(std::numeric_limits<float>::quiet_NaN());
      }
    }
  }
  perception::SegmentationParams params = tableParams();
  params.cluster_min_points = 20;
  const perception::SegmentationResult result = OrganizedSegmenter(params).segment(frame);
  EXPECT_EQ(result.warning, "no plane found: objects are clustered without a supporting surface");
  ASSERT_EQ(result.segments.size(), 1u);
  EXPECT_EQ(perception::majorityObject(frame.truth, result.segments[0]), static_cast<int>(ball));
}

TEST(OrganizedSegmenterTest, AWallFillingTheViewIsOnePlaneAndNoObject) {
  // Every point on one plane 0.8 m in front of the camera.
  sensing::RgbdFrame frame;
  frame.bgr = cv::Mat(212, 256, CV_8UC3, cv::Scalar(90, 120, 150));
  frame.points = cv::Mat(212, 256, CV_32FC3);
  for (int v = 0; v < 212; ++v) {
    for (int u = 0; u < 256; ++u) {
      frame.points.at<cv::Vec3f>(v, u) =
          cv::Vec3f(0.8f * (u - 128) / 365.f, 0.8f * (v - 106) / 365.f, 0.8f);
    }
  }
  const perception::SegmentationResult result = OrganizedSegmenter().segment(frame);
  EXPECT_TRUE(result.segments.empty());
  ASSERT_EQ(result.plane_inliers.size(), 1u);
  EXPECT_EQ(result.warning, "every valid point is on a plane");
}

TEST(OrganizedSegmenterTest, OneObjectFillingTheViewIsOneSegment) {
  // A ball 0.5 m across, its centre 0.32 m in front of the camera: it covers the whole image.
  sim::SceneObject ball;
  ball.id = "ball";
  ball.class_label = "ball";
  ball.shape = sim::Shape::kSphere;
  ball.size_m = Eigen::Vector3d(0.5, 0.5, 0.5);
  ball.color_rgb = Eigen::Vector3d(0.8, 0.2, 0.1);
  ball.pose = Eigen::Translation3d(0.0, -0.58, 0.35) * Eigen::Isometry3d::Identity();
  sim::Scene scene;
  scene.objects = {ball};
  sim::CameraPose pose;
  pose.position_m = Eigen::Vector3d(0.0, -0.9, 0.6);
  pose.look_at_m = Eigen::Vector3d(0.0, -0.58, 0.6);
  const sim::Renderer renderer(sim::kinect2Preset("qhd"), pose, sim::NoiseModel{});
  const sensing::RgbdFrame frame = sim::toRgbdFrame(renderer.render(scene, 1, 0), scene, 0.0);
  ASSERT_GT(frame.truth.visible_fraction[0], 0.0);
  const cv::Mat ball_pixels = frame.truth.instance == 1;
  ASSERT_EQ(cv::countNonZero(ball_pixels), 960 * 540);  // nothing else in view
  const perception::SegmentationResult result = OrganizedSegmenter().segment(frame);
  EXPECT_TRUE(result.plane_inliers.empty());
  EXPECT_EQ(result.warning, "no plane found: objects are clustered without a supporting surface");
  ASSERT_EQ(result.segments.size(), 1u);
  EXPECT_GT(result.segments[0].pixel_indices.size(), 960u * 540u * 3 / 4);
}

TEST(OrganizedSegmenterTest, UnorganizedAndMismatchedFramesAreRejectedWithAClearMessage) {
  sensing::RgbdFrame frame = renderedFrame("simple-occlusion", 0, "sd");
  sensing::RgbdFrame unorganized = frame;
  unorganized.points = frame.points.reshape(3, 1);
  unorganized.bgr = frame.bgr.reshape(3, 1);
  try {
    OrganizedSegmenter().segment(unorganized);
    FAIL() << "an unorganized cloud was accepted";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("not organized"), std::string::npos) << e.what();
  }
  sensing::RgbdFrame mismatched = frame;
  cv::resize(frame.bgr, mismatched.bgr, cv::Size(320, 240));
  try {
    NaiveSegmenter().segment(mismatched);
    FAIL() << "images of different sizes were accepted";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("320×240"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("differ in size"), std::string::npos) << e.what();
  }
  sensing::RgbdFrame no_colour = frame;
  no_colour.bgr = cv::Mat();
  EXPECT_THROW(OrganizedSegmenter().segment(no_colour), InputError);
}

// PCL's milk_cartoon_all_small_clorox.pcd (BSD-3-Clause, © Willow Garage / Open Perception):
// a real Kinect frame. A working segmentation finds the floor as the dominant plane and the
// three standing objects (blue detergent bottle, milk carton, white Clorox bottle), with the
// bottle cut by the lower image edge as a fourth, partial cluster (tests/data/README.md).
using RealFrameTest = test::SequenceTest;

TEST_F(RealFrameTest, FindsTheFloorAndTheThreeStandingObjectsOfARealKinectFrame) {
  ASSERT_NO_FATAL_FAILURE(copyRealKinectFrame());
  PcdSequenceSource source(root_.string(), {});
  sensing::RgbdFrame frame;
  ASSERT_TRUE(source.next(frame));
  ASSERT_EQ(frame.target_frame, "camera");  // no pose: the workspace box does not apply
  const perception::SegmentationResult result = OrganizedSegmenter().segment(frame);
  ASSERT_FALSE(result.plane_inliers.empty());
  std::printf("real frame: %zu planes (largest %d inliers), %zu segments:",
              result.plane_inliers.size(), result.plane_inliers.front(), result.segments.size());
  for (const perception::Segment& segment : result.segments) {
    std::printf(" %zu px at (%d,%d) %dx%d;", segment.pixel_indices.size(), segment.box.x,
                segment.box.y, segment.box.width, segment.box.height);
  }
  std::printf("\n");
  // The floor holds most of the 241 407 valid points.
  EXPECT_GT(result.plane_inliers.front(), 150000);
  // The three largest segments are the standing objects, each whole (segments come largest
  // first): a pixel well inside each object, read off the colour image.
  ASSERT_GE(result.segments.size(), 3u);
  const cv::Point carton(280, 150), clorox(445, 170), detergent(140, 220);
  for (const cv::Point inside : {carton, clorox, detergent}) {
    int holders = 0;
    for (std::size_t s = 0; s < 3; ++s) {
      holders += result.segments[s].mask.at<std::uint8_t>(inside) != 0 ? 1 : 0;
    }
    EXPECT_EQ(holders, 1) << "the object at " << inside;
  }
  for (std::size_t s = 0; s < 3; ++s) {
    EXPECT_GT(result.segments[s].pixel_indices.size(), 8000u);
  }
}

}  // namespace
}  // namespace anchorlab::cloud
