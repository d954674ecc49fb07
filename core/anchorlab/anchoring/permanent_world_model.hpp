#pragma once

#include <cstddef>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include <anchorlab/anchoring/anchor.hpp>
#include <anchorlab/anchoring/observation_features.hpp>

namespace anchorlab::anchoring {

/// The permanent world model (PWM): every anchor ever acquired, in order of creation.
class PermanentWorldModel {
 public:
  struct Params {
    /// Percepts kept per anchor (the latest included); at least 1.
    std::size_t history_length = 30;
  };

  /// With the default Params.
  PermanentWorldModel();
  explicit PermanentWorldModel(Params params);

  /// Creates an anchor from `percept` at time `time_s`, id `<class>-<n>`, and returns it.
  /// Throws std::invalid_argument when the percept's attributes are invalid.
  const Anchor& acquire(const Percept& percept, double time_s);
  /// Extends anchor `id` with `percept` (the newest percept wins) and marks it observed.
  /// With `merged_segment` (the percept is this anchor and others segmented as one), the
  /// comparison features keep the anchor's own size, colour and class and take only the
  /// segment's position. Throws std::out_of_range for an unknown id.
  const Anchor& reacquire(const std::string& id, const Percept& percept, double time_s,
                          bool merged_segment = false);
  /// Gives a not-observed anchor the inference system's belief and marks it tracked.
  void track(const std::string& id, const TrackBelief& belief);
  /// Sets what the anchoring system inferred of anchor `id`'s motion (Anchor::velocity_m_s,
  /// Anchor::merged_with). Throws std::out_of_range for an unknown id.
  void setMotion(const std::string& id, const Eigen::Vector3d& velocity_m_s,
                 std::optional<std::string> merged_with);
  /// A person's correction: anchor `from` was object `into` all along. `into` takes `from`'s
  /// percepts (the histories joined in time order, the counts added, the earlier creation), and
  /// its newest observation, state and belief when they are newer than its own; `from` is
  /// removed (its id is not reused). Throws std::out_of_range for an unknown id,
  /// std::invalid_argument when they are the same.
  void mergeInto(const std::string& from, const std::string& into);
  /// Marks every anchor not observed at `time_s` and without a belief from `time_s` as lost.
  void settleStates(double time_s);

  /// All anchors, oldest first. References stay valid until the next acquire.
  const std::vector<Anchor>& anchors() const { return anchors_; }
  /// Comparison features of `anchors()[index]`'s newest percept.
  const ObservationFeatures& features(std::size_t index) const { return features_[index]; }
  /// The anchor with this id, or nullptr.
  const Anchor* find(const std::string& id) const;
  /// Anchors observed at exactly `time_s`.
  std::vector<const Anchor*> observedAt(double time_s) const;
  /// Anchors last observed within `[time_s - k_s, time_s]`.
  std::vector<const Anchor*> seenWithin(double time_s, double k_s) const;

 private:
  std::size_t indexOf(const std::string& id) const;

  Params params_;
  std::vector<Anchor> anchors_;
  std::vector<ObservationFeatures> features_;
  std::map<std::string, std::size_t> index_by_id_;
  std::map<std::string, int> count_by_class_;
};

}  // namespace anchorlab::anchoring
