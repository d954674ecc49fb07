#pragma once

#include <memory>
#include <stdexcept>
#include <string>

#include <anchorlab/anchoring/anchoring_system.hpp>
#include <anchorlab/pipeline/ddc_reasoner.hpp>
#include <anchorlab/pipeline/matcher_choice.hpp>
#include <anchorlab/pipeline/replay_runner.hpp>
#include <anchorlab/pipeline/scenario_source.hpp>
#include <anchorlab/sim/builtin_scenarios.hpp>
#include <anchorlab/ui/anchor_trails.hpp>
#include <anchorlab/ui/snapshot_types.hpp>

namespace anchorlab::ui::test {

/// The shipped shell game with the simulator's true masks, as a window's controller plays it.
inline std::unique_ptr<pipeline::PerceptSource> shellGameSource() {
  return std::make_unique<pipeline::ScenarioSource>(sim::builtinScenario("shell-game"),
                                                    std::nullopt, sim::OracleSegmenter::Params{});
}

/// The shipped shell game at the first frame where the hidden block is tracked and believed
/// under a cup: oracle perception with frame views, the shipped default matcher, the shipped
/// DDC model.
struct BlockUnderCup {
  SnapshotPtr snapshot;
  AnchorTrails trails;
  /// The block's anchor and the cup it is believed under.
  std::string block_id;
  std::string cup_id;
  double probability = 0.0;

  const pipeline::AnchorSummary& anchor(const std::string& id) const {
    for (const pipeline::AnchorSummary& anchor : snapshot->anchors) {
      if (anchor.id == id) {
        return anchor;
      }
    }
    throw std::logic_error("no anchor " + id);
  }
};

/// Played once per test run (a few seconds of rendering and filtering), shared by the tests.
inline const BlockUnderCup& blockUnderCup() {
  static const BlockUnderCup moment = [] {
    BlockUnderCup found;
    pipeline::ScenarioSource source(sim::builtinScenario("shell-game"), std::nullopt, {});
    source.setFrameViews(true);  // before the runner reads its first frame
    anchoring::AnchoringSystem system({}, pipeline::chooseMatcher("default", {}));
    pipeline::ReplayRunner runner(source, system);
    pipeline::DdcReasoner::Params reasoner;
    reasoner.filter.particles = 200;
    runner.setReasoner(std::make_shared<pipeline::DdcReasoner>(reasoner));
    while (!runner.finished()) {
      const SnapshotPtr snapshot = runner.step();
      found.trails.add(*snapshot);
      for (const pipeline::AnchorSummary& anchor : snapshot->anchors) {
        if (anchor.class_label != "block" || anchor.state != anchoring::AnchorState::kTracked ||
            !anchor.belief) {
          continue;
        }
        for (const anchoring::RelationBelief& relation : anchor.belief->relations) {
          if (relation.relation == "under" && relation.probability > 0.5) {
            found.snapshot = snapshot;
            found.block_id = anchor.id;
            found.cup_id = relation.object;
            found.probability = relation.probability;
            return found;
          }
        }
      }
    }
    throw std::runtime_error("the shell game never hid the block under a cup");
  }();
  return moment;
}

}  // namespace anchorlab::ui::test
