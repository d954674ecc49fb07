#pragma once

#include <cstddef>
#include <memory>
#include <string>

#include <anchorlab/anchoring/anchoring_system.hpp>
#include <anchorlab/learning/label_store.hpp>
#include <anchorlab/pipeline/percept_source.hpp>
#include <anchorlab/pipeline/reasoner.hpp>

namespace anchorlab::learning {

/// Labels acquire / re-acquire decisions as a person in the annotation view would, with the
/// simulator's ground truth as the person: for a percept, the candidates are the best N anchors
/// by the current matcher among those last seen within [t − k, t] (the view's list and time
/// slider), plus the true anchor if the list missed it (the person would slide k to find it);
/// the true anchor is labelled 1, every other candidate 0, and with no true anchor all are 0.
/// The decision is then applied — re-acquire the true anchor, or acquire — so the world model
/// grows as an annotator's would, whatever the matcher thought.
class OracleLabeller {
 public:
  struct Params {
    /// Candidates shown per decision.
    std::size_t candidate_count = 3;
    /// The time slider: anchors last seen within this many seconds are candidates.
    double window_k_s = 10.0;
    /// Label the percepts of every `frame_stride`-th frame, and always those of an object that
    /// was not seen in the frame before (new objects, reappearances): the hard decisions.
    std::size_t frame_stride = 10;
  };

  /// What one run added.
  struct Counts {
    std::size_t frames = 0;
    std::size_t decisions = 0;
    std::size_t rows = 0;
    std::size_t positives = 0;
    /// Decisions on an object seen again after at least one frame unseen.
    std::size_t reappearances = 0;
  };

  /// `candidate_matcher` ranks the candidates (the matcher the view would show scores of).
  OracleLabeller(Params params, anchoring::AnchoringSystem::Params anchoring,
                 std::shared_ptr<const anchoring::Matcher> candidate_matcher);

  /// Plays `source` from its start and adds its decisions to `store`, annotator "oracle",
  /// session `session`. Percepts without a ground-truth id are anchored but not labelled.
  /// With `reasoner`, it steps after every frame and its beliefs track the anchors not
  /// observed, as in a run: the candidates' similarities are then those the running system
  /// compares (a hidden object where the reasoner believes it is).
  Counts label(pipeline::PerceptSource& source, LabelStore& store, const std::string& session,
               pipeline::Reasoner* reasoner = nullptr) const;

 private:
  Params params_;
  anchoring::AnchoringSystem::Params anchoring_;
  std::shared_ptr<const anchoring::Matcher> matcher_;
};

}  // namespace anchorlab::learning
