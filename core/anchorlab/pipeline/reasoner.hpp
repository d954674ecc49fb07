#pragma once

#include <string>
#include <utility>
#include <vector>

#include <anchorlab/anchoring/anchor.hpp>
#include <anchorlab/anchoring/permanent_world_model.hpp>

namespace anchorlab::pipeline {

/// One answer of a query to the reasoner: an instance of the goal and its probability mass.
struct ReasonerAnswer {
  std::string instance;
  double probability = 0.0;
};

/// The inference system the pipeline couples to the anchors (DESIGN.md §1.6): the temporary
/// world model. Anchors are its observations; its beliefs about the anchors not observed go
/// back to them (track). The DDC particle filter (pipeline/ddc_reasoner) is the one anchorlab
/// ships; the interface keeps SWI-Prolog out of anchorlab_core.
class Reasoner {
 public:
  virtual ~Reasoner() = default;

  /// What it is, for the report and the window, e.g. "DDC particle filter (1000 particles,
  /// builtin:models/reasoning/shell-game.pl)".
  virtual std::string description() const = 0;

  /// One step, after the anchoring system processed the frame at `time_s`: the anchors
  /// observed at `time_s` are the evidence. Returns a belief (stamped `time_s`) for every
  /// anchor not observed that the reasoner still holds one about. Throws std::runtime_error
  /// when the model fails at run time.
  virtual std::vector<std::pair<std::string, anchoring::TrackBelief>> update(
      const anchoring::PermanentWorldModel& world, double time_s) = 0;

  /// Every instance of `goal` (e.g. "under(block-1, C)"; anchor ids may be written bare) true
  /// in the current belief, with its probability, most probable first. Throws
  /// std::runtime_error for a goal that does not parse or raises.
  virtual std::vector<ReasonerAnswer> query(const std::string& goal) const = 0;
};

}  // namespace anchorlab::pipeline
