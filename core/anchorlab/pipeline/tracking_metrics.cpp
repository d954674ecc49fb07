#include <algorithm>
#include <set>
#include <stdexcept>

#include <anchorlab/pipeline/min_cost_assignment.hpp>
#include <anchorlab/pipeline/snapshot.hpp>
#include <anchorlab/pipeline/tracking_metrics.hpp>

namespace anchorlab::pipeline {
namespace {

double ratio(std::size_t numerator, std::size_t denominator) {
  return denominator == 0 ? 0.0 : static_cast<double>(numerator) / static_cast<double>(denominator);
}

}  // namespace

TrackingMetrics::TrackingMetrics() : TrackingMetrics(Params{}) {}

TrackingMetrics::TrackingMetrics(Params params) : params_(params) {
  if (!(params_.min_visible_fraction >= 0.0 && params_.min_visible_fraction <= 1.0) ||
      !(params_.mostly_lost_fraction >= 0.0 &&
        params_.mostly_lost_fraction <= params_.mostly_tracked_fraction &&
        params_.mostly_tracked_fraction <= 1.0)) {
    throw std::invalid_argument(
        "tracking metrics: need 0 ≤ min_visible_fraction ≤ 1 and 0 ≤ mostly_lost_fraction ≤ "
        "mostly_tracked_fraction ≤ 1");
  }
}

std::vector<std::string> TrackingMetrics::groundTruthOf(
    const std::map<std::string, double>& visibility,
    const std::vector<TrackHypothesis>& hypotheses) const {
  std::set<std::string> objects;
  for (const auto& [object, fraction] : visibility) {
    if (fraction >= params_.min_visible_fraction) {
      objects.insert(object);
    }
  }
  // A percept of an object makes it ground truth however little of it is in view: otherwise
  // a correct detection of a mostly hidden object would count as a false positive.
  for (const TrackHypothesis& hypothesis : hypotheses) {
    if (hypothesis.truth_id) {
      objects.insert(*hypothesis.truth_id);
    }
  }
  return {objects.begin(), objects.end()};
}

void TrackingMetrics::addFrame(const Snapshot& snapshot) {
  std::vector<TrackHypothesis> hypotheses;
  hypotheses.reserve(snapshot.percepts.size());
  for (const PerceptOutcome& percept : snapshot.percepts) {
    hypotheses.push_back({percept.anchor_id, percept.truth_id});
  }
  addFrame(snapshot.truth_visibility, hypotheses);
}

void TrackingMetrics::addFrame(const std::map<std::string, double>& visibility,
                               const std::vector<TrackHypothesis>& hypotheses) {
  const std::vector<std::string> truth = groundTruthOf(visibility, hypotheses);
  // The frame's tracks with the objects each may correspond to (one, unless a track was
  // reported for several percepts), and the detections without a track.
  std::map<std::string, std::set<std::string>> objects_of_track;
  std::size_t untracked = 0;
  for (const TrackHypothesis& hypothesis : hypotheses) {
    if (hypothesis.track_id.empty()) {
      ++untracked;
      continue;
    }
    std::set<std::string>& objects = objects_of_track[hypothesis.track_id];
    if (hypothesis.truth_id) {
      objects.insert(*hypothesis.truth_id);
    }
  }
  const std::size_t frame_hypotheses = objects_of_track.size() + untracked;
  ++counts_.frames;
  counts_.ground_truth += truth.size();
  counts_.hypotheses += frame_hypotheses;
  for (const auto& [track, objects] : objects_of_track) {
    ++track_frames_[track];
    for (const std::string& object : objects) {
      ++common_frames_[{object, track}];
    }
  }
  const auto valid = [&](const std::string& object, const std::string& track) {
    const auto found = objects_of_track.find(track);
    return found != objects_of_track.end() && found->second.count(object) > 0;
  };

  // CLEAR-MOT step 1: last frame's correspondences that are still valid stand.
  std::map<std::string, std::string> track_of;
  std::set<std::string> taken;
  for (const std::string& object : truth) {
    const TruthState& state = truths_[object];
    if (state.matched_in_previous_frame && valid(object, *state.last_track) &&
        taken.insert(*state.last_track).second) {
      track_of[object] = *state.last_track;
    }
  }
  // Step 2: the most correspondences among the rest; of those, the fewest mismatches with
  // each object's last track (the criterion has no distance to minimise instead).
  std::vector<std::string> rows, columns;
  for (const std::string& object : truth) {
    if (track_of.count(object) == 0) {
      rows.push_back(object);
    }
  }
  for (const auto& entry : objects_of_track) {
    if (taken.count(entry.first) == 0) {
      columns.push_back(entry.first);
    }
  }
  if (!rows.empty() && !columns.empty()) {
    // An invalid pair costs more than all mismatches together, so cardinality comes first.
    const double invalid = static_cast<double>(std::min(rows.size(), columns.size()) + 1);
    std::vector<std::vector<double>> cost(rows.size(), std::vector<double>(columns.size()));
    for (std::size_t i = 0; i < rows.size(); ++i) {
      const std::optional<std::string>& last = truths_[rows[i]].last_track;
      for (std::size_t j = 0; j < columns.size(); ++j) {
        cost[i][j] = !valid(rows[i], columns[j]) ? invalid : (last == columns[j] ? 0.0 : 1.0);
      }
    }
    const std::vector<std::ptrdiff_t> assigned = assignMinCost(cost);
    for (std::size_t i = 0; i < rows.size(); ++i) {
      if (assigned[i] != kUnassigned &&
          valid(rows[i], columns[static_cast<std::size_t>(assigned[i])])) {
        track_of[rows[i]] = columns[static_cast<std::size_t>(assigned[i])];
      }
    }
  }

  for (const std::string& object : truth) {
    TruthState& state = truths_[object];
    ++state.frames;
    const auto match = track_of.find(object);
    if (match == track_of.end()) {
      ++counts_.misses;
      state.interrupted = state.last_track.has_value();
      continue;
    }
    ++counts_.matches;
    ++state.matched_frames;
    if (state.last_track && *state.last_track != match->second) {
      ++counts_.id_switches;
    }
    if (state.interrupted) {
      ++counts_.fragmentations;
      state.interrupted = false;
    }
    state.last_track = match->second;
  }
  for (auto& [object, state] : truths_) {
    state.matched_in_previous_frame = track_of.count(object) > 0;
  }
  counts_.false_positives += frame_hypotheses - track_of.size();
}

TrackingResult TrackingMetrics::result() const {
  TrackingResult result = counts_;
  result.mota =
      result.ground_truth == 0
          ? 0.0
          : 1.0 - static_cast<double>(result.misses + result.false_positives + result.id_switches) /
                      static_cast<double>(result.ground_truth);
  result.truth_trajectories = truths_.size();
  result.track_trajectories = track_frames_.size();
  for (const auto& entry : truths_) {
    const double tracked = ratio(entry.second.matched_frames, entry.second.frames);
    if (tracked >= params_.mostly_tracked_fraction) {
      ++result.mostly_tracked;
    } else if (tracked < params_.mostly_lost_fraction) {
      ++result.mostly_lost;
    } else {
      ++result.partially_tracked;
    }
  }
  // Ristani et al.: the truth ↔ track bijection minimising IDFN + IDFP. Both are totals minus
  // IDTP, so it is the one maximising the frames of correspondence its pairs share.
  std::vector<std::string> objects, tracks;
  for (const auto& entry : truths_) {
    objects.push_back(entry.first);
  }
  for (const auto& entry : track_frames_) {
    tracks.push_back(entry.first);
  }
  std::vector<std::vector<double>> cost(objects.size(), std::vector<double>(tracks.size(), 0.0));
  for (const auto& [pair, frames] : common_frames_) {
    const auto row = std::lower_bound(objects.begin(), objects.end(), pair.first);
    const auto column = std::lower_bound(tracks.begin(), tracks.end(), pair.second);
    cost[static_cast<std::size_t>(row - objects.begin())]
        [static_cast<std::size_t>(column - tracks.begin())] = -static_cast<double>(frames);
  }
  const std::vector<std::ptrdiff_t> assigned = assignMinCost(cost);
  for (std::size_t i = 0; i < objects.size(); ++i) {
    if (assigned[i] == kUnassigned) {
      continue;
    }
    const std::string& track = tracks[static_cast<std::size_t>(assigned[i])];
    const auto common = common_frames_.find({objects[i], track});
    if (common != common_frames_.end()) {
      result.idtp += common->second;
      result.track_of_truth[objects[i]] = track;
    }
  }
  result.idfn = result.ground_truth - result.idtp;
  result.idfp = result.hypotheses - result.idtp;
  result.idp = ratio(result.idtp, result.idtp + result.idfp);
  result.idr = ratio(result.idtp, result.idtp + result.idfn);
  result.idf1 = ratio(2 * result.idtp, 2 * result.idtp + result.idfp + result.idfn);
  return result;
}

}  // namespace anchorlab::pipeline
