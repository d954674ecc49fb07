#pragma once

#include <map>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include <anchorlab/pipeline/snapshot.hpp>

namespace anchorlab::pipeline {

/// One spell of a ground-truth object hidden in a cup or a hand: what the reasoner believed
/// held it at the last frame before the reveal, and whether the reveal re-acquired it — the
/// shell game's question ("under which cup is the block?") answered and checked.
struct HiddenSpell {
  std::string object;
  /// The object's anchor when it was last seen before the spell.
  std::string anchor;
  double hidden_s = 0.0;
  /// Unset while the object is still hidden at the end of the input.
  std::optional<double> revealed_s;
  /// The truth's cup or hand, and the anchor its percepts had at the last hidden frame.
  std::string holder;
  std::string holder_anchor;
  /// The most probable relation the reasoner held of `anchor` at the last hidden frame
  /// (e.g. under(block-1, cup-3)), unset when it held none.
  std::optional<anchoring::RelationBelief> believed;
  /// The reveal: the anchor the object's percept was given.
  std::string revealed_anchor;

  bool rightHolder() const { return believed && believed->object == holder_anchor; }
  bool reacquired() const { return revealed_s && revealed_anchor == anchor; }
};

/// Follows the hidden spells of a run from its snapshots (which need truth: percept truth ids
/// and Snapshot::truth_holders).
class HiddenObjectLog {
 public:
  void addFrame(const Snapshot& snapshot);
  /// Every spell, revealed or not, in the order they started.
  std::vector<HiddenSpell> spells() const;

 private:
  std::map<std::string, std::string> last_anchor_of_truth_;
  /// Spells under way, by object.
  std::map<std::string, HiddenSpell> open_;
  std::vector<HiddenSpell> closed_;
};

/// The spells as the run report writes them (resources/schemas/run-report.schema.json).
nlohmann::json hiddenSpellsJson(const std::vector<HiddenSpell>& spells);

/// One line per revealed spell: "block in cup-b: believed under(block-1, cup-3) 0.98, right;
/// re-acquired as block-1".
std::string formatHiddenSpells(const std::vector<HiddenSpell>& spells);

}  // namespace anchorlab::pipeline
