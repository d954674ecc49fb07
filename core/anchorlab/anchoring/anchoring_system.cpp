#include <algorithm>
#include <deque>
#include <set>
#include <stdexcept>

#include <anchorlab/anchoring/anchoring_system.hpp>

namespace anchorlab::anchoring {
namespace {

// Σ w exp(-‖p - y‖) over a belief's particles: a percept near any mode of a multi-modal belief
// scores as that mode's weight says, where the mean may lie between the modes, near nothing.
double particleSimilarity(const TrackBelief& belief, const Eigen::Vector3d& y_m) {
  double similarity = 0.0;
  double total = 0.0;
  for (const WeightedPosition& particle : belief.particles) {
    similarity += particle.weight * positionSimilarity(particle.position_m, y_m);
    total += particle.weight;
  }
  return total > 0.0 ? similarity / total : positionSimilarity(belief.mean_m, y_m);
}

// Seconds since the anchor was last brought up to date: its last observation, or for a tracked
// anchor with `from_belief` the time of its belief (the inference system just updated it).
double secondsSinceUpdate(const Anchor& anchor, double time_s, bool from_belief) {
  const double since = from_belief && anchor.state == AnchorState::kTracked && anchor.belief
                           ? anchor.belief->time_s
                           : anchor.last_observed_s;
  return std::max(0.0, time_s - since);
}

// The similarities of one pair as the matcher sees them: a tracked anchor is compared where
// the inference system believes it is. pairRows does the same for a whole frame, faster.
SimilarityVector similaritiesToAnchor(const Anchor& anchor, const ObservationFeatures& stored,
                                      const ObservationFeatures& percept, double time_s,
                                      bool position_from_particles, bool time_from_belief) {
  ObservationFeatures anchor_features = stored;
  anchor_features.position_m = anchor.position();
  SimilarityVector vector =
      similarities(anchor_features, percept, secondsSinceUpdate(anchor, time_s, time_from_belief));
  if (position_from_particles && anchor.state == AnchorState::kTracked && anchor.belief &&
      !anchor.belief->particles.empty()) {
    vector[static_cast<std::size_t>(Feature::kPosition)] =
        particleSimilarity(*anchor.belief, percept.position_m);
  }
  return vector;
}

// Similarity rows of every (percept, anchor) pair, percept-major: row p * anchors + a.
void pairRows(const std::vector<ObservationFeatures>& percepts, const PermanentWorldModel& world,
              double time_s, FeatureSet set, bool position_from_particles, bool time_from_belief,
              std::vector<SimilarityVector>& vectors, cv::Mat& rows) {
  const std::size_t anchor_count = world.anchors().size();
  const int columns = featureCount(set);
  vectors.resize(percepts.size() * anchor_count);
  rows.create(static_cast<int>(vectors.size()), columns, CV_32F);
  // A tracked anchor is compared where the inference system believes it is; only those need a
  // copy of their features with the position replaced.
  std::vector<const ObservationFeatures*> anchor_features(anchor_count);
  std::deque<ObservationFeatures> tracked_copies;
  std::vector<double> time_similarity(anchor_count);
  std::vector<const TrackBelief*> particle_beliefs(anchor_count, nullptr);
  for (std::size_t a = 0; a < anchor_count; ++a) {
    anchor_features[a] = &world.features(a);
    const Anchor& anchor = world.anchors()[a];
    time_similarity[a] = timeSimilarity(secondsSinceUpdate(anchor, time_s, time_from_belief));
    if (anchor.state == AnchorState::kTracked && anchor.belief) {
      tracked_copies.push_back(world.features(a));
      tracked_copies.back().position_m = anchor.position();
      anchor_features[a] = &tracked_copies.back();
      if (position_from_particles && !anchor.belief->particles.empty()) {
        particle_beliefs[a] = &*anchor.belief;
      }
    }
  }
  for (std::size_t p = 0; p < percepts.size(); ++p) {
    for (std::size_t a = 0; a < anchor_count; ++a) {
      const std::size_t index = p * anchor_count + a;
      vectors[index] = similaritiesGivenTime(*anchor_features[a], percepts[p], time_similarity[a]);
      if (particle_beliefs[a] != nullptr) {
        vectors[index][static_cast<std::size_t>(Feature::kPosition)] =
            particleSimilarity(*particle_beliefs[a], percepts[p].position_m);
      }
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
    : params_(params), matcher_(std::move(matcher)), world_(params.world) {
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
  pairRows(features, world_, time_s, matcher_->featureSet(), params_.position_from_particles,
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
  for (const ScoredPair& pair : assignGlobally(pairs)) {
    chosen[pair.percept] = candidateOf(pair);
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
  return apply(percepts, time_s, chosen, rejected);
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
    vectors.push_back(similaritiesToAnchor(*anchor, world_.features(index), features[p], time_s,
                                           params_.position_from_particles,
                                           params_.tracked_time_from_belief));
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
  return apply(percepts, time_s, chosen, std::vector<std::optional<Candidate>>(percepts.size()));
}

FrameDecision AnchoringSystem::apply(const std::vector<Percept>& percepts, double time_s,
                                     const std::vector<std::optional<Candidate>>& chosen,
                                     const std::vector<std::optional<Candidate>>& rejected) {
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
      event.anchor_id = world_.reacquire(chosen[p]->anchor_id, percepts[p], time_s).id;
    } else {
      event.action = AnchoringAction::kAcquire;
      event.pair = rejected[p];
      event.anchor_id = world_.acquire(percepts[p], time_s).id;
    }
    decision.anchor_of_percept[p] = event.anchor_id;
    decision.events.push_back(std::move(event));
  }
  world_.settleStates(time_s);
  ++frame_count_;
  last_time_s_ = time_s;
  return decision;
}

void AnchoringSystem::track(const std::string& anchor_id, const TrackBelief& belief) {
  world_.track(anchor_id, belief);
}

std::vector<Candidate> AnchoringSystem::bestCandidates(const Percept& percept, double time_s,
                                                       std::size_t count,
                                                       std::optional<double> window_k_s) const {
  const ObservationFeatures features = ObservationFeatures::fromPercept(percept);
  std::vector<Candidate> candidates;
  std::vector<SimilarityVector> vectors;
  for (std::size_t a = 0; a < world_.anchors().size(); ++a) {
    const Anchor& anchor = world_.anchors()[a];
    if (window_k_s && !anchor.lastSeenWithin(time_s, *window_k_s)) {
      continue;
    }
    candidates.push_back(
        {anchor.id,
         similaritiesToAnchor(anchor, world_.features(a), features, time_s,
                              params_.position_from_particles, params_.tracked_time_from_belief),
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
