#include <anchorlab/common/version.hpp>
#include <anchorlab/pipeline/anchor_json.hpp>

namespace anchorlab::pipeline {
namespace {

using nlohmann::json;

json vector3(const Eigen::Vector3d& v) {
  return json::array({v.x(), v.y(), v.z()});
}

}  // namespace

json anchorSummaryJson(const AnchorSummary& anchor) {
  json result = {{"id", anchor.id},
                 {"class", anchor.class_label},
                 {"color", anchor.color_word},
                 {"state", anchoring::anchorStateName(anchor.state)},
                 {"position", vector3(anchor.position_m)},
                 {"size", vector3(anchor.size_m)},
                 {"created", anchor.created_s},
                 {"last_observed", anchor.last_observed_s},
                 {"observations", anchor.observation_count},
                 {"belief", nullptr}};
  if (anchor.merged_with) {
    result["merged_with"] = *anchor.merged_with;
  }
  if (anchor.state == anchoring::AnchorState::kTracked && anchor.belief) {
    const Eigen::Matrix3d& c = anchor.belief->covariance_m2;
    json relations = json::array();
    for (const anchoring::RelationBelief& relation : anchor.belief->relations) {
      relations.push_back({{"relation", relation.relation},
                           {"subject", relation.subject},
                           {"object", relation.object},
                           {"probability", relation.probability}});
    }
    result["belief"] = {
        {"time", anchor.belief->time_s},
        {"mean", vector3(anchor.belief->mean_m)},
        {"stddev", vector3(anchor.belief->stddev_m)},
        {"covariance", json::array({vector3(c.row(0).transpose()), vector3(c.row(1).transpose()),
                                    vector3(c.row(2).transpose())})},
        {"particles", anchor.belief->particle_count},
        {"relations", std::move(relations)}};
  }
  return result;
}

json snapshotAnchorsJson(const Snapshot& snapshot) {
  json anchors = json::array();
  for (const AnchorSummary& anchor : snapshot.anchors) {
    anchors.push_back(anchorSummaryJson(anchor));
  }
  return {{"anchorlab", versionString()},  {"frame", snapshot.frame},
          {"time", snapshot.time_s},       {"matcher", snapshot.matcher},
          {"reasoner", snapshot.reasoner}, {"anchors", std::move(anchors)}};
}

}  // namespace anchorlab::pipeline
