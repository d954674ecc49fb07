#pragma once

#include <string>
#include <vector>

#include <QString>

#include <anchorlab/learning/label_store.hpp>
#include <anchorlab/learning/labelled_pair.hpp>

namespace anchorlab::test {

/// Writes `pairs` to a new store in order, as decisions of consecutive pairs with at most one
/// match each (how an annotator's decisions look), so the store's pairs() are `pairs` again.
inline void writeStore(const QString& path, const std::vector<learning::LabelledPair>& pairs) {
  learning::LabelStore store = learning::LabelStore::open(path.toStdString());
  learning::Decision decision;
  const auto flush = [&] {
    if (!decision.candidates.empty()) {
      store.addDecision(decision);
      decision.candidates.clear();
    }
  };
  bool has_match = false;
  for (std::size_t i = 0; i < pairs.size(); ++i) {
    if (pairs[i].label == 1 && has_match) {
      flush();
      has_match = false;
    }
    if (decision.candidates.empty()) {
      decision.annotator = "test";
      decision.session = "training dialog test";
      decision.frame_time_s = 0.1 * static_cast<double>(i);
      decision.percept_id = "percept-" + std::to_string(i);
      decision.k_s = 2.0;
    }
    decision.candidates.push_back(
        {"anchor-" + std::to_string(i % 7), pairs[i].similarities, pairs[i].label});
    has_match = has_match || pairs[i].label == 1;
  }
  flush();
}

}  // namespace anchorlab::test
