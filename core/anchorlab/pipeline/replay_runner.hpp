#pragma once

#include <cstddef>
#include <memory>
#include <optional>
#include <set>
#include <string>
#include <vector>

#include <anchorlab/anchoring/anchoring_system.hpp>
#include <anchorlab/pipeline/percept_source.hpp>
#include <anchorlab/pipeline/reasoner.hpp>
#include <anchorlab/pipeline/snapshot.hpp>

namespace anchorlab::pipeline {

/// Plays a percept source through an anchoring system, and a reasoner when one is set, one
/// frame at a time: percepts → acquire / re-acquire → the reasoner's step → track. Used by
/// `anchorlab run` and by the GUI's worker thread. Not thread-safe; the owner's thread only.
/// It reads one frame ahead, so it knows the next frame's time for pacing.
class ReplayRunner {
 public:
  /// Both must outlive the runner. Reads the source's first frame.
  ReplayRunner(PerceptSource& source, anchoring::AnchoringSystem& system);
  /// A runner without a source, for live input (`anchorlab ros`): the owner hands each frame to
  /// process() as it arrives, so no frame waits for the next one to be read ahead.
  explicit ReplayRunner(anchoring::AnchoringSystem& system);

  /// True once every frame was processed.
  bool finished() const { return !ahead_.has_value(); }
  /// Index of the next frame to process.
  std::size_t nextFrame() const { return processed_; }
  /// Stream time of the next frame (the last frame's time when finished).
  double nextTime() const { return ahead_ ? ahead_->time_s : last_time_s_; }
  /// Processes the next frame and returns its snapshot. Must not be called when finished().
  std::shared_ptr<const Snapshot> step();
  /// Processes `frame` (the live runner's way in; `frame_total` for the snapshot).
  std::shared_ptr<const Snapshot> process(PerceptFrame frame, std::size_t frame_total = 0);

  /// The percepts of the frame the last step() processed, and the system's decision on them
  /// (before the reasoner's track); empty before the first step.
  const PerceptFrame& lastFrame() const { return last_frame_; }
  const anchoring::FrameDecision& lastDecision() const { return last_decision_; }

  /// Couples `reasoner` (may be null: anchoring alone) from the next frame on.
  void setReasoner(std::shared_ptr<Reasoner> reasoner);
  /// The reasoner in use; null without one or after a model error disabled it.
  const Reasoner* reasoner() const { return reasoner_.get(); }

 private:
  void readAhead();
  /// Steps the reasoner and tracks the anchors it believes in; returns a track event for each
  /// anchor whose tracking starts. A model error disables the reasoner with a warning.
  std::vector<anchoring::AnchoringEvent> reason(std::size_t frame, double time_s,
                                                std::vector<std::string>& warnings);

  /// Null for a live runner.
  PerceptSource* source_ = nullptr;
  anchoring::AnchoringSystem& system_;
  std::optional<PerceptFrame> ahead_;
  PerceptFrame last_frame_;
  anchoring::FrameDecision last_decision_;
  std::size_t processed_ = 0;
  double last_time_s_ = 0.0;
  std::shared_ptr<Reasoner> reasoner_;
  std::string reasoner_status_ = "none";
  /// Anchors tracked after the previous frame.
  std::set<std::string> tracked_;
};

}  // namespace anchorlab::pipeline
