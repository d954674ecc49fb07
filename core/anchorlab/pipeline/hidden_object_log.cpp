#include <cstdio>

#include <anchorlab/pipeline/hidden_object_log.hpp>

namespace anchorlab::pipeline {

void HiddenObjectLog::addFrame(const Snapshot& snapshot) {
  std::map<std::string, std::string> anchor_of_truth;
  for (const PerceptOutcome& outcome : snapshot.percepts) {
    if (outcome.truth_id) {
      anchor_of_truth[*outcome.truth_id] = outcome.anchor_id;
    }
  }
  // Reveals: an object of an open spell seen again.
  for (auto it = open_.begin(); it != open_.end();) {
    const auto seen = anchor_of_truth.find(it->first);
    if (seen == anchor_of_truth.end()) {
      ++it;
      continue;
    }
    it->second.revealed_s = snapshot.time_s;
    it->second.revealed_anchor = seen->second;
    closed_.push_back(std::move(it->second));
    it = open_.erase(it);
  }
  // Hidden and held: a spell starts, or its last-hidden-frame view is brought up to date.
  for (const auto& [object, holder] : snapshot.truth_holders) {
    if (anchor_of_truth.count(object) != 0) {
      continue;
    }
    const auto last = last_anchor_of_truth_.find(object);
    if (last == last_anchor_of_truth_.end()) {
      continue;  // never seen: nothing to re-acquire
    }
    auto [spell, started] = open_.try_emplace(object);
    if (started) {
      spell->second.object = object;
      spell->second.anchor = last->second;
      spell->second.hidden_s = snapshot.time_s;
    }
    spell->second.holder = holder;
    // The holder's anchor now, else when it was last seen.
    if (const auto seen = anchor_of_truth.find(holder); seen != anchor_of_truth.end()) {
      spell->second.holder_anchor = seen->second;
    } else if (const auto last_holder = last_anchor_of_truth_.find(holder);
               last_holder != last_anchor_of_truth_.end()) {
      spell->second.holder_anchor = last_holder->second;
    }
    spell->second.believed.reset();
    for (const AnchorSummary& anchor : snapshot.anchors) {
      if (anchor.id == spell->second.anchor && anchor.belief &&
          anchor.state == anchoring::AnchorState::kTracked && !anchor.belief->relations.empty()) {
        spell->second.believed = anchor.belief->relations.front();
      }
    }
  }
  for (const auto& [object, anchor] : anchor_of_truth) {
    last_anchor_of_truth_[object] = anchor;
  }
}

std::vector<HiddenSpell> HiddenObjectLog::spells() const {
  std::vector<HiddenSpell> spells = closed_;
  for (const auto& entry : open_) {
    spells.push_back(entry.second);
  }
  return spells;
}

nlohmann::json hiddenSpellsJson(const std::vector<HiddenSpell>& spells) {
  nlohmann::json list = nlohmann::json::array();
  for (const HiddenSpell& spell : spells) {
    nlohmann::json believed = nullptr;
    if (spell.believed) {
      believed = {{"relation", spell.believed->relation},
                  {"subject", spell.believed->subject},
                  {"object", spell.believed->object},
                  {"probability", spell.believed->probability}};
    }
    list.push_back({{"object", spell.object},
                    {"anchor", spell.anchor},
                    {"hidden", spell.hidden_s},
                    {"revealed", spell.revealed_s ? nlohmann::json(*spell.revealed_s) : nullptr},
                    {"holder", spell.holder},
                    {"holder_anchor", spell.holder_anchor},
                    {"believed", believed},
                    {"right_holder", spell.rightHolder()},
                    {"revealed_anchor", spell.revealed_s ? nlohmann::json(spell.revealed_anchor)
                                                         : nlohmann::json(nullptr)},
                    {"reacquired", spell.reacquired()}});
  }
  return list;
}

std::string formatHiddenSpells(const std::vector<HiddenSpell>& spells) {
  std::string text;
  for (const HiddenSpell& spell : spells) {
    if (!spell.revealed_s) {
      continue;
    }
    char line[512];
    if (spell.believed) {
      std::snprintf(
          line, sizeof line, "hidden %s in %s (%s) %.2f-%.2f s: believed %s %.2f, %s; %s as %s\n",
          spell.object.c_str(), spell.holder.c_str(), spell.holder_anchor.c_str(), spell.hidden_s,
          *spell.revealed_s, spell.believed->text().c_str(), spell.believed->probability,
          spell.rightHolder() ? "right" : "wrong",
          spell.reacquired() ? "re-acquired" : "NOT re-acquired", spell.revealed_anchor.c_str());
    } else {
      std::snprintf(line, sizeof line, "hidden %s in %s (%s) %.2f-%.2f s: no belief; %s as %s\n",
                    spell.object.c_str(), spell.holder.c_str(), spell.holder_anchor.c_str(),
                    spell.hidden_s, *spell.revealed_s,
                    spell.reacquired() ? "re-acquired" : "NOT re-acquired",
                    spell.revealed_anchor.c_str());
    }
    text += line;
  }
  return text;
}

}  // namespace anchorlab::pipeline
