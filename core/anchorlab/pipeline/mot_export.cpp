#include <algorithm>
#include <cmath>
#include <cstdio>

#include <anchorlab/pipeline/mot_export.hpp>
#include <anchorlab/pipeline/snapshot.hpp>

namespace anchorlab::pipeline {
namespace {

// One MOTChallenge line; a non-finite position is written as MOTChallenge's -1 for "none".
std::string motLine(std::size_t frame, std::size_t id, const cv::Rect* box,
                    const Eigen::Vector3d* position) {
  char line[192];
  const bool placed = position != nullptr && position->allFinite();
  std::snprintf(line, sizeof line, "%zu,%zu,%d,%d,%d,%d,1,%.4f,%.4f,%.4f\n", frame, id,
                box ? box->x : -1, box ? box->y : -1, box ? box->width : -1, box ? box->height : -1,
                placed ? position->x() : -1.0, placed ? position->y() : -1.0,
                placed ? position->z() : -1.0);
  return line;
}

}  // namespace

MotExport::MotExport(std::vector<std::string> truth_ids, TrackingMetrics::Params truth)
    : truth_ids_(std::move(truth_ids)), rule_(truth) {}

void MotExport::addFrame(const Snapshot& snapshot) {
  const std::size_t frame = snapshot.frame + 1;
  std::vector<TrackHypothesis> hypotheses;
  for (std::size_t i = 0; i < snapshot.percepts.size(); ++i) {
    const PerceptOutcome& percept = snapshot.percepts[i];
    hypotheses.push_back({percept.anchor_id, percept.truth_id});
    if (percept.anchor_id.empty()) {
      continue;
    }
    const auto [number, added] =
        track_numbers_.emplace(percept.anchor_id, track_numbers_.size() + 1);
    if (added) {
      tracks_in_order_.push_back(percept.anchor_id);
    }
    // Outlines are in percept order; an empty box is a percept without a mask.
    const cv::Rect* box = nullptr;
    if (snapshot.view && i < snapshot.view->outlines.size() &&
        snapshot.view->outlines[i].percept_id == percept.percept_id &&
        !snapshot.view->outlines[i].box.empty()) {
      box = &snapshot.view->outlines[i].box;
    }
    const auto anchor =
        std::find_if(snapshot.anchors.begin(), snapshot.anchors.end(),
                     [&](const AnchorSummary& a) { return a.id == percept.anchor_id; });
    hypotheses_ += motLine(frame, number->second, box,
                           anchor != snapshot.anchors.end() ? &anchor->position_m : nullptr);
  }
  for (const std::string& object : rule_.groundTruthOf(snapshot.truth_visibility, hypotheses)) {
    const auto index = std::lower_bound(truth_ids_.begin(), truth_ids_.end(), object);
    if (index == truth_ids_.end() || *index != object) {
      continue;  // not one of the input's declared objects; cannot be numbered
    }
    const auto region = snapshot.truth_regions.find(object);
    const bool known = region != snapshot.truth_regions.end();
    truth_ +=
        motLine(frame, static_cast<std::size_t>(index - truth_ids_.begin()) + 1,
                known ? &region->second.box : nullptr, known ? &region->second.centre_m : nullptr);
  }
}

std::string MotExport::trackIds() const {
  std::string csv = "id,anchor\n";
  for (std::size_t i = 0; i < tracks_in_order_.size(); ++i) {
    csv += std::to_string(i + 1) + "," + tracks_in_order_[i] + "\n";
  }
  return csv;
}

std::string MotExport::truthIds() const {
  std::string csv = "id,object\n";
  for (std::size_t i = 0; i < truth_ids_.size(); ++i) {
    csv += std::to_string(i + 1) + "," + truth_ids_[i] + "\n";
  }
  return csv;
}

}  // namespace anchorlab::pipeline
