#include <chrono>
#include <numeric>

#include <anchorlab/common/stopwatch.hpp>
#include <anchorlab/perception/perception_pipeline.hpp>
#include <anchorlab/perception/segmentation_quality.hpp>

namespace anchorlab::perception {
namespace {

using Clock = std::chrono::steady_clock;

}  // namespace

double PerceptionResult::totalMs() const {
  return std::accumulate(stage_ms.begin(), stage_ms.end(), 0.0,
                         [](double sum, const auto& stage) { return sum + stage.second; });
}

PerceptionPipeline::PerceptionPipeline(std::shared_ptr<const Segmenter> segmenter,
                                       AttributeExtractor::Params attributes,
                                       std::shared_ptr<const classification::Classifier> classifier,
                                       WorkspaceFinding workspace)
    : segmenter_(std::move(segmenter)),
      extractor_(attributes),
      classifier_(std::move(classifier)),
      workspace_(std::move(workspace)) {}

bool PerceptionPipeline::findsWorkspace(const sensing::RgbdFrame& frame) const {
  const std::string& mode = workspace_.params.mode;
  return workspace_.finder && mode != "never" &&
         (mode == "always" || frame.target_frame != workspace_.box_frame);
}

PerceptionResult PerceptionPipeline::perceive(sensing::RgbdFrame& frame,
                                              WorkspaceTracker* tracker) const {
  if (tracker == nullptr || !findsWorkspace(frame)) {
    return perceive(frame);
  }
  const Clock::time_point start = Clock::now();
  std::shared_ptr<const SupportSurface> support =
      std::make_shared<const SupportSurface>(tracker->update(frame, *workspace_.finder));
  const double workspace_ms = msSince(start);
  if (!hasCameraPose(frame) && support->hasPlane()) {
    frame.camera_to_target = support->optical_to_support;
    frame.target_frame = "table";
  }
  PerceptionResult result = perceiveSegmentation(frame, segmenter_->segmentWithin(frame, *support));
  result.stage_ms.insert(result.stage_ms.begin(), {"workspace", workspace_ms});
  result.support = std::move(support);
  return result;
}

PerceptionResult PerceptionPipeline::perceive(const sensing::RgbdFrame& frame) const {
  return perceiveSegmentation(frame, segmenter_->segment(frame));
}

PerceptionResult PerceptionPipeline::perceiveSegmentation(const sensing::RgbdFrame& frame,
                                                          SegmentationResult segmentation) const {
  PerceptionResult result;
  result.stage_ms = std::move(segmentation.stage_ms);
  result.plane_inliers = std::move(segmentation.plane_inliers);
  if (!segmentation.warning.empty()) {
    result.warnings.push_back(segmentation.warning);
  }

  Clock::time_point start = Clock::now();
  for (Segment& segment : segmentation.segments) {
    anchoring::Percept percept;
    if (!extractor_.extract(frame.bgr, frame.points, segment.mask, frame.camera_to_target,
                            percept)) {
      continue;  // too few points with a return for a reliable position and size
    }
    percept.id = "p" + std::to_string(result.percepts.size());
    percept.time_s = frame.time_s;
    if (!frame.truth.empty()) {
      const int object = majorityObject(frame.truth, segment);
      if (object >= 0) {
        percept.truth_id = frame.truth.object_ids[static_cast<std::size_t>(object)];
      }
    }
    result.percepts.push_back(std::move(percept));
    result.segments.push_back(std::move(segment));
  }
  result.stage_ms.emplace_back("attributes", msSince(start));

  start = Clock::now();
  for (std::size_t i = 0; i < result.percepts.size(); ++i) {
    classify(frame, result.segments[i], result.percepts[i], result.warnings);
  }
  result.stage_ms.emplace_back("classification", msSince(start));
  return result;
}

PerceptionPipeline PerceptionPipeline::withClassifier(
    std::shared_ptr<const classification::Classifier> classifier) const {
  PerceptionPipeline copy = *this;
  copy.classifier_ = std::move(classifier);
  return copy;
}

void PerceptionPipeline::classify(const sensing::RgbdFrame& frame, const Segment& segment,
                                  anchoring::Percept& percept,
                                  std::vector<std::string>& warnings) const {
  percept.class_label = kUnclassifiedLabel;
  percept.class_confidence = 0.0;
  if (!classifier_) {
    return;
  }
  classification::ClassifierInput input;
  input.bgr_patch = frame.bgr(segment.box);
  input.mask_patch = segment.mask(segment.box);
  input.attributes = &percept;
  classification::ClassDistribution distribution;
  try {
    distribution = classifier_->classify(input);
  } catch (const std::exception& e) {
    warnings.push_back("classifier " + classifier_->describe() + ": " + e.what());
    return;
  }
  for (const auto& [label, probability] : distribution) {
    if (probability > percept.class_confidence) {
      percept.class_label = label;
      percept.class_confidence = probability;
    }
  }
  percept.class_distribution = std::move(distribution);
}

}  // namespace anchorlab::perception
