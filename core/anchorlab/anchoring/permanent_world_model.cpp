#include <algorithm>
#include <iterator>
#include <stdexcept>

#include <anchorlab/anchoring/permanent_world_model.hpp>

namespace anchorlab::anchoring {

PermanentWorldModel::PermanentWorldModel() : PermanentWorldModel(Params{}) {}

PermanentWorldModel::PermanentWorldModel(Params params) : params_(params) {
  if (params_.history_length < 1) {
    throw std::invalid_argument("anchor history length must be at least 1");
  }
}

const Anchor& PermanentWorldModel::acquire(const Percept& percept, double time_s) {
  ObservationFeatures features = ObservationFeatures::fromPercept(percept);
  const std::string class_label = percept.class_label.empty() ? "object" : percept.class_label;
  const int number = ++count_by_class_[class_label];
  Anchor anchor;
  anchor.id = class_label + "-" + std::to_string(number);
  anchor.class_label = class_label;
  anchor.created_s = time_s;
  anchor.last_observed_s = time_s;
  anchor.state = AnchorState::kObserved;
  anchor.observation_count = 1;
  anchor.latest = percept;
  anchor.latest.time_s = time_s;  // the frame's time, which the motion model fits over
  anchor.history.push_back(anchor.latest);
  index_by_id_[anchor.id] = anchors_.size();
  anchors_.push_back(std::move(anchor));
  features_.push_back(std::move(features));
  return anchors_.back();
}

const Anchor& PermanentWorldModel::reacquire(const std::string& id, const Percept& percept,
                                             double time_s, bool merged_segment) {
  const std::size_t index = indexOf(id);
  ObservationFeatures features = ObservationFeatures::fromPercept(percept);
  Anchor& anchor = anchors_[index];
  anchor.last_observed_s = time_s;
  anchor.state = AnchorState::kObserved;
  anchor.belief.reset();
  anchor.merged_with.reset();
  ++anchor.observation_count;
  anchor.latest = percept;
  anchor.latest.time_s = time_s;
  anchor.history.push_back(anchor.latest);
  while (anchor.history.size() > params_.history_length) {
    anchor.history.pop_front();
  }
  if (merged_segment) {
    // A segment of two objects is twice the size and mixes their colours: comparing the next
    // percept of this one object with it would reject the object itself.
    features_[index].position_m = features.position_m;
  } else {
    features_[index] = std::move(features);
  }
  return anchor;
}

void PermanentWorldModel::track(const std::string& id, const TrackBelief& belief) {
  Anchor& anchor = anchors_[indexOf(id)];
  if (anchor.state == AnchorState::kObserved && anchor.last_observed_s >= belief.time_s) {
    return;  // an observation of the same instant outranks a belief
  }
  anchor.belief = belief;
  anchor.state = AnchorState::kTracked;
}

void PermanentWorldModel::setMotion(const std::string& id, const Eigen::Vector3d& velocity_m_s,
                                    std::optional<std::string> merged_with) {
  Anchor& anchor = anchors_[indexOf(id)];
  anchor.velocity_m_s = velocity_m_s;
  anchor.merged_with = std::move(merged_with);
}

void PermanentWorldModel::settleStates(double time_s) {
  for (Anchor& anchor : anchors_) {
    if (anchor.last_observed_s == time_s) {
      anchor.state = AnchorState::kObserved;
    } else if (anchor.belief && anchor.belief->time_s == time_s) {
      anchor.state = AnchorState::kTracked;
    } else {
      anchor.state = AnchorState::kLost;
    }
  }
}

const Anchor* PermanentWorldModel::find(const std::string& id) const {
  const auto it = index_by_id_.find(id);
  return it == index_by_id_.end() ? nullptr : &anchors_[it->second];
}

std::vector<const Anchor*> PermanentWorldModel::observedAt(double time_s) const {
  std::vector<const Anchor*> result;
  for (const Anchor& anchor : anchors_) {
    if (anchor.last_observed_s == time_s) {
      result.push_back(&anchor);
    }
  }
  return result;
}

std::vector<const Anchor*> PermanentWorldModel::seenWithin(double time_s, double k_s) const {
  std::vector<const Anchor*> result;
  for (const Anchor& anchor : anchors_) {
    if (anchor.lastSeenWithin(time_s, k_s)) {
      result.push_back(&anchor);
    }
  }
  return result;
}

void PermanentWorldModel::mergeInto(const std::string& from, const std::string& into) {
  if (from == into) {
    throw std::invalid_argument("cannot merge anchor '" + from + "' into itself");
  }
  const std::size_t source_index = indexOf(from);
  const std::size_t target_index = indexOf(into);
  Anchor& target = anchors_[target_index];
  const Anchor& source = anchors_[source_index];
  std::deque<Percept> history;
  std::merge(target.history.begin(), target.history.end(), source.history.begin(),
             source.history.end(), std::back_inserter(history),
             [](const Percept& a, const Percept& b) { return a.time_s < b.time_s; });
  while (history.size() > params_.history_length) {
    history.pop_front();
  }
  target.history = std::move(history);
  target.observation_count += source.observation_count;
  target.created_s = std::min(target.created_s, source.created_s);
  if (source.last_observed_s > target.last_observed_s) {
    target.last_observed_s = source.last_observed_s;
    target.latest = source.latest;
    target.state = source.state;
    target.belief = source.belief;
    target.velocity_m_s = source.velocity_m_s;
    target.merged_with = source.merged_with;
    features_[target_index] = features_[source_index];
  }
  anchors_.erase(anchors_.begin() + static_cast<std::ptrdiff_t>(source_index));
  features_.erase(features_.begin() + static_cast<std::ptrdiff_t>(source_index));
  index_by_id_.clear();
  for (std::size_t i = 0; i < anchors_.size(); ++i) {
    index_by_id_[anchors_[i].id] = i;
    if (anchors_[i].merged_with == from) {
      anchors_[i].merged_with = into;
    }
  }
}

std::size_t PermanentWorldModel::indexOf(const std::string& id) const {
  const auto it = index_by_id_.find(id);
  if (it == index_by_id_.end()) {
    throw std::out_of_range("no anchor '" + id + "'");
  }
  return it->second;
}

}  // namespace anchorlab::anchoring
