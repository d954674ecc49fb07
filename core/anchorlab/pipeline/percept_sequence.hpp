#pragma once

#include <istream>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include <anchorlab/anchoring/percept.hpp>
#include <anchorlab/pipeline/frame_view.hpp>
#include <anchorlab/pipeline/truth_region.hpp>

namespace anchorlab::pipeline {

/// The percepts of one frame.
struct PerceptFrame {
  double time_s = 0.0;
  std::vector<anchoring::Percept> percepts;
  /// Where the input knows it (the simulator): objects inside a cup or carried in a hand,
  /// object id → the cup's or hand's id.
  std::map<std::string, std::string> truth_holders;
  /// Where the input knows it (the simulator): every object in the scene with the fraction of
  /// its silhouette in view (visible pixels / pixels of its unoccluded silhouette, 0 hidden,
  /// 1 fully in view), object id → fraction. Empty without ground truth.
  std::map<std::string, double> truth_visibility;
  /// Where the input knows it (the simulator) and PerceptSource::setTruthDetail is on: the image
  /// box and centre of every object with a visible pixel, object id → region. Empty otherwise.
  std::map<std::string, TruthRegion> truth_regions;
  /// Where the input knows it (the simulator, perceived by segmentation) and
  /// PerceptSource::setTruthDetail is on: percept id → the
  /// other ground-truth objects its segment also covers (≥ 10 % of its pixels each; see
  /// perception::coveredObjects), for percepts of merged segments only. Oracle masks never merge.
  std::map<std::string, std::vector<std::string>> truth_merged;
  /// The images, cloud and outlines of the frame, when the source was asked for them
  /// (PerceptSource::setFrameViews); null otherwise.
  std::shared_ptr<const FrameView> view;
  /// Frames the live source skipped up to this one, being behind (FrameSource::skippedFrames).
  std::size_t skipped_frames = 0;
  /// The workspace found from the data for this frame (perception searched for the support);
  /// null otherwise.
  std::shared_ptr<const WorkspacePrism> workspace;
  /// Milliseconds per stage of making the percepts (render, segmentation, …), in stage order.
  std::vector<std::pair<std::string, double>> stage_ms;
};

/// A recorded sequence of percept frames (the `--percepts FILE.jsonl` input).
struct PerceptSequence {
  /// Path or name of the input, for messages and the report.
  std::string source;
  std::vector<PerceptFrame> frames;
  /// Every ground-truth id that occurs in the sequence, sorted.
  std::vector<std::string> truth_ids;
};

/// Parses a percept sequence in JSON Lines (schema resources/schemas/percepts.schema.json): one
/// frame a line, times strictly increasing, blank lines and lines starting with '#' skipped.
/// Throws InputError "SOURCE:LINE: FIELD: problem" for the first malformed line.
PerceptSequence readPerceptSequence(std::istream& in, const std::string& source);

/// Reads the file at `path`; throws InputError when it cannot be opened or is malformed.
PerceptSequence readPerceptSequenceFile(const std::string& path);

}  // namespace anchorlab::pipeline
