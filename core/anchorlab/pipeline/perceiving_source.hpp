#pragma once

#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <anchorlab/perception/perception_pipeline.hpp>
#include <anchorlab/pipeline/percept_source.hpp>
#include <anchorlab/sensing/frame_source.hpp>

namespace anchorlab::pipeline {

/// Percepts by perception: every frame of an RGB-D source (the simulator, a recorded sequence,
/// a bag) goes through the perception pipeline (segmentation, attributes, classification).
/// Frames of recorded and simulated sources are read one ahead on a thread of their own
/// (PrefetchingFrameSource), so the next frame is rendered while this one is perceived.
class PerceivingSource : public PerceptSource {
 public:
  /// Receives each warning (a skipped file, a frame perception rejected) as it happens.
  using WarningSink = std::function<void(const std::string&)>;

  PerceivingSource(std::unique_ptr<sensing::FrameSource> frames,
                   std::shared_ptr<const perception::PerceptionPipeline> perception,
                   WarningSink sink = {});

  std::string kind() const override { return frames_->kind(); }
  std::string perception() const override { return perception_->segmenter().name(); }
  std::string name() const override { return frames_->name(); }
  std::size_t frameCount() const override { return frames_->frameCount(); }
  const std::vector<std::string>& truthIds() const override { return truth_ids_; }
  /// Perceives the next frame. A frame the segmenter rejects (images that disagree) gives an
  /// empty percept list and a warning, and the stream goes on.
  bool next(PerceptFrame& frame) override;
  void rewind() override {
    frames_->rewind();
    workspace_.reset();
  }
  void setFrameViews(bool on) override { frame_views_ = on; }
  void setTruthDetail(bool on) override { truth_detail_ = on; }
  bool setClassifier(std::shared_ptr<const classification::Classifier> classifier) override;

  /// The frame and what perception made of it at the last next(); null before the first.
  const sensing::RgbdFrame* lastFrame() const { return last_frame_ ? &*last_frame_ : nullptr; }
  const perception::PerceptionResult* lastResult() const {
    return last_result_ ? &*last_result_ : nullptr;
  }
  /// The workspace this stream found from its data (README "The workspace").
  const perception::WorkspaceTracker& workspace() const { return workspace_; }

 private:
  std::unique_ptr<sensing::FrameSource> frames_;
  std::shared_ptr<const perception::PerceptionPipeline> perception_;
  std::vector<std::string> truth_ids_;
  std::optional<sensing::RgbdFrame> last_frame_;
  std::optional<perception::PerceptionResult> last_result_;

  WarningSink sink_;
  perception::WorkspaceTracker workspace_;
  bool frame_views_ = false;
  bool truth_detail_ = false;
};

}  // namespace anchorlab::pipeline
