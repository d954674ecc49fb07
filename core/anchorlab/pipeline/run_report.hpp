#pragma once

#include <map>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include <anchorlab/pipeline/hidden_object_log.hpp>
#include <anchorlab/pipeline/percept_source.hpp>
#include <anchorlab/pipeline/snapshot.hpp>
#include <anchorlab/pipeline/tracking_metrics.hpp>

namespace anchorlab::pipeline {

/// Counts over a whole run, also printed by `anchorlab run`.
struct RunSummary {
  std::size_t frames = 0;
  std::size_t percepts = 0;
  std::size_t anchors = 0;
  std::size_t acquires = 0;
  std::size_t reacquires = 0;
  /// With ground truth: objects, and how often an object's anchor changed between two frames
  /// in which it was seen (identity switches), and objects that got more than one anchor.
  std::size_t truth_objects = 0;
  std::size_t identity_switches = 0;
  std::size_t fragmented_objects = 0;
  /// With ground truth: percepts whose anchor is their object's own anchor, the one it was
  /// given most often.
  std::size_t consistent_percepts = 0;
  /// With ground truth: an object seen again after at least one frame unseen, under the anchor
  /// it had when last seen (re-acquired) or under another one (not re-acquired).
  std::size_t reacquired_after_unseen = 0;
  std::size_t not_reacquired_after_unseen = 0;
  /// With ground truth: acquisitions of a new anchor for an object that already had one.
  std::size_t spurious_acquisitions = 0;
  /// Tracking spells started (the reasoner took over an anchor no longer observed).
  std::size_t tracks = 0;
  /// Frames a live source skipped because the run was behind it (it takes the newest).
  std::size_t skipped_frames = 0;
  /// The workspace found from the data (perception::describeSupport of the last frame's), and
  /// how many distinct estimates the run used; empty and 0 when none was searched.
  std::string workspace;
  std::size_t workspace_estimates = 0;
  /// With ground truth of containment: every spell of an object hidden in a cup or hand.
  std::vector<HiddenSpell> hidden_spells;
  /// With ground truth: the standard multi-object-tracking figures (CLEAR-MOT, IDF1).
  std::optional<TrackingResult> tracking;
};

/// Builds the run report (schema resources/schemas/run-report.schema.json) frame by frame.
class RunReportBuilder {
 public:
  /// Describes the input by `source`'s kind, name, frame count and truth ids; scores tracking
  /// with `tracking` when the input has ground truth.
  explicit RunReportBuilder(const PerceptSource& source, TrackingMetrics::Params tracking = {});

  void addFrame(const Snapshot& snapshot);
  /// The summary of the frames added so far.
  RunSummary summary() const;
  /// The finished report.
  nlohmann::json report() const;
  /// The report's "queries" (`anchorlab run --query`): goal, time and answers each.
  void setQueries(nlohmann::json queries) { queries_ = std::move(queries); }

 private:
  std::string input_kind_;
  std::string input_perception_;
  std::string input_name_;
  std::size_t input_frames_ = 0;
  std::vector<std::string> truth_ids_;
  std::string matcher_;
  std::string reasoner_ = "none";
  nlohmann::json queries_ = nlohmann::json::array();
  HiddenObjectLog hidden_;
  TrackingMetrics tracking_;
  nlohmann::json frames_ = nlohmann::json::array();
  nlohmann::json events_ = nlohmann::json::array();
  RunSummary summary_;
  std::shared_ptr<const WorkspacePrism> workspace_;
  std::map<std::string, std::string> last_anchor_of_truth_;
  std::map<std::string, std::map<std::string, std::size_t>> anchor_counts_of_truth_;
  std::map<std::string, std::size_t> last_frame_of_truth_;
};

/// One line: "N frames, N percepts, N anchors (N acquire, N re-acquire)[, truth: ...]", then
/// with ground truth "tracking: MOTA …, IDF1 …, …" and a line per hidden spell.
std::string formatSummary(const RunSummary& summary);

/// One line: "tracking: MOTA 0.981, IDF1 0.994 (IDP …, IDR …), N ID switches, N fragmentations,
/// N misses, N false positives of N ground-truth detections; N mostly tracked, N mostly lost of
/// N objects".
std::string formatTracking(const TrackingResult& result);

}  // namespace anchorlab::pipeline
