// The workspace found from the data (issue 17): the support plane, its prism, the pose it gives a
// frame without one, and how it holds over frames, on synthetic planes and on real Kinect frames
// (tests/data/README.md).
#include <cmath>
#include <map>
#include <random>
#include <set>

#include <gtest/gtest.h>
#include <opencv2/imgproc.hpp>

#include <anchorlab/classification/classifier_choice.hpp>
#include <anchorlab/classification/novelty_model.hpp>
#include <anchorlab/cloud/organized_plane_finder.hpp>
#include <anchorlab/cloud/organized_segmenter.hpp>
#include <anchorlab/cloud/pcd_sequence_source.hpp>
#include <anchorlab/config/stage_params.hpp>
#include <anchorlab/perception/perception_pipeline.hpp>
#include <anchorlab/pipeline/matcher_choice.hpp>
#include <anchorlab/pipeline/perceiving_source.hpp>
#include <anchorlab/pipeline/replay_runner.hpp>

#include "sequence_test_support.hpp"

namespace anchorlab::perception {
namespace {

namespace fs = std::filesystem;

const config::StageParams& defaults() {
  static const config::StageParams params = config::readStageParams(config::Config::defaults());
  return params;
}

// A square patch of a plane through `centre` with normal `normal` (optical frame), `side`
// metres, sampled every `step` metres.
PlaneCandidate patch(const Eigen::Vector3d& normal, const Eigen::Vector3d& centre, double side,
                     double step = 0.02) {
  PlaneCandidate plane;
  plane.normal = normal.normalized();
  plane.offset = -plane.normal.dot(centre);
  if (plane.offset < 0.0) {
    plane.normal = -plane.normal;
    plane.offset = -plane.offset;
  }
  const Eigen::Vector3d a = plane.normal.unitOrthogonal();
  const Eigen::Vector3d b = plane.normal.cross(a);
  for (double s = -side / 2; s <= side / 2 + 1e-9; s += step) {
    for (double t = -side / 2; t <= side / 2 + 1e-9; t += step) {
      plane.inliers.push_back(centre + s * a + t * b);
    }
  }
  return plane;
}

// A camera pitched 30° down: in its optical frame (x right, y down, z forward) up is
// (0, −cos 30°, −sin 30°) and level forward is (0, −sin 30°, cos 30°). The table is a 0.6 m
// square through kTableCentre, 0.62 m below the camera (−up · centre).
const Eigen::Vector3d kUp(0.0, -std::cos(M_PI / 6), -std::sin(M_PI / 6));
const Eigen::Vector3d kForward(0.0, -std::sin(M_PI / 6), std::cos(M_PI / 6));
const Eigen::Vector3d kTableCentre(0.0, 0.2, 0.9);
PlaneCandidate table() { return patch(kUp, kTableCentre, 0.6); }

TEST(SupportSurfaceTest, TheLargestHorizontalPlaneIsTheSupportAndGivesAGravityAlignedFrame) {
  const SupportParams params;
  // A wall well behind the table, and a box's top on it.
  const PlaneCandidate wall = patch(kForward, kTableCentre + 0.6 * kForward + 0.5 * kUp, 0.9);
  const PlaneCandidate box_top = patch(kUp, kTableCentre + 0.1 * kUp, 0.2);
  const SupportSurface support = chooseSupport({wall, box_top, table()}, -Eigen::Vector3d::UnitY(),
                                               params.max_camera_pitch_deg, params);
  ASSERT_TRUE(support.hasPlane());
  // Area: the 0.6 m square, within a sample step.
  EXPECT_NEAR(support.area_m2, 0.36, 0.01);
  // The support frame: z is up, the table at z = 0, the camera above it.
  const Eigen::Vector3d table_centre = kTableCentre;
  EXPECT_NEAR(support.height(table_centre), 0.0, 1e-9);
  EXPECT_NEAR(support.cameraHeight(), -kUp.dot(table_centre), 1e-9);
  EXPECT_NEAR(support.height(table_centre + 0.1 * kUp), 0.1, 1e-9);
  // The frame's x is the camera's right, its y level forward.
  EXPECT_TRUE(support.optical_to_support.linear().row(0).isApprox(Eigen::RowVector3d::UnitX()));
  EXPECT_TRUE(support.optical_to_support.linear().row(1).isApprox(kForward.transpose()));
  // Inside the prism: on the table's middle, 5 cm up. Not: the table itself, 1 m up, beside it
  // (outside hull and margin), or beyond reach.
  EXPECT_TRUE(support.contains(table_centre + 0.05 * kUp));
  EXPECT_FALSE(support.contains(table_centre + 0.005 * kUp));
  EXPECT_FALSE(support.contains(table_centre + 0.9 * kUp));
  const Eigen::Vector3d right = Eigen::Vector3d::UnitX();
  EXPECT_TRUE(support.contains(table_centre + 0.31 * right + 0.05 * kUp))
      << "the hull margin keeps an object on the table's edge";
  EXPECT_FALSE(support.contains(table_centre + 0.40 * right + 0.05 * kUp));
  // The wall does not reach into the prism, so nothing is cut for it.
  EXPECT_TRUE(support.other_planes.empty());
}

TEST(SupportSurfaceTest, AStrongPitchIsRejectedAndWithoutASupportOnlyTheDistanceBoundHolds) {
  SupportParams params;
  params.max_camera_pitch_deg = 20.0;  // the 30° pitch of table() is now too much
  const SupportSurface support =
      chooseSupport({table()}, -Eigen::Vector3d::UnitY(), params.max_camera_pitch_deg, params);
  EXPECT_FALSE(support.hasPlane());
  EXPECT_TRUE(support.contains(Eigen::Vector3d(0.0, 0.0, 1.4)));
  EXPECT_FALSE(support.contains(Eigen::Vector3d(0.0, 0.0, 1.6)));
  EXPECT_NE(describeSupport(support).find("distance only"), std::string::npos);
  // A small horizontal patch (a box's top) is no support either.
  const SupportSurface small =
      chooseSupport({patch(kUp, kTableCentre, 0.2)}, -Eigen::Vector3d::UnitY(), 60.0, {});
  EXPECT_FALSE(small.hasPlane());
}

TEST(SupportSurfaceTest, AWallRisingFromTheTablesEdgeIsCutFromThePrism) {
  const SupportParams params;
  // A wall rising from the far edge of the table, facing the camera, 0.6 m wide.
  const Eigen::Vector3d table_centre = kTableCentre;
  const PlaneCandidate wall = patch(kForward, table_centre + 0.29 * kForward + 0.3 * kUp, 0.6);
  const SupportSurface support =
      chooseSupport({table(), wall}, -Eigen::Vector3d::UnitY(), 60.0, params);
  ASSERT_TRUE(support.hasPlane());
  ASSERT_EQ(support.other_planes.size(), 1u);
  EXPECT_FALSE(support.contains(table_centre + 0.29 * kForward + 0.2 * kUp));
  EXPECT_TRUE(support.contains(table_centre + 0.1 * kUp));
}

// A finder that answers what the test says and counts its calls.
class ScriptedFinder : public PlaneFinder {
 public:
  std::vector<PlaneCandidate> planes(const sensing::RgbdFrame&,
                                     const SupportParams&) const override {
    ++calls;
    return answer;
  }
  std::vector<PlaneCandidate> answer;
  mutable int calls = 0;
};

sensing::RgbdFrame at(double time_s) {
  sensing::RgbdFrame frame;
  frame.time_s = time_s;
  return frame;
}

TEST(WorkspaceTrackerTest, EstimatesOnceThenEveryFewSecondsAndKeepsASupportThatDidNotMove) {
  SupportParams params;
  params.reestimate_s = 5.0;
  WorkspaceTracker tracker(params);
  ScriptedFinder finder;
  finder.answer = {table()};
  const SupportSurface first = tracker.update(at(0.0), finder);
  ASSERT_TRUE(first.hasPlane());
  for (double t = 0.1; t < 5.0; t += 0.1) {
    tracker.update(at(t), finder);
  }
  EXPECT_EQ(finder.calls, 1) << "never per frame";
  // A re-estimate a few millimetres off (sensor noise, a shaken camera): the support stays
  // exactly as it was.
  PlaneCandidate shaken = table();
  for (Eigen::Vector3d& p : shaken.inliers) {
    p += Eigen::Vector3d(0.003, -0.004, 0.002);
  }
  shaken.offset = -shaken.normal.dot(shaken.inliers.front());
  finder.answer = {shaken};
  const SupportSurface& kept = tracker.update(at(5.0), finder);
  EXPECT_EQ(finder.calls, 2);
  EXPECT_TRUE(kept.optical_to_support.isApprox(first.optical_to_support));
  EXPECT_EQ(tracker.replacements(), 0);
}

TEST(WorkspaceTrackerTest, AMovedCameraReplacesTheSupportOnlyWhenTwoEstimatesAgree) {
  SupportParams params;
  params.reestimate_s = 1.0;
  WorkspaceTracker tracker(params);
  ScriptedFinder finder;
  finder.answer = {table()};
  const Eigen::Isometry3d before = tracker.update(at(0.0), finder).optical_to_support;
  finder.answer = {patch(kUp, kTableCentre - 0.1 * kUp, 0.6)};  // 10 cm lower
  EXPECT_TRUE(tracker.update(at(1.0), finder).optical_to_support.isApprox(before));
  EXPECT_FALSE(tracker.update(at(2.0), finder).optical_to_support.isApprox(before));
  EXPECT_EQ(tracker.replacements(), 1);
  // A stream played again from its start starts over.
  finder.answer = {table()};
  EXPECT_TRUE(tracker.update(at(0.0), finder).optical_to_support.isApprox(before));
}

TEST(WorkspaceTrackerTest, WithoutAPlaneItSearchesEverySecondAndTakesThePlaneAtOnce) {
  SupportParams params;
  params.reestimate_s = 10.0;
  WorkspaceTracker tracker(params);
  ScriptedFinder finder;
  EXPECT_FALSE(tracker.update(at(0.0), finder).hasPlane());
  tracker.update(at(0.5), finder);
  EXPECT_EQ(finder.calls, 1);
  finder.answer = {table()};
  EXPECT_TRUE(tracker.update(at(1.0), finder).hasPlane());
  EXPECT_EQ(finder.calls, 2);
}

// --- Real frames ---------------------------------------------------------------------------

fs::path dataFile(const std::string& name) {
  return fs::path(ANCHORLAB_SOURCE_DIR) / "tests/data/pcl" / name;
}

std::shared_ptr<const PerceptionPipeline> realPipeline(const SegmentationParams& segmentation) {
  WorkspaceFinding workspace;
  workspace.finder = std::make_shared<const cloud::OrganizedPlaneFinder>(segmentation);
  workspace.params = segmentation.support;
  workspace.box_frame = segmentation.workspace.frame;
  return std::make_shared<const PerceptionPipeline>(
      std::make_shared<const cloud::OrganizedSegmenter>(segmentation),
      defaults().oracle.attributes,
      classification::setupClassifier(defaults().classifier).classifier, std::move(workspace));
}

sensing::RgbdFrame readFrame(const fs::path& dir) {
  cloud::PcdSequenceSource source(dir.string());
  sensing::RgbdFrame frame;
  EXPECT_TRUE(source.next(frame));
  return frame;
}

using RealWorkspaceTest = cloud::test::SequenceTest;

// Pixels well inside each standing object of the milk carton frame, read off its colour image.
const cv::Point kCarton(280, 150), kClorox(445, 170), kDetergent(140, 220);

TEST_F(RealWorkspaceTest, TheMilkCartonFrameGivesExactlyItsThreeObjectsWholeAndNothingBehind) {
  fs::copy_file(dataFile("milk_cartoon_all_small_clorox.pcd"), root_ / "frame.pcd");
  sensing::RgbdFrame frame = readFrame(root_);
  ASSERT_EQ(frame.target_frame, "camera");
  WorkspaceTracker tracker(defaults().segmentation.support);
  const PerceptionResult result = realPipeline(defaults().segmentation)->perceive(frame, &tracker);
  ASSERT_TRUE(result.support);
  std::printf("%s\n", describeSupport(*result.support).c_str());
  // The floor is the support: 0.46 m below the camera, which looks 35° down.
  ASSERT_TRUE(result.support->hasPlane());
  EXPECT_NEAR(result.support->cameraHeight(), 0.46, 0.03);
  EXPECT_EQ(frame.target_frame, "table");
  ASSERT_EQ(result.percepts.size(), 3u);
  for (const cv::Point inside : {kCarton, kClorox, kDetergent}) {
    int holders = 0;
    for (const Segment& segment : result.segments) {
      holders += segment.mask.at<std::uint8_t>(inside) != 0 ? 1 : 0;
    }
    EXPECT_EQ(holders, 1) << "the object at " << inside;
  }
  for (std::size_t i = 0; i < result.percepts.size(); ++i) {
    const anchoring::Percept& percept = result.percepts[i];
    std::printf("%s: %zu px at (%.3f, %.3f, %.3f), %.3f × %.3f × %.3f m\n", percept.id.c_str(),
                result.segments[i].pixel_indices.size(), percept.position_m.x(),
                percept.position_m.y(), percept.position_m.z(), percept.size_m.x(),
                percept.size_m.y(), percept.size_m.z());
    // Whole: each stands 18–26 cm tall on the floor (z up), its centre half as high.
    EXPECT_GT(percept.size_m.z(), 0.17);
    EXPECT_LT(percept.size_m.z(), 0.27);
    EXPECT_GT(percept.position_m.z(), 0.07);
    EXPECT_LT(percept.position_m.z(), 0.16);
    EXPECT_GT(result.segments[i].pixel_indices.size(), 9000u);
  }
  EXPECT_EQ(result.stage_ms.front().first, "workspace");
}

TEST_F(RealWorkspaceTest, TheOfficeFrameAnchorsNothingBeyondReachAndFewWithinAFartherReach) {
  fs::copy_file(dataFile("office1.pcd"), root_ / "office1.pcd");
  for (const double reach : {1.5, 3.0}) {
    SegmentationParams segmentation = defaults().segmentation;
    segmentation.support.max_distance_m = reach;
    sensing::RgbdFrame frame = readFrame(root_);
    WorkspaceTracker tracker(segmentation.support);
    const sensing::RgbdFrame original = frame;
    const PerceptionResult result = realPipeline(segmentation)->perceive(frame, &tracker);
    ASSERT_TRUE(result.support);
    std::printf("reach %.1f m: %s; %zu percepts\n", reach,
                describeSupport(*result.support).c_str(), result.percepts.size());
    EXPECT_LE(result.percepts.size(), 30u);
    for (const Segment& segment : result.segments) {
      std::size_t far = 0;
      for (const int index : segment.pixel_indices) {
        const cv::Vec3f& p = original.points.at<cv::Vec3f>(index / original.points.cols,
                                                            index % original.points.cols);
        far += std::isfinite(p[2]) && std::sqrt(p.dot(p)) > reach + 1e-3 ? 1 : 0;
      }
      EXPECT_EQ(far, 0u) << "a segment reaches beyond " << reach << " m";
    }
  }
}

// The shipped classifier was trained on rendered solids only: on the real frames' segments (the
// whole frame's, so the chair parts and the office's furniture count too) it says unknown.
TEST_F(RealWorkspaceTest, TheShippedClassifierCallsRealSegmentsUnknown) {
  std::size_t segments = 0;
  std::size_t unknown = 0;
  for (const char* file : {"milk_cartoon_all_small_clorox.pcd", "office1.pcd"}) {
    fs::remove_all(root_);
    fs::create_directories(root_);
    fs::copy_file(dataFile(file), root_ / file);
    const sensing::RgbdFrame frame = readFrame(root_);
    const PerceptionResult result = realPipeline(defaults().segmentation)->perceive(frame);
    std::size_t here = 0;
    for (const anchoring::Percept& percept : result.percepts) {
      here += percept.class_label == classification::kUnknownLabel ? 1 : 0;
    }
    std::printf("%s: %zu of %zu segments unknown\n", file, here, result.percepts.size());
    segments += result.percepts.size();
    unknown += here;
  }
  EXPECT_GT(segments, 150u);
  EXPECT_GE(static_cast<double>(unknown), 0.9 * static_cast<double>(segments));
}

// --- A real-looking sequence: the milk carton frame shaken and one object moved ---------------

// `frame` seen by a camera moved by `shake`, with the points of `moved` (a mask) shifted by
// `offset` (optical frame) and drawn where they now project.
sensing::RgbdFrame shaken(const sensing::RgbdFrame& frame, const Eigen::Isometry3d& shake,
                          const cv::Mat& moved, const Eigen::Vector3d& offset) {
  sensing::RgbdFrame out = frame;
  out.points = frame.points.clone();
  out.bgr = frame.bgr.clone();
  const sensing::CameraIntrinsics& k = frame.intrinsics;
  const float nan = std::numeric_limits<float>::quiet_NaN();
  std::vector<std::pair<cv::Point, Eigen::Vector3d>> drawn;
  for (int v = 0; v < frame.points.rows; ++v) {
    for (int u = 0; u < frame.points.cols; ++u) {
      const cv::Vec3f& p = frame.points.at<cv::Vec3f>(v, u);
      if (!std::isfinite(p[2])) {
        continue;
      }
      const Eigen::Vector3d q(p[0], p[1], p[2]);
      if (moved.at<std::uint8_t>(v, u) != 0) {
        out.points.at<cv::Vec3f>(v, u) = cv::Vec3f(nan, nan, nan);  // uncovered: no return
        drawn.emplace_back(cv::Point(u, v), q + offset);
        continue;
      }
      const Eigen::Vector3d s = shake * q;
      out.points.at<cv::Vec3f>(v, u) = cv::Vec3f(static_cast<float>(s.x()),
                                                 static_cast<float>(s.y()),
                                                 static_cast<float>(s.z()));
    }
  }
  // The moved object's points where they project now, in front of what is there (its points
  // are nearer than the floor behind them).
  for (const auto& [from, q] : drawn) {
    const int u = static_cast<int>(std::lround(k.fx * q.x() / q.z() + k.cx));
    const int v = static_cast<int>(std::lround(k.fy * q.y() / q.z() + k.cy));
    for (int dv = 0; dv <= 1; ++dv) {  // 2 × 2 splats: the shift must not leave pinholes
      for (int du = 0; du <= 1; ++du) {
        if (u + du < 0 || v + dv < 0 || u + du >= frame.points.cols || v + dv >= frame.points.rows) {
          continue;
        }
        const Eigen::Vector3d s = shake * q;
        out.points.at<cv::Vec3f>(v + dv, u + du) = cv::Vec3f(
            static_cast<float>(s.x()), static_cast<float>(s.y()), static_cast<float>(s.z()));
        out.bgr.at<cv::Vec3b>(v + dv, u + du) = frame.bgr.at<cv::Vec3b>(from);
      }
    }
  }
  return out;
}

// Plays frames handed to it, for PerceivingSource.
class FramesSource : public sensing::FrameSource {
 public:
  explicit FramesSource(std::vector<sensing::RgbdFrame> frames) : frames_(std::move(frames)) {}
  std::string kind() const override { return "sequence"; }
  std::string name() const override { return "shaken milk carton"; }
  std::size_t frameCount() const override { return frames_.size(); }
  bool next(sensing::RgbdFrame& frame) override {
    if (next_ >= frames_.size()) {
      return false;
    }
    frame = frames_[next_++];
    return true;
  }
  void rewind() override { next_ = 0; }

 private:
  std::vector<sensing::RgbdFrame> frames_;
  std::size_t next_ = 0;
};

TEST_F(RealWorkspaceTest, AShakenCameraAndAMovedBottleKeepEveryObjectsOneAnchorOverEveryFrame) {
  fs::copy_file(dataFile("milk_cartoon_all_small_clorox.pcd"), root_ / "frame.pcd");
  const sensing::RgbdFrame original = readFrame(root_);
  // The detergent bottle's mask, from a perception of the still frame.
  sensing::RgbdFrame probe = original;
  WorkspaceTracker probe_tracker(defaults().segmentation.support);
  const PerceptionResult still =
      realPipeline(defaults().segmentation)->perceive(probe, &probe_tracker);
  cv::Mat detergent;
  for (const Segment& segment : still.segments) {
    if (segment.mask.at<std::uint8_t>(kDetergent) != 0) {
      cv::dilate(segment.mask, detergent, cv::Mat(), cv::Point(-1, -1), 2);
    }
  }
  ASSERT_FALSE(detergent.empty());
  // 40 frames, 0.25 s apart (so the workspace is re-estimated twice), each shaken by up to
  // ±5 mm and ±0.3°; the bottle slides 4 cm to the right over frames 15–25.
  std::mt19937 random(17);
  std::uniform_real_distribution<double> millimetres(-0.005, 0.005);
  std::uniform_real_distribution<double> degrees(-0.3, 0.3);
  std::vector<sensing::RgbdFrame> frames;
  for (int i = 0; i < 40; ++i) {
    Eigen::Isometry3d shake = Eigen::Isometry3d::Identity();
    shake.translation() = Eigen::Vector3d(millimetres(random), millimetres(random),
                                          millimetres(random));
    shake.linear() = (Eigen::AngleAxisd(degrees(random) * M_PI / 180, Eigen::Vector3d::UnitX()) *
                      Eigen::AngleAxisd(degrees(random) * M_PI / 180, Eigen::Vector3d::UnitY()))
                         .toRotationMatrix();
    const double slide = 0.04 * std::clamp((i - 15) / 10.0, 0.0, 1.0);
    frames.push_back(shaken(original, shake, detergent, Eigen::Vector3d(slide, 0.0, 0.0)));
    frames.back().time_s = 0.25 * i;
  }
  pipeline::PerceivingSource source(std::make_unique<FramesSource>(std::move(frames)),
                                    realPipeline(defaults().segmentation));
  anchoring::AnchoringSystem system(
      defaults().anchoring, pipeline::chooseMatcher("default", defaults().rule_matcher));
  pipeline::ReplayRunner runner(source, system);
  std::map<std::string, std::size_t> observed;  // anchor → frames it was observed in
  std::size_t acquires = 0;
  std::size_t frame_count = 0;
  while (!runner.finished()) {
    const std::shared_ptr<const pipeline::Snapshot> snapshot = runner.step();
    ++frame_count;
    EXPECT_EQ(snapshot->percepts.size(), 3u) << "frame " << snapshot->frame;
    for (const pipeline::PerceptOutcome& outcome : snapshot->percepts) {
      ++observed[outcome.anchor_id];
      acquires += outcome.action == anchoring::AnchoringAction::kAcquire ? 1 : 0;
    }
  }
  EXPECT_EQ(frame_count, 40u);
  EXPECT_EQ(acquires, 3u) << "3 objects, 0 spurious acquisitions";
  ASSERT_EQ(observed.size(), 3u);
  for (const auto& [anchor, frames_seen] : observed) {
    EXPECT_EQ(frames_seen, 40u) << anchor << " flickered";
  }
  EXPECT_EQ(source.workspace().replacements(), 0) << "the shaking did not move the support";
  EXPECT_GE(source.workspace().searches(), 2);
}

}  // namespace
}  // namespace anchorlab::perception

namespace anchorlab::perception {
namespace {

// The prism must not cut simulated objects: on every shipped scenario (every 40th frame, sd), the
// support found in the rendered frame holds every object point above it.
TEST(SimulatedWorkspaceTest, ThePrismFoundOnTheSimulatedTableHoldsEveryObjectPoint) {
  const SupportParams params = defaults().segmentation.support;
  const cloud::OrganizedPlaneFinder finder(defaults().segmentation);
  std::size_t object_points = 0;
  std::size_t cut = 0;
  std::size_t frames = 0;
  std::map<std::string, std::size_t> reasons;
  for (const std::string& name : sim::builtinScenarioNames()) {
    sim::Scenario scenario = sim::builtinScenario(name);
    scenario.camera_preset = "sd";
    const sim::ScenarioFrameSource source(scenario, std::nullopt);
    for (std::size_t index = 0; index < source.frameCount(); index += 40) {
      sensing::RgbdFrame frame;
      source.renderFrame(index, frame);
      const auto [up, tilt] = upOf(frame, params);
      const SupportSurface support = chooseSupport(finder.planes(frame, params), up, tilt, params);
      ASSERT_TRUE(support.hasPlane()) << name << " frame " << index;
      // The support is the table: the world's z = 0.
      EXPECT_NEAR(support.cameraHeight(), frame.camera_to_target.translation().z(), 0.01);
      ++frames;
      for (int v = 0; v < frame.points.rows; ++v) {
        for (int u = 0; u < frame.points.cols; ++u) {
          const cv::Vec3f& q = frame.points.at<cv::Vec3f>(v, u);
          if (frame.truth.instance.at<std::uint16_t>(v, u) == 0 || !std::isfinite(q[2])) {
            continue;
          }
          const Eigen::Vector3d p(q[0], q[1], q[2]);
          if (support.height(p) < params.min_height_m + 0.005) {
            continue;  // where it touches the table, which is cut by design
          }
          ++object_points;
          if (!support.contains(p)) {
            ++cut;
            const Eigen::Vector3d in_support = support.optical_to_support * p;
            ++reasons[p.norm() > support.max_distance_m       ? "beyond reach"
                      : in_support.z() > support.max_height_m ? "too high"
                                                              : "outside the hull"];
          }
        }
      }
    }
  }
  std::printf("%zu frames, %zu object points above the table, %zu outside the prism\n", frames,
              object_points, cut);
  for (const auto& [reason, count] : reasons) {
    std::printf("  %s: %zu\n", reason.c_str(), count);
  }
  EXPECT_GT(object_points, 100000u);
  EXPECT_EQ(cut, 0u);
}

}  // namespace
}  // namespace anchorlab::perception
