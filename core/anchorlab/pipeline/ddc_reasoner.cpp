#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdio>

#include <anchorlab/pipeline/ddc_reasoner.hpp>

namespace anchorlab::pipeline {
namespace {

using reasoning::DdcFilter;

std::string numberList(const Eigen::Vector3d& v) {
  char text[96];
  std::snprintf(text, sizeof text, "[%.6f, %.6f, %.6f]", v.x(), v.y(), v.z());
  return text;
}

std::string number(double value) {
  char text[32];
  std::snprintf(text, sizeof text, "%.6f", value);
  return text;
}

bool isIdCharacter(char c) {
  return std::isalnum(static_cast<unsigned char>(c)) != 0 || c == '_' || c == '-';
}

// One argument of a fact: an atom, quoted or not.
std::string unquotedAtom(std::string text) {
  while (!text.empty() && text.front() == ' ') {
    text.erase(text.begin());
  }
  if (text.size() >= 2 && text.front() == '\'' && text.back() == '\'') {
    std::string out;
    for (std::size_t i = 1; i + 1 < text.size(); ++i) {
      if (text[i] == '\\' && i + 2 < text.size()) {
        ++i;
      }
      out += text[i];
    }
    return out;
  }
  return text;
}

// Weighted mean, covariance and particles of one variable's column of `table`: only the
// particles that define it count, their weights renormalised.
bool beliefFromColumn(const reasoning::ParticleTable& table, std::size_t variable,
                      anchoring::TrackBelief& belief) {
  double total = 0.0;
  for (std::size_t p = 0; p < table.particles(); ++p) {
    const Eigen::Vector3d position(table.value(p, variable, 0), table.value(p, variable, 1),
                                   table.value(p, variable, 2));
    if (!position.allFinite() || table.weights[p] <= 0.0) {
      continue;
    }
    belief.particles.push_back({position, table.weights[p]});
    total += table.weights[p];
  }
  if (belief.particles.empty() || total <= 0.0) {
    return false;
  }
  Eigen::Vector3d mean = Eigen::Vector3d::Zero();
  for (anchoring::WeightedPosition& particle : belief.particles) {
    particle.weight /= total;
    mean += particle.weight * particle.position_m;
  }
  Eigen::Matrix3d covariance = Eigen::Matrix3d::Zero();
  for (const anchoring::WeightedPosition& particle : belief.particles) {
    const Eigen::Vector3d d = particle.position_m - mean;
    covariance += particle.weight * d * d.transpose();
  }
  belief.mean_m = mean;
  belief.covariance_m2 = covariance;
  belief.stddev_m = covariance.diagonal().cwiseMax(0.0).cwiseSqrt();
  belief.particle_count = belief.particles.size();
  return true;
}

}  // namespace

DdcReasoner::DdcReasoner(Params params)
    : params_(std::move(params)), filter_(params_.model, params_.filter) {}

std::string DdcReasoner::description() const {
  return "DDC particle filter (" + std::to_string(params_.filter.particles) + " particles, " +
         std::to_string(params_.filter.threads) + " thread" +
         (params_.filter.threads == 1 ? "" : "s") + ", at most " +
         std::to_string(params_.max_hidden) + " hidden" +
         (params_.filter.max_distinct > 0
              ? " and " + std::to_string(params_.filter.max_distinct) + " distinct"
              : std::string()) +
         ", seed " +
         std::to_string(params_.filter.seed) + ", " + params_.model + ")";
}

std::vector<std::pair<std::string, anchoring::TrackBelief>> DdcReasoner::update(
    const anchoring::PermanentWorldModel& world, double time_s) {
  // The stream time, which the model measures how long an anchor has been hidden by.
  std::vector<std::string> evidence = {"observation(clock) ~= " + number(time_s)};
  std::vector<const anchoring::Anchor*> hidden;
  for (const anchoring::Anchor& anchor : world.anchors()) {
    const std::string atom = DdcFilter::atom(anchor.id);
    ids_.insert(anchor.id);
    if (anchor.last_observed_s == time_s) {
      const anchoring::Percept& percept = anchor.latest;
      evidence.push_back("observation(pos(" + atom + ")) ~= " + numberList(percept.position_m));
      evidence.push_back("observation(attributes(" + atom + ")) ~= attributes(" +
                         DdcFilter::atom(percept.class_label) + ", " +
                         DdcFilter::atom(percept.color_word) + ", " + numberList(percept.size_m) +
                         ")");
      known_.insert(anchor.id);
    } else if (known_.count(anchor.id) != 0) {
      hidden.push_back(&anchor);
    }
  }
  // The most recently observed stay hidden, the others are let go; the evidence keeps the world
  // model's order.
  if (hidden.size() > params_.max_hidden) {
    std::vector<const anchoring::Anchor*> newest_first = hidden;
    std::stable_sort(newest_first.begin(), newest_first.end(),
                     [](const anchoring::Anchor* a, const anchoring::Anchor* b) {
                       return a->last_observed_s > b->last_observed_s;
                     });
    for (std::size_t i = params_.max_hidden; i < newest_first.size(); ++i) {
      known_.erase(newest_first[i]->id);
    }
  }
  std::vector<std::string> unseen;
  for (const anchoring::Anchor* anchor : hidden) {
    if (known_.count(anchor->id) != 0) {
      evidence.push_back("observation(unseen(" + DdcFilter::atom(anchor->id) + ")) ~= true");
      unseen.push_back(anchor->id);
    }
  }
  filter_.step(evidence);
  return beliefsAbout(unseen, time_s);
}

std::vector<std::pair<std::string, anchoring::TrackBelief>> DdcReasoner::beliefsAbout(
    const std::vector<std::string>& ids, double time_s) {
  std::vector<std::pair<std::string, anchoring::TrackBelief>> beliefs;
  if (ids.empty()) {
    return beliefs;
  }
  std::vector<std::string> variables;
  for (const std::string& id : ids) {
    variables.push_back("pos(" + DdcFilter::atom(id) + ")");
  }
  const reasoning::ParticleTable table = filter_.particleValues(variables, 3);
  for (std::size_t v = 0; v < ids.size(); ++v) {
    anchoring::TrackBelief belief;
    belief.time_s = time_s;
    if (!beliefFromColumn(table, v, belief)) {
      known_.erase(ids[v]);  // no particle places it any more: the model let it go
      continue;
    }
    for (const reasoning::QueryAnswer& answer : filter_.relations(ids[v])) {
      anchoring::RelationBelief relation;
      if (parseRelation(answer.instance, relation)) {
        relation.probability = answer.probability;
        belief.relations.push_back(std::move(relation));
      }
    }
    beliefs.emplace_back(ids[v], std::move(belief));
  }
  return beliefs;
}

std::vector<ReasonerAnswer> DdcReasoner::query(const std::string& goal) const {
  std::vector<ReasonerAnswer> answers;
  for (const reasoning::QueryAnswer& answer : filter_.query(quoteAnchorIds(goal, ids_))) {
    answers.push_back({unquoteAnchorIds(answer.instance, ids_), answer.probability});
  }
  return answers;
}

std::string quoteAnchorIds(const std::string& goal, const std::set<std::string>& ids) {
  std::vector<std::string> longest_first(ids.begin(), ids.end());
  std::sort(longest_first.begin(), longest_first.end(),
            [](const std::string& a, const std::string& b) { return a.size() > b.size(); });
  std::string out;
  bool quoted = false;
  for (std::size_t i = 0; i < goal.size();) {
    if (goal[i] == '\'' || goal[i] == '"') {
      quoted = !quoted;
    }
    bool replaced = false;
    if (!quoted && (i == 0 || !isIdCharacter(goal[i - 1]))) {
      for (const std::string& id : longest_first) {
        const std::size_t end = i + id.size();
        if (goal.compare(i, id.size(), id) == 0 &&
            (end == goal.size() || !isIdCharacter(goal[end]))) {
          out += DdcFilter::atom(id);
          i = end;
          replaced = true;
          break;
        }
      }
    }
    if (!replaced) {
      out += goal[i++];
    }
  }
  return out;
}

std::string unquoteAnchorIds(std::string text, const std::set<std::string>& ids) {
  for (const std::string& id : ids) {
    const std::string quoted = DdcFilter::atom(id);
    for (std::size_t at = text.find(quoted); at != std::string::npos;
         at = text.find(quoted, at + id.size())) {
      text.replace(at, quoted.size(), id);
    }
  }
  return text;
}

bool parseRelation(const std::string& text, anchoring::RelationBelief& relation) {
  const std::size_t open = text.find('(');
  if (open == std::string::npos || text.empty() || text.back() != ')') {
    return false;
  }
  // Split the two arguments at the comma outside quotes.
  bool quoted = false;
  std::size_t comma = std::string::npos;
  for (std::size_t i = open + 1; i + 1 < text.size(); ++i) {
    if (text[i] == '\\' && quoted) {
      ++i;
    } else if (text[i] == '\'') {
      quoted = !quoted;
    } else if (text[i] == ',' && !quoted) {
      if (comma != std::string::npos) {
        return false;  // more than two arguments
      }
      comma = i;
    } else if ((text[i] == '(' || text[i] == '[') && !quoted) {
      return false;  // a compound argument: not a relation between anchors
    }
  }
  if (comma == std::string::npos) {
    return false;
  }
  relation.relation = text.substr(0, open);
  relation.subject = unquotedAtom(text.substr(open + 1, comma - open - 1));
  relation.object = unquotedAtom(text.substr(comma + 1, text.size() - comma - 2));
  return true;
}

}  // namespace anchorlab::pipeline
