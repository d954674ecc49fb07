#pragma once

#include <cstddef>
#include <map>
#include <string>
#include <vector>

#include <anchorlab/pipeline/tracking_metrics.hpp>

namespace anchorlab::pipeline {

struct Snapshot;

/// A run in MOTChallenge text format, so that py-motmetrics or TrackEval can score it: one
/// line per detection, `frame,id,bb_left,bb_top,bb_width,bb_height,conf,x,y,z`, frames from 1
/// (the report's frame + 1). Boxes are in pixels, -1 each when unknown; x, y, z are in the
/// target frame (the world for the simulator), metres, -1 each when unknown.
class MotExport {
 public:
  /// `truth_ids` are the input's ground-truth objects, sorted (PerceptSource::truthIds); an
  /// object's MOT id is its index + 1. `truth` decides which objects are ground truth in a frame.
  explicit MotExport(std::vector<std::string> truth_ids, TrackingMetrics::Params truth = {});

  /// Adds one frame: a hypothesis line per percept (its anchor, observed in the frame) and a
  /// truth line per object that counts as ground truth.
  void addFrame(const Snapshot& snapshot);

  /// The hypotheses: anchors numbered 1, 2, … in the order they are first given a percept.
  /// Box: the percept's outline box when the snapshot has a view; position: the anchor's.
  const std::string& hypotheses() const { return hypotheses_; }
  /// The ground truth: box and centre of the object's visible pixels where the input knows
  /// them (Snapshot::truth_regions).
  const std::string& truth() const { return truth_; }
  /// The hypotheses' numbering, CSV with the header `id,anchor`, one line per anchor in number
  /// order.
  std::string trackIds() const;
  /// The ground truth's numbering, CSV with the header `id,object`.
  std::string truthIds() const;

 private:
  std::vector<std::string> truth_ids_;
  TrackingMetrics rule_;
  std::map<std::string, std::size_t> track_numbers_;
  std::vector<std::string> tracks_in_order_;
  std::string hypotheses_;
  std::string truth_;
};

}  // namespace anchorlab::pipeline
