#pragma once

#include <set>
#include <string>
#include <utility>
#include <vector>

#include <anchorlab/pipeline/reasoner.hpp>
#include <anchorlab/reasoning/builtin_models.hpp>
#include <anchorlab/reasoning/ddc_filter.hpp>

namespace anchorlab::pipeline {

/// The coupling of the anchors with a DDC particle filter (the paper's temporary world model).
/// Each frame the anchors become evidence — an observed anchor its position and attributes, a
/// known one not observed `observation(unseen(A)) ~= true` — and for every anchor not observed
/// the filter's belief goes back: the particles' `pos(A)` (mean, covariance, the particles)
/// and every binary fact about it. Built in anchorlab_reasoning, so anchorlab_core stays free
/// of SWI-Prolog.
class DdcReasoner : public Reasoner {
 public:
  struct Params {
    /// A model file, or "builtin:models/reasoning/NAME.pl".
    std::string model = reasoning::kDefaultModelName;
    reasoning::DdcFilter::Params filter;
    /// Anchors kept hidden (known, not observed) at once: past this, those observed longest
    /// ago are let go: no longer reported unseen, so the model drops them. Each hidden anchor
    /// with several explanations (under cup 1 or cup 2) multiplies the distinct particles to
    /// step; without a bound, objects of one shell game after another, explained as under the
    /// next game's cups, took the step from 10 ms to over 400 ms (found by the soak).
    std::size_t max_hidden = 4;
  };

  /// Loads the model. Throws InputError naming the file and line of every problem.
  explicit DdcReasoner(Params params);

  std::string description() const override;
  std::vector<std::pair<std::string, anchoring::TrackBelief>> update(
      const anchoring::PermanentWorldModel& world, double time_s) override;
  std::vector<ReasonerAnswer> query(const std::string& goal) const override;
  /// Anchors the filter holds a belief about now (observed once, not yet let go).
  std::size_t trackedCount() const { return known_.size(); }
  /// Distinct particles the filter holds (DdcFilter::distinctParticles): what a step costs.
  std::size_t distinctParticles() const { return filter_.distinctParticles(); }

 private:
  /// The belief about `ids` (not observed) from the particles' pos/1, with the relations.
  std::vector<std::pair<std::string, anchoring::TrackBelief>> beliefsAbout(
      const std::vector<std::string>& ids, double time_s);

  Params params_;
  reasoning::DdcFilter filter_;
  /// Anchors the filter holds a belief about: observed at least once, not yet dropped.
  std::set<std::string> known_;
  /// Every anchor id seen, for writing them bare in queries.
  std::set<std::string> ids_;
};

/// `goal` with every anchor id of `ids` written bare (block-1, which Prolog reads as
/// block − 1) quoted as an atom ('block-1'); text inside quotes is left alone.
std::string quoteAnchorIds(const std::string& goal, const std::set<std::string>& ids);

/// `text` with the quotes around anchor ids of `ids` taken off, for display.
std::string unquoteAnchorIds(std::string text, const std::set<std::string>& ids);

/// A binary fact as the filter writes it (under('block-1','cup-2')), parsed; false when
/// `text` is not Name(Atom, Atom).
bool parseRelation(const std::string& text, anchoring::RelationBelief& relation);

}  // namespace anchorlab::pipeline
