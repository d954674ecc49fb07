#pragma once

#include <cstdint>
#include <optional>
#include <vector>

#include <anchorlab/classification/labelled_segment.hpp>
#include <anchorlab/common/progress.hpp>
#include <anchorlab/perception/attribute_extractor.hpp>
#include <anchorlab/perception/segmenter.hpp>
#include <anchorlab/sim/scenario.hpp>

namespace anchorlab::classification {

/// Which objects of a simulated frame become labelled segments.
struct SimulatedSegmentParams {
  /// An object counts when at least this fraction of its silhouette is visible…
  double min_visible_fraction = 0.3;
  /// …and at least this many of its pixels (the organized segmentation's minimum cluster is
  /// about 150 points in qHD).
  int min_pixels = 100;
  /// Every n-th frame only: consecutive frames are nearly the same picture.
  int frame_stride = 5;
  /// Attribute extraction over the rendered, noisy points and pixels.
  perception::AttributeExtractor::Params attributes;
  /// Where the masks come from: null for the objects' true visible pixels, else the segments
  /// this segmenter finds (each labelled with the class of the object most of its pixels
  /// show), so a classifier learns the masks it will see at run time. Not owned.
  const perception::Segmenter* segmenter = nullptr;
};

/// Labelled segments of a simulated scenario: every `frame_stride`-th frame is rendered with
/// the Kinect2 model, and each object visible enough becomes a segment whose mask is its true
/// visible pixels (or the segmenter's segment of it), whose attributes come from the attribute
/// extractor (world frame, z up) and whose label is its class. `seed` overrides the scenario's.
/// `progress` (may be null) is told the fraction of frames done and polled for cancellation (throws
/// Cancelled).
std::vector<LabelledSegment> simulatedSegments(const sim::Scenario& scenario,
                                               const SimulatedSegmentParams& params,
                                               std::optional<std::uint64_t> seed = std::nullopt,
                                               Progress* progress = nullptr);

}  // namespace anchorlab::classification
