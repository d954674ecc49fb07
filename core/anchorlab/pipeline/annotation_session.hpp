#pragma once

#include <cstddef>
#include <cstdint>
#include <deque>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <anchorlab/anchoring/anchoring_system.hpp>
#include <anchorlab/learning/label_store.hpp>
#include <anchorlab/pipeline/snapshot.hpp>

namespace anchorlab::pipeline {

/// A person's acquire / re-acquire decisions (the paper's Fig. 3) and class labels. On the
/// newest frame, the frame's percepts and the system as it was before the frame are kept, so a
/// decision re-decides the frame — the chosen anchor re-acquired, or a new object acquired —
/// and can be undone. For the `kPastFrames` frames before it (of the last `kPastSeconds`), each
/// percept's best `kPastCandidates` anchors are kept with the similarities they had then, so a
/// decision about a frame seen a moment ago is stored with that frame's similarities. It does not
/// re-decide the anchors of the frames since; where it says a percept the system acquired as a new
/// anchor was an existing one, that correction applies from the next frame (applyCorrections:
/// the new anchor is merged into the chosen one). Every decision
/// goes to the label store in one transaction as it is made, so a killed process keeps all of
/// them.
///
/// Not thread-safe: the thread that runs the anchoring system only.
class AnnotationSession {
 public:
  /// Who annotates and in which session; written into every row.
  struct Params {
    std::string annotator = "anonymous";
    std::string session;
  };

  /// Labels and decisions of this session.
  struct Counts {
    std::size_t decisions = 0;
    std::size_t labels = 0;
    std::size_t matches = 0;
    std::size_t non_matches = 0;
    /// Class labels given ("this is a mug").
    std::size_t class_labels = 0;
  };

  /// What an undo or redo did.
  struct Change {
    /// The frame's new snapshot when the decision was of the newest frame (its anchoring action
    /// was reverted or re-applied); null when only its labels changed (the run has gone on).
    std::shared_ptr<const Snapshot> snapshot;
    /// False when there was nothing to undo or redo.
    bool done = false;
  };

  /// Frames before the newest whose candidates are kept for annotation: at most kPastFrames,
  /// and only those of the last kPastSeconds of stream time (100 s: 3000 frames at 30 Hz).
  static constexpr std::size_t kPastFrames = 3000;
  static constexpr double kPastSeconds = 100.0;
  /// Candidates kept per percept of such a frame (the window's number keys choose 1–9).
  static constexpr std::size_t kPastCandidates = 9;

  AnnotationSession(learning::LabelStore store, Params params);
  /// A session without a store: the labels of each decision are only kept (newestLabels()),
  /// for a node whose labels are stored where the person annotating runs (monitor mode).
  explicit AnnotationSession(Params params);

  /// Applies the corrections of decisions about earlier frames not applied yet: each anchor
  /// the system acquired for a percept a person said was another anchor is merged into that
  /// one (AnchoringSystem::mergeAnchor), when both still exist. Call before beforeFrame.
  /// Returns one line per correction applied ("cup-3 is cup-1 from frame 58 on").
  std::vector<std::string> applyCorrections(anchoring::AnchoringSystem& system);
  /// What the newest decision will correct from the next frame ("cup-3 is cup-1"), or empty.
  std::string pendingCorrection() const;
  /// Keeps `system` as it is before its next frame. Call before every frame.
  void beforeFrame(const anchoring::AnchoringSystem& system);
  /// The frame just processed: its percepts (in snapshot order), the system's automatic
  /// decision and its snapshot. Decisions from now on are about this frame.
  void afterFrame(std::vector<anchoring::Percept> percepts, anchoring::FrameDecision decision,
                  std::shared_ptr<const Snapshot> snapshot);

  /// Forgets the frame (a restart or a new source): earlier decisions keep their labels, and
  /// undoing them no longer touches the anchors.
  void clearFrame();
  /// Whether a frame can be annotated (one was processed after beforeFrame).
  bool hasFrame() const { return before_ && snapshot_; }
  /// Index of that frame.
  std::size_t frame() const;
  /// Whether `frame` can be annotated: the newest frame, or one of the kept frames before it.
  bool canAnnotate(std::size_t frame) const;

  /// The best `count` anchors for `percept_id` of the frame, as the system was before it, best
  /// score first; with `window_k_s`, only anchors last seen within [t − k, t]. Throws
  /// std::invalid_argument for an unknown percept or no frame.
  std::vector<anchoring::Candidate> candidates(const std::string& percept_id, std::size_t count,
                                               std::optional<double> window_k_s) const;
  /// As candidates(), for `frame`: the newest, or a kept earlier one (then at most
  /// kPastCandidates, as the system scored them at that frame). Throws std::invalid_argument
  /// for a frame not kept or an unknown percept.
  std::vector<anchoring::Candidate> candidatesAt(std::size_t frame, const std::string& percept_id,
                                                 std::size_t count,
                                                 std::optional<double> window_k_s) const;

  /// Decides `percept_id`: the pair with `chosen` labelled 1 and every other `shown` candidate
  /// 0 (`chosen` null: a new object, all 0; `chosen` must be among `shown`), stored in one
  /// transaction. Then `system` is put back to its state before the frame and the frame
  /// committed again: each annotated percept as annotated, the others as the matcher decided (a
  /// percept whose anchor an annotation took is acquired). Beliefs of anchors tracked in the
  /// frame stay. Returns the frame's new snapshot. Throws std::invalid_argument for a bad
  /// choice; InputError when the store cannot be written (nothing changes then).
  std::shared_ptr<const Snapshot> decide(anchoring::AnchoringSystem& system,
                                         const std::string& percept_id,
                                         const std::vector<anchoring::Candidate>& shown,
                                         const std::optional<std::string>& chosen, double k_s);
  /// Stores `label` (a percept's class, "this is a mug", of the newest frame or any frame
  /// still in the history) in one transaction, under this session's annotator and session,
  /// and returns its id. Class labels train the classifier; the anchors are not renamed. Undo
  /// and redo treat it like a decision. Throws std::logic_error for a session without a store,
  /// std::invalid_argument for a label the store refuses, InputError when the write fails.
  std::int64_t labelClass(learning::ClassLabel label);
  /// As decide(), for `frame`. The newest frame is re-decided (its snapshot returned); for an
  /// earlier kept frame the labels are stored, with that frame's time and similarities, and
  /// null is returned: the anchors of the frames since keep their decisions, but a percept
  /// the system acquired there as a new anchor and a person says was anchor A makes the new
  /// anchor A from the next frame on (pendingCorrection, applyCorrections). Undone before the
  /// next frame, the correction is dropped; after it, only the labels are removed.
  std::shared_ptr<const Snapshot> decideAt(anchoring::AnchoringSystem& system, std::size_t frame,
                                           const std::string& percept_id,
                                           const std::vector<anchoring::Candidate>& shown,
                                           const std::optional<std::string>& chosen, double k_s);
  /// Removes the newest decision's labels (or class label) from the store and, when it is of
  /// the newest frame, reverts its anchoring action.
  Change undo(anchoring::AnchoringSystem& system);
  /// Stores the newest undone decision again (a new decision id) and re-applies it.
  Change redo(anchoring::AnchoringSystem& system);
  bool canUndo() const { return !done_.empty(); }
  bool canRedo() const { return !undone_.empty(); }

  Counts counts() const;
  /// The labels of the newest decision made or redone; null when none is left.
  const learning::Decision* newestLabels() const;
  /// Whether the session writes to a label store.
  bool hasStore() const { return store_.has_value(); }
  /// For CSV import, export and merging; the session's own decisions are unaffected. Throws
  /// std::logic_error for a session without a store.
  const learning::LabelStore& store() const;
  learning::LabelStore& store();

 private:
  struct Made {
    std::int64_t decision_id = 0;
    std::size_t frame = 0;
    std::string percept_id;
    std::optional<std::string> chosen;
    learning::Decision labels;
    /// Set for a class label (then `labels` is empty and `decision_id` is its id).
    std::optional<learning::ClassLabel> class_label;
    /// For a decision about an earlier frame: the anchor acquired there to merge (first) into
    /// the chosen one (second) from the next frame, and whether that was done.
    std::optional<std::pair<std::string, std::string>> merge;
    bool merge_applied = false;
  };
  /// Stores `made` again (a redo) under a new id.
  void store(Made& made);

  /// What is kept of a frame before the newest: per percept, its best candidates then and
  /// when each candidate anchor had last been seen.
  struct PastFrame {
    std::size_t frame = 0;
    double time_s = 0.0;
    std::vector<std::string> percept_ids;
    std::vector<std::vector<anchoring::Candidate>> candidates;
    std::vector<std::vector<double>> last_seen_s;
    /// Per percept, the anchor it was given and whether it was acquired then.
    std::vector<std::string> anchor_ids;
    std::vector<bool> acquired;
  };

  std::size_t perceptIndex(const std::string& percept_id) const;
  const PastFrame* pastFrame(std::size_t frame) const;
  /// The newest frame's candidates, kept as a past frame once the next frame arrives.
  PastFrame keepFrame() const;
  /// Validates `chosen` against `shown`, stores the labels and records the decision.
  void record(std::size_t frame, double time_s, const std::string& percept_id,
              const std::vector<anchoring::Candidate>& shown,
              const std::optional<std::string>& chosen, double k_s);
  /// Puts `system` back before the frame and commits it with the current annotations.
  std::shared_ptr<const Snapshot> recommit(anchoring::AnchoringSystem& system) const;

  std::optional<learning::LabelStore> store_;
  Params params_;
  std::optional<anchoring::AnchoringSystem> next_before_;
  std::optional<anchoring::AnchoringSystem> before_;
  std::vector<anchoring::Percept> percepts_;
  anchoring::FrameDecision automatic_;
  std::shared_ptr<const Snapshot> snapshot_;
  /// Earlier frames, oldest first, at most kPastFrames of the last kPastSeconds.
  std::deque<PastFrame> past_;
  /// Decisions made (newest last) and undone (newest undone last).
  std::vector<Made> done_;
  std::vector<Made> undone_;
};

}  // namespace anchorlab::pipeline
