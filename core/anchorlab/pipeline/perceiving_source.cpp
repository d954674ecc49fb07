#include <chrono>
#include <cstdio>

#include <anchorlab/common/error.hpp>
#include <anchorlab/common/stopwatch.hpp>
#include <anchorlab/perception/segmentation_quality.hpp>
#include <anchorlab/pipeline/perceiving_source.hpp>
#include <anchorlab/pipeline/prefetching_frame_source.hpp>

namespace anchorlab::pipeline {
namespace {

// Recorded and simulated frames are read one ahead, so that reading or rendering frame t + 1
// overlaps the perception, anchoring and reasoning of frame t. A live source is not: it has its
// own thread and hands out the newest frame when asked.
std::unique_ptr<sensing::FrameSource> readAhead(std::unique_ptr<sensing::FrameSource> frames) {
  if (frames->kind() == "ros") {
    return frames;
  }
  return std::make_unique<PrefetchingFrameSource>(std::move(frames));
}

}  // namespace

PerceivingSource::PerceivingSource(std::unique_ptr<sensing::FrameSource> frames,
                                   std::shared_ptr<const perception::PerceptionPipeline> perception,
                                   WarningSink sink)
    : frames_(readAhead(std::move(frames))),
      perception_(std::move(perception)),
      truth_ids_(frames_->truthIds()),
      sink_(std::move(sink)),
      workspace_(perception_->workspaceFinding().params) {}

bool PerceivingSource::next(PerceptFrame& frame) {
  sensing::RgbdFrame rgbd;
  const auto start = std::chrono::steady_clock::now();
  const bool more = frames_->next(rgbd);
  // Read ahead, the stage's cost is the reading thread's time, not the wait here.
  const auto* ahead = dynamic_cast<const PrefetchingFrameSource*>(frames_.get());
  const double source_ms = ahead != nullptr ? ahead->lastReadMs() : msSince(start);
  std::vector<std::string> warnings = frames_->warnings();
  if (more) {
    perception::PerceptionResult result;
    try {
      result = perception_->perceive(rgbd, &workspace_);
    } catch (const InputError& e) {
      char time[32];
      std::snprintf(time, sizeof time, "%.3f", rgbd.time_s);
      result.warnings.push_back(frames_->name() + ": frame at " + time + " s: " + e.what());
    }
    warnings.insert(warnings.end(), result.warnings.begin(), result.warnings.end());
    frame.time_s = rgbd.time_s;
    frame.percepts = result.percepts;
    frame.truth_holders = rgbd.truth.holders;
    frame.truth_visibility.clear();
    for (std::size_t i = 0; i < rgbd.truth.object_ids.size(); ++i) {
      frame.truth_visibility[rgbd.truth.object_ids[i]] =
          i < rgbd.truth.visible_fraction.size() ? rgbd.truth.visible_fraction[i] : 0.0;
    }
    frame.truth_regions.clear();
    frame.truth_merged.clear();
    if (truth_detail_ && !rgbd.truth.empty() && !rgbd.truth.instance.empty()) {
      frame.truth_regions = truthRegions(rgbd.truth.instance, rgbd.points, rgbd.camera_to_target,
                                         rgbd.truth.object_ids);
      for (std::size_t i = 0; i < result.percepts.size() && i < result.segments.size(); ++i) {
        for (const int object : perception::coveredObjects(rgbd.truth, result.segments[i])) {
          frame.truth_merged[result.percepts[i].id].push_back(
              rgbd.truth.object_ids[static_cast<std::size_t>(object)]);
        }
      }
    }
    frame.skipped_frames = frames_->skippedFrames();
    frame.workspace.reset();
    if (result.support) {
      frame.workspace = std::make_shared<const WorkspacePrism>(
          makeWorkspacePrism(*result.support, rgbd.camera_to_target));
    }
    frame.stage_ms = {{frames_->kind() == "scenario" ? "render" : "read", source_ms}};
    frame.stage_ms.insert(frame.stage_ms.end(), result.stage_ms.begin(), result.stage_ms.end());
    frame.view.reset();
    if (frame_views_) {
      auto view = std::make_shared<FrameView>(makeFrameView(rgbd));
      view->workspace = frame.workspace;
      for (std::size_t i = 0; i < result.percepts.size(); ++i) {
        addOutline(*view, result.percepts[i].id,
                   i < result.segments.size() ? result.segments[i].mask : cv::Mat());
      }
      frame.view = std::move(view);
    }
    last_frame_ = std::move(rgbd);
    last_result_ = std::move(result);
  }
  if (sink_) {
    for (const std::string& warning : warnings) {
      sink_(warning);
    }
  }
  return more;
}

bool PerceivingSource::setClassifier(std::shared_ptr<const classification::Classifier> classifier) {
  // A new pipeline rather than a changed one: the old one may be shared with another source.
  perception_ = std::make_shared<const perception::PerceptionPipeline>(
      perception_->withClassifier(std::move(classifier)));
  return true;
}

}  // namespace anchorlab::pipeline
