#pragma once

#include <cstdint>
#include <optional>

#include <anchorlab/pipeline/percept_source.hpp>
#include <anchorlab/sim/oracle_segmenter.hpp>
#include <anchorlab/sim/renderer.hpp>
#include <anchorlab/sim/scenario_player.hpp>

namespace anchorlab::pipeline {

/// Percepts from the simulator: each frame of a scenario is rendered with the Kinect2 model
/// (sim::Renderer) and segmented by ground truth (sim::OracleSegmenter), whose attributes come
/// from the real attribute extractor. Object positions are in the world frame.
class ScenarioSource : public PerceptSource {
 public:
  /// `seed` overrides the scenario's (shuffles, jitter, sensor noise, class confusions).
  /// Throws InputError for an inconsistent timeline.
  ScenarioSource(sim::Scenario scenario, std::optional<std::uint64_t> seed,
                 sim::OracleSegmenter::Params oracle);

  std::string kind() const override { return "scenario"; }
  std::string perception() const override { return "oracle"; }
  std::string name() const override { return player_.scenario().source; }
  std::size_t frameCount() const override { return player_.frameCount(); }
  const std::vector<std::string>& truthIds() const override { return truth_ids_; }
  bool next(PerceptFrame& frame) override;
  void rewind() override { next_ = 0; }
  void setFrameViews(bool on) override { frame_views_ = on; }
  void setTruthDetail(bool on) override { truth_detail_ = on; }

  const sim::ScenarioPlayer& player() const { return player_; }
  /// The frame rendered by the last next(), for views and recorders; null before the first.
  const sim::RenderedFrame* lastRender() const { return last_render_ ? &*last_render_ : nullptr; }

 private:
  sim::ScenarioPlayer player_;
  sim::Renderer renderer_;
  sim::OracleSegmenter oracle_;
  std::vector<std::string> truth_ids_;
  std::vector<std::string> class_labels_;
  std::size_t next_ = 0;
  bool frame_views_ = false;
  bool truth_detail_ = false;
  std::optional<sim::RenderedFrame> last_render_;
};

}  // namespace anchorlab::pipeline
