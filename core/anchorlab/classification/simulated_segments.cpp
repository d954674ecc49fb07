#include <stdexcept>

#include <opencv2/core.hpp>

#include <anchorlab/classification/segment_patch.hpp>
#include <anchorlab/classification/simulated_segments.hpp>
#include <anchorlab/perception/segmentation_quality.hpp>
#include <anchorlab/sim/scenario_frame_source.hpp>

namespace anchorlab::classification {

std::vector<LabelledSegment> simulatedSegments(const sim::Scenario& scenario,
                                               const SimulatedSegmentParams& params,
                                               std::optional<std::uint64_t> seed,
                                               Progress* progress) {
  if (params.frame_stride < 1) {
    throw std::invalid_argument("frame stride must be at least 1");
  }
  const sim::ScenarioFrameSource source(scenario, seed);
  const perception::AttributeExtractor extractor(params.attributes);
  std::vector<LabelledSegment> segments;
  sensing::RgbdFrame frame;
  const std::size_t frames = source.frameCount();
  const auto stride = static_cast<std::size_t>(params.frame_stride);
  for (std::size_t index = 0; index < frames; index += stride) {
    if (progress) {
      if (progress->cancelled()) {
        throw Cancelled();
      }
      progress->report(static_cast<double>(index) / frames, "rendering simulated segments");
    }
    source.renderFrame(index, frame);
    const sensing::FrameTruth& truth = frame.truth;
    // (object index, mask) of every segment to label.
    std::vector<std::pair<std::size_t, cv::Mat>> masks;
    if (params.segmenter) {
      for (const perception::Segment& found : params.segmenter->segment(frame).segments) {
        const int object = perception::majorityObject(truth, found);
        if (object >= 0) {
          masks.emplace_back(static_cast<std::size_t>(object), found.mask);
        }
      }
    } else {
      for (std::size_t i = 0; i < truth.object_ids.size(); ++i) {
        masks.emplace_back(i, truth.instance == static_cast<int>(i + 1));
      }
    }
    for (const auto& [i, mask] : masks) {
      if (truth.visible_fraction[i] < params.min_visible_fraction ||
          cv::countNonZero(mask) < params.min_pixels) {
        continue;
      }
      LabelledSegment segment;
      segment.attributes.time_s = frame.time_s;
      segment.attributes.truth_id = truth.object_ids[i];
      if (!extractor.extract(frame.bgr, frame.points, mask, frame.camera_to_target,
                             segment.attributes)) {
        continue;
      }
      const SegmentPatch patch = cutSegmentPatch(frame.bgr, mask);
      segment.bgr_patch = patch.bgr;
      segment.mask_patch = patch.mask;
      segment.label = truth.class_labels[i];
      segment.source =
          source.name() + " frame " + std::to_string(index) + " " + truth.object_ids[i];
      segments.push_back(std::move(segment));
    }
  }
  if (progress) {
    progress->report(1.0, "rendering simulated segments");
  }
  return segments;
}

}  // namespace anchorlab::classification
