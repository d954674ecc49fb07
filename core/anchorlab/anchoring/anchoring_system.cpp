#include <algorithm>
#include <limits>
#include <set>
#include <stdexcept>

#include <anchorlab/anchoring/anchor_expectations.hpp>
#include <anchorlab/anchoring/anchoring_system.hpp>

namespace anchorlab::anchoring {
namespace {

// Seconds since the anchor was last brought up to date: its last observation, or for a tracked
// anchor with `from_belief` the time of its belief (the inference system just updated it).
double secondsSinceUpdate(const Anchor& anchor, double time_s, bool from_belief) {
  const double since = from_belief && anchor.state == AnchorState::kTracked && anchor.belief
                           ? anchor.belief->time_s
                           : anchor.last_observed_s;
  return std::max(0.0, time_s - since);
}

// The similarities of percept `percept` to anchor `a` as the matcher sees them: the anchor is
// compared where it is expected now (its motion; for a tracked one also the belief).
SimilarityVector pairSimilarities(const AnchorExpectations& expectations, std::size_t a,
                                  const ObservationFeatures& stored,
                                  const ObservationFeatures& percept, double time_similarity) {
  SimilarityVector vector = similaritiesGivenTime(stored, percept, time_similarity);
  vector[static_cast<std::size_t>(Feature::kPosition)] =
      expectations.positionSimilarity(a, percept.position_m);
  return vector;
}

// Similarity rows of every (percept, anchor) pair, percept-major: row p * anchors + a.
void pairRows(const std::vector<ObservationFeatures>& percepts, const PermanentWorldModel& world,
              const AnchorExpectations& expectations, double time_s, FeatureSet set,
              bool time_from_belief, std::vector<SimilarityVector>& vectors, cv::Mat& rows) {
  const std::size_t anchor_count = world.anchors().size();
  const int columns = featureCount(set);
  vectors.resize(percepts.size() * anchor_count);
  rows.create(static_cast<int>(vectors.size()), columns, CV_32F);
  std::vector<double> time_similarity(anchor_count);
  for (std::size_t a = 0; a < anchor_count; ++a) {
    time_similarity[a] =
        timeSimilarity(secondsSinceUpdate(world.anchors()[a], time_s, time_from_belief));
  }
  for (std::size_t p = 0; p < percepts.size(); ++p) {
    for (std::size_t a = 0; a < anchor_count; ++a) {
      const std::size_t index = p * anchor_count + a;
      vectors[index] =
          pairSimilarities(expectations, a, world.features(a), percepts[p], time_similarity[a]);
      float* row = rows.ptr<float>(static_cast<int>(index));
      for (int c = 0; c < columns; ++c) {
        row[c] = static_cast<float>(vectors[index][static_cast<std::size_t>(c)]);
      }
    }
  }
}

}  // namespace

const char* anchoringActionName(AnchoringAction action) {
  switch (action) {
    case AnchoringAction::kAcquire:
      return "acquire";
    case AnchoringAction::kReacquire:
      return "re-acquire";
    case AnchoringAction::kTrack:
      return "track";
  }
  return "?";
}

AnchoringSystem::AnchoringSystem(Params params, std::shared_ptr<const Matcher> matcher)
    : params_(params), matcher_(std::move(matcher)), world_(params.world), motion_(params.motion) {
  if (!matcher_) {
    throw std::invalid_argument("anchoring system needs a matcher");
  }
}

void AnchoringSystem::setMatcher(std::shared_ptr<const Matcher> matcher) {
  if (!matcher) {
    throw std::invalid_argument("anchoring system needs a matcher");
  }
  matcher_ = std::move(matcher);
}

std::vector<ObservationFeatures> AnchoringSystem::validatedFeatures(
    const std::vector<Percept>& percepts, double time_s) const {
  if (time_s < last_time_s_) {
    throw std::invalid_argument("frame time goes back from " + std::to_string(last_time_s_) +
                                " s to " + std::to_string(time_s) + " s");
  }
  // Validate every percept before anything changes, so a bad frame leaves the PWM as it was.
  std::vector<ObservationFeatures> features;
  features.reserve(percepts.size());
  for (const Percept& percept : percepts) {
    try {
      features.push_back(ObservationFeatures::fromPercept(percept));
    } catch (const std::invalid_argument& e) {
      throw std::invalid_argument("percept '" + percept.id + "': " + e.what());
    }
  }
  return features;
}

FrameDecision AnchoringSystem::process(const std::vector<Percept>& percepts, double time_s) {
  const std::vector<ObservationFeatures> features = validatedFeatures(percepts, time_s);
  const std::size_t anchor_count = world_.anchors().size();
  std::vector<SimilarityVector>& vectors = pair_vectors_;
  const AnchorExpectations expectations(world_, motion_, time_s, params_.position_from_particles);
  pairRows(features, world_, expectations, time_s, matcher_->featureSet(),
           params_.tracked_time_from_belief, vectors, pair_rows_);
  pair_scores_.clear();
  if (pair_rows_.rows > 0) {
    matcher_->scoreBatch(pair_rows_, pair_scores_);
  }
  std::vector<ScoredPair>& pairs = pairs_;
  pairs.resize(pair_scores_.size());
  for (std::size_t i = 0; i < pair_scores_.size(); ++i) {
    pairs[i] = {i / anchor_count, i % anchor_count, pair_scores_[i]};
  }
  auto candidateOf = [&](const ScoredPair& pair) {
    return Candidate{world_.anchors()[pair.anchor].id,
                     vectors[pair.percept * anchor_count + pair.anchor], pair.score};
  };
  std::vector<std::optional<Candidate>> chosen(percepts.size());
  std::vector<bool> anchor_taken(anchor_count, false);
  for (const ScoredPair& pair : assignGlobally(pairs)) {
    chosen[pair.percept] = candidateOf(pair);
    anchor_taken[pair.anchor] = true;
  }
  // Segments that hold where other anchors of their class are expected: touching objects
  // segmented as one. One left to acquire that holds two or more such anchors is those
  // anchors, not a new object: the best-scoring one re-acquires it, the others merge with it.
  std::vector<bool> merged_segment(percepts.size(), false);
  for (std::size_t p = 0; p < percepts.size(); ++p) {
    std::vector<std::size_t> inside;
    for (std::size_t a = 0; a < anchor_count; ++a) {
      const SimilarityVector& v = vectors[p * anchor_count + a];
      if (!anchor_taken[a] && v[static_cast<std::size_t>(Feature::kClass)] > 0.0 &&
          motion_.insideBox(expectations.fromMotion(a), percepts[p])) {
        inside.push_back(a);
      }
    }
    if (!chosen[p] && inside.size() >= 2) {
      const auto best = std::max_element(inside.begin(), inside.end(), [&](auto x, auto y) {
        return pair_scores_[p * anchor_count + x] < pair_scores_[p * anchor_count + y];
      });
      chosen[p] = candidateOf(pairs[p * anchor_count + *best]);
      anchor_taken[*best] = true;
      inside.erase(best);
    }
    merged_segment[p] = chosen[p].has_value() && !inside.empty() && motion_.params().enabled;
  }
  // The best-scoring anchor of each percept left to acquire shows what was rejected.
  std::vector<const ScoredPair*> best(percepts.size(), nullptr);
  for (const ScoredPair& pair : pairs) {
    if (!best[pair.percept] || pair.score > best[pair.percept]->score) {
      best[pair.percept] = &pair;
    }
  }
  std::vector<std::optional<Candidate>> rejected(percepts.size());
  for (std::size_t p = 0; p < percepts.size(); ++p) {
    if (!chosen[p] && best[p]) {
      rejected[p] = candidateOf(*best[p]);
    }
  }
  return apply(percepts, time_s, chosen, rejected, expectations, merged_segment);
}

FrameDecision AnchoringSystem::commit(
    const std::vector<Percept>& percepts, double time_s,
    const std::vector<std::optional<std::string>>& anchor_of_percept) {
  if (anchor_of_percept.size() != percepts.size()) {
    throw std::invalid_argument("one decision per percept is needed");
  }
  const std::vector<ObservationFeatures> features = validatedFeatures(percepts, time_s);
  std::vector<std::optional<Candidate>> chosen(percepts.size());
  std::vector<SimilarityVector> vectors;
  std::vector<std::size_t> chosen_percepts;
  std::set<std::string> taken;
  const AnchorExpectations expectations(world_, motion_, time_s, params_.position_from_particles);
  for (std::size_t p = 0; p < percepts.size(); ++p) {
    if (!anchor_of_percept[p]) {
      continue;
    }
    const std::string& id = *anchor_of_percept[p];
    const Anchor* anchor = world_.find(id);
    if (!anchor) {
      throw std::invalid_argument("no anchor '" + id + "' to re-acquire");
    }
    if (!taken.insert(id).second) {
      throw std::invalid_argument("anchor '" + id + "' given to two percepts");
    }
    const std::size_t index = static_cast<std::size_t>(anchor - world_.anchors().data());
    vectors.push_back(pairSimilarities(
        expectations, index, world_.features(index), features[p],
        timeSimilarity(secondsSinceUpdate(*anchor, time_s, params_.tracked_time_from_belief))));
    chosen[p] = Candidate{id, vectors.back(), 0.0};
    chosen_percepts.push_back(p);
  }
  if (!vectors.empty()) {
    std::vector<double> scores;
    matcher_->scoreBatch(featureRows(vectors, matcher_->featureSet()), scores);
    for (std::size_t i = 0; i < chosen_percepts.size(); ++i) {
      chosen[chosen_percepts[i]]->score = scores[i];
    }
  }
  return apply(percepts, time_s, chosen, std::vector<std::optional<Candidate>>(percepts.size()),
               expectations, std::vector<bool>(percepts.size(), false));
}

FrameDecision AnchoringSystem::apply(const std::vector<Percept>& percepts, double time_s,
                                     const std::vector<std::optional<Candidate>>& chosen,
                                     const std::vector<std::optional<Candidate>>& rejected,
                                     const AnchorExpectations& expectations,
                                     const std::vector<bool>& merged_segment) {
  const std::size_t anchors_before = world_.anchors().size();
  std::set<std::string> in_merged_segments;
  FrameDecision decision;
  decision.frame = frame_count_;
  decision.time_s = time_s;
  decision.anchor_of_percept.assign(percepts.size(), std::string());
  for (std::size_t p = 0; p < percepts.size(); ++p) {
    AnchoringEvent event;
    event.frame = frame_count_;
    event.time_s = time_s;
    event.percept_id = percepts[p].id;
    if (chosen[p]) {
      event.action = AnchoringAction::kReacquire;
      event.pair = chosen[p];
      event.anchor_id =
          world_.reacquire(chosen[p]->anchor_id, percepts[p], time_s, merged_segment[p]).id;
      if (merged_segment[p]) {
        in_merged_segments.insert(event.anchor_id);
      }
    } else {
      event.action = AnchoringAction::kAcquire;
      event.pair = rejected[p];
      event.anchor_id = world_.acquire(percepts[p], time_s).id;
    }
    decision.anchor_of_percept[p] = event.anchor_id;
    decision.events.push_back(std::move(event));
  }
  updateMotion(expectations, time_s, anchors_before, in_merged_segments);
  world_.settleStates(time_s);
  ++frame_count_;
  last_time_s_ = time_s;
  return decision;
}

void AnchoringSystem::updateMotion(const AnchorExpectations& expectations, double time_s,
                                   std::size_t anchors_before,
                                   const std::set<std::string>& in_merged_segments) {
  const std::vector<Anchor>& anchors = world_.anchors();
  for (std::size_t a = 0; a < anchors.size(); ++a) {
    const Anchor& anchor = anchors[a];
    if (anchor.last_observed_s == time_s) {
      // A merged segment's centre is between the objects: it says nothing of this one's speed.
      const Eigen::Vector3d velocity = in_merged_segments.count(anchor.id) > 0
                                           ? anchor.velocity_m_s
                                           : motion_.velocity(anchor.history);
      world_.setMotion(anchor.id, velocity, std::nullopt);
    } else if (a < anchors_before) {
      // Unseen: the velocity stays as last measured. A merge starts only as the anchor
      // vanishes (seen in the frame before), and lasts while it stays in the partner's segment.
      const bool vanished = anchor.last_observed_s == last_time_s_;
      std::optional<std::string> partner;
      if (vanished || anchor.merged_with) {
        partner = mergePartner(anchor, expectations.fromMotion(a), time_s);
      }
      world_.setMotion(anchor.id, anchor.velocity_m_s, std::move(partner));
    }
  }
}

std::optional<std::string> AnchoringSystem::mergePartner(const Anchor& anchor,
                                                         const Eigen::Vector3d& expected_m,
                                                         double time_s) const {
  const Anchor* partner = nullptr;
  double nearest_m = std::numeric_limits<double>::infinity();
  for (const Anchor& other : world_.anchors()) {
    if (&other == &anchor || other.last_observed_s != time_s || other.history.size() < 2) {
      continue;
    }
    const bool staying = anchor.merged_with && *anchor.merged_with == other.id;
    const bool holds = staying ? motion_.insideBox(expected_m, other.latest)
                               : motion_.mergedInto(expected_m, other.latest,
                                                    other.history[other.history.size() - 2]);
    const double distance_m = (other.latest.position_m - expected_m).norm();
    if (holds && distance_m < nearest_m) {
      partner = &other;
      nearest_m = distance_m;
    }
  }
  return partner ? std::optional<std::string>(partner->id) : std::nullopt;
}

void AnchoringSystem::track(const std::string& anchor_id, const TrackBelief& belief) {
  world_.track(anchor_id, belief);
}

std::vector<Candidate> AnchoringSystem::bestCandidates(const Percept& percept, double time_s,
                                                       std::size_t count,
                                                       std::optional<double> window_k_s) const {
  const ObservationFeatures features = ObservationFeatures::fromPercept(percept);
  const AnchorExpectations expectations(world_, motion_, time_s, params_.position_from_particles);
  std::vector<Candidate> candidates;
  std::vector<SimilarityVector> vectors;
  for (std::size_t a = 0; a < world_.anchors().size(); ++a) {
    const Anchor& anchor = world_.anchors()[a];
    if (window_k_s && !anchor.lastSeenWithin(time_s, *window_k_s)) {
      continue;
    }
    candidates.push_back({anchor.id,
                          pairSimilarities(expectations, a, world_.features(a), features,
                                           timeSimilarity(secondsSinceUpdate(
                                               anchor, time_s, params_.tracked_time_from_belief))),
                          0.0});
    vectors.push_back(candidates.back().similarities);
  }
  if (candidates.empty()) {
    return candidates;
  }
  std::vector<double> scores;
  matcher_->scoreBatch(featureRows(vectors, matcher_->featureSet()), scores);
  for (std::size_t i = 0; i < candidates.size(); ++i) {
    candidates[i].score = scores[i];
  }
  std::stable_sort(candidates.begin(), candidates.end(),
                   [](const Candidate& x, const Candidate& y) { return x.score > y.score; });
  if (candidates.size() > count) {
    candidates.resize(count);
  }
  return candidates;
}

}  // namespace anchorlab::anchoring
