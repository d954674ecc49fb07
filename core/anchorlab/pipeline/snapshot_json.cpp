#include <anchorlab/common/error.hpp>
#include <anchorlab/pipeline/anchor_json.hpp>
#include <anchorlab/pipeline/snapshot_json.hpp>

namespace anchorlab::pipeline {
namespace {

using nlohmann::json;

Eigen::Vector3d vector3From(const json& value) {
  return {value.at(0).get<double>(), value.at(1).get<double>(), value.at(2).get<double>()};
}

anchoring::SimilarityVector similaritiesFrom(const json& value) {
  anchoring::SimilarityVector result{};
  for (int i = 0; i < anchoring::kFeatureCount; ++i) {
    result[static_cast<std::size_t>(i)] =
        value.at(anchoring::featureName(static_cast<anchoring::Feature>(i))).get<double>();
  }
  return result;
}

anchoring::AnchoringAction actionFrom(const std::string& name) {
  for (const anchoring::AnchoringAction action :
       {anchoring::AnchoringAction::kAcquire, anchoring::AnchoringAction::kReacquire,
        anchoring::AnchoringAction::kTrack}) {
    if (name == anchoring::anchoringActionName(action)) {
      return action;
    }
  }
  throw std::invalid_argument("unknown action '" + name + "'");
}

anchoring::AnchorState stateFrom(const std::string& name) {
  for (const anchoring::AnchorState state :
       {anchoring::AnchorState::kObserved, anchoring::AnchorState::kTracked,
        anchoring::AnchorState::kLost}) {
    if (name == anchoring::anchorStateName(state)) {
      return state;
    }
  }
  throw std::invalid_argument("unknown anchor state '" + name + "'");
}

std::optional<std::string> optionalString(const json& value) {
  return value.is_null() ? std::nullopt : std::optional<std::string>(value.get<std::string>());
}

anchoring::TrackBelief beliefFrom(const json& value) {
  anchoring::TrackBelief belief;
  belief.time_s = value.at("time").get<double>();
  belief.mean_m = vector3From(value.at("mean"));
  belief.stddev_m = vector3From(value.at("stddev"));
  for (int row = 0; row < 3; ++row) {
    belief.covariance_m2.row(row) = vector3From(value.at("covariance").at(row)).transpose();
  }
  belief.particle_count = value.at("particles").get<std::size_t>();
  for (const json& relation : value.at("relations")) {
    belief.relations.push_back(
        {relation.at("relation").get<std::string>(), relation.at("subject").get<std::string>(),
         relation.at("object").get<std::string>(), relation.at("probability").get<double>()});
  }
  return belief;
}

AnchorSummary anchorFrom(const json& value) {
  AnchorSummary anchor;
  anchor.id = value.at("id").get<std::string>();
  anchor.class_label = value.at("class").get<std::string>();
  anchor.color_word = value.at("color").get<std::string>();
  anchor.state = stateFrom(value.at("state").get<std::string>());
  anchor.position_m = vector3From(value.at("position"));
  anchor.size_m = vector3From(value.at("size"));
  anchor.created_s = value.at("created").get<double>();
  anchor.last_observed_s = value.at("last_observed").get<double>();
  anchor.observation_count = value.at("observations").get<std::size_t>();
  if (!value.at("belief").is_null()) {
    anchor.belief = beliefFrom(value.at("belief"));
  }
  if (value.contains("merged_with")) {
    anchor.merged_with = value.at("merged_with").get<std::string>();
  }
  return anchor;
}

anchoring::AnchoringEvent eventFrom(const json& value, const std::string& source) {
  anchoring::AnchoringEvent event;
  event.frame = value.at("frame").get<std::size_t>();
  event.time_s = value.at("time").get<double>();
  event.action = actionFrom(value.at("action").get<std::string>());
  event.anchor_id = value.at("anchor").get<std::string>();
  event.percept_id = optionalString(value.at("percept")).value_or("");
  if (!value.at("candidate").is_null()) {
    event.pair = candidateFromJson({{"anchor", value.at("candidate")},
                                    {"similarities", value.at("similarities")},
                                    {"score", value.at("score")}},
                                   source);
  }
  return event;
}

json outlinesJson(const FrameView& view) {
  json outlines = json::array();
  for (const PerceptOutline& outline : view.outlines) {
    json contours = json::array();
    for (const std::vector<cv::Point>& contour : outline.contours) {
      json points = json::array();
      for (const cv::Point& point : contour) {
        points.push_back(json::array({point.x, point.y}));
      }
      contours.push_back(std::move(points));
    }
    const cv::Rect& box = outline.box;
    outlines.push_back({{"percept", outline.percept_id},
                        {"box", json::array({box.x, box.y, box.width, box.height})},
                        {"contours", std::move(contours)}});
  }
  return outlines;
}

json viewJson(const FrameView& view) {
  json pose = json::array();
  for (int row = 0; row < 4; ++row) {
    json values = json::array();
    for (int col = 0; col < 4; ++col) {
      values.push_back(view.camera_to_target.matrix()(row, col));
    }
    pose.push_back(std::move(values));
  }
  json table = json::array();
  for (const Eigen::Vector2d& corner : view.table_xy) {
    table.push_back(json::array({corner.x(), corner.y()}));
  }
  return {{"target_frame", view.target_frame},
          {"camera_to_target", std::move(pose)},
          {"table_xy", std::move(table)},
          {"outlines", outlinesJson(view)}};
}

json pointsJson(const std::vector<Eigen::Vector3d>& points) {
  json list = json::array();
  for (const Eigen::Vector3d& p : points) {
    list.push_back(json::array({p.x(), p.y(), p.z()}));
  }
  return list;
}

std::vector<Eigen::Vector3d> pointsFrom(const json& list) {
  std::vector<Eigen::Vector3d> points;
  for (const json& p : list) {
    points.emplace_back(p.at(0).get<double>(), p.at(1).get<double>(), p.at(2).get<double>());
  }
  return points;
}

std::shared_ptr<const WorkspacePrism> workspaceFrom(const json& value) {
  auto prism = std::make_shared<WorkspacePrism>();
  prism->base = pointsFrom(value.at("base"));
  prism->top = pointsFrom(value.at("top"));
  if (prism->base.size() != prism->top.size()) {
    throw InputError("workspace: base and top have different corner counts");
  }
  prism->max_distance_m = value.at("max_distance_m").get<double>();
  prism->area_m2 = value.at("area_m2").get<double>();
  prism->camera_height_m = value.at("camera_height_m").get<double>();
  prism->estimated_at_s = value.at("estimated_at").get<double>();
  prism->description = value.at("description").get<std::string>();
  return prism;
}

std::shared_ptr<FrameView> viewFrom(const json& value) {
  auto view = std::make_shared<FrameView>();
  view->target_frame = value.at("target_frame").get<std::string>();
  for (int row = 0; row < 4; ++row) {
    for (int col = 0; col < 4; ++col) {
      view->camera_to_target.matrix()(row, col) =
          value.at("camera_to_target").at(row).at(col).get<double>();
    }
  }
  for (const json& corner : value.at("table_xy")) {
    view->table_xy.emplace_back(corner.at(0).get<double>(), corner.at(1).get<double>());
  }
  for (const json& outline : value.at("outlines")) {
    PerceptOutline made;
    made.percept_id = outline.at("percept").get<std::string>();
    const json& box = outline.at("box");
    made.box = cv::Rect(box.at(0).get<int>(), box.at(1).get<int>(), box.at(2).get<int>(),
                        box.at(3).get<int>());
    for (const json& contour : outline.at("contours")) {
      std::vector<cv::Point> points;
      for (const json& point : contour) {
        points.emplace_back(point.at(0).get<int>(), point.at(1).get<int>());
      }
      made.contours.push_back(std::move(points));
    }
    view->outlines.push_back(std::move(made));
  }
  return view;
}

/// Runs `parse`, turning nlohmann's and our own parse errors into one InputError line.
template <typename Parse>
auto parsed(const std::string& source, const char* what, Parse parse) {
  try {
    return parse();
  } catch (const json::exception& e) {
    throw InputError(source + ": not a valid " + what + ": " + e.what());
  } catch (const std::invalid_argument& e) {
    throw InputError(source + ": not a valid " + what + ": " + e.what());
  }
}

}  // namespace

json similaritiesJson(const anchoring::SimilarityVector& similarities) {
  json result = json::object();
  for (int i = 0; i < anchoring::kFeatureCount; ++i) {
    result[anchoring::featureName(static_cast<anchoring::Feature>(i))] =
        similarities[static_cast<std::size_t>(i)];
  }
  return result;
}

json eventJson(const anchoring::AnchoringEvent& event) {
  json result = {{"frame", event.frame},
                 {"time", event.time_s},
                 {"action", anchoring::anchoringActionName(event.action)},
                 {"anchor", event.anchor_id},
                 {"percept", event.percept_id.empty() ? json(nullptr) : json(event.percept_id)},
                 {"candidate", nullptr},
                 {"similarities", nullptr},
                 {"score", nullptr}};
  if (event.pair) {
    result["candidate"] = event.pair->anchor_id;
    result["similarities"] = similaritiesJson(event.pair->similarities);
    result["score"] = event.pair->score;
  }
  return result;
}

json candidateJson(const anchoring::Candidate& candidate) {
  return {{"anchor", candidate.anchor_id},
          {"similarities", similaritiesJson(candidate.similarities)},
          {"score", candidate.score}};
}

json decisionJson(const learning::Decision& decision) {
  json candidates = json::array();
  for (const learning::Decision::Candidate& candidate : decision.candidates) {
    candidates.push_back({{"anchor", candidate.anchor_id},
                          {"similarities", similaritiesJson(candidate.similarities)},
                          {"label", candidate.label}});
  }
  return {{"annotator", decision.annotator},
          {"session", decision.session},
          {"frame_time", decision.frame_time_s},
          {"percept", decision.percept_id},
          {"k", decision.k_s},
          {"candidates", std::move(candidates)}};
}

json frameJson(const Snapshot& snapshot, const std::vector<std::string>& truth_ids) {
  json truth = json::object();
  for (const std::string& id : truth_ids) {
    truth[id] = nullptr;
  }
  json percepts = json::array();
  for (const PerceptOutcome& outcome : snapshot.percepts) {
    percepts.push_back({{"id", outcome.percept_id},
                        {"truth_id", outcome.truth_id ? json(*outcome.truth_id) : json(nullptr)},
                        {"anchor", outcome.anchor_id},
                        {"action", anchoring::anchoringActionName(outcome.action)},
                        {"size", {outcome.size_m.x(), outcome.size_m.y(), outcome.size_m.z()}}});
    if (outcome.truth_id) {
      truth[*outcome.truth_id] = outcome.anchor_id;
    }
  }
  json anchors = json::array();
  for (const AnchorSummary& anchor : snapshot.anchors) {
    anchors.push_back(anchorSummaryJson(anchor));
  }
  return {{"frame", snapshot.frame},
          {"time", snapshot.time_s},
          {"percepts", std::move(percepts)},
          {"truth", std::move(truth)},
          {"anchors", std::move(anchors)}};
}

json liveSnapshotJson(const Snapshot& snapshot) {
  json document = frameJson(snapshot, {});
  json events = json::array();
  for (const anchoring::AnchoringEvent& event : snapshot.events) {
    events.push_back(eventJson(event));
  }
  json stages = json::array();
  for (const auto& [stage, ms] : snapshot.stage_ms) {
    stages.push_back({{"stage", stage}, {"ms", ms}});
  }
  document["frames_total"] = snapshot.frame_total;
  document["events"] = std::move(events);
  document["matcher"] = snapshot.matcher;
  document["reasoner"] = snapshot.reasoner;
  document["warnings"] = snapshot.warnings;
  document["stage_ms"] = std::move(stages);
  document["skipped_frames"] = snapshot.skipped_frames;
  document["view"] = snapshot.view ? viewJson(*snapshot.view) : json(nullptr);
  document["workspace"] = snapshot.workspace ? workspaceJson(*snapshot.workspace) : json(nullptr);
  return document;
}

json workspaceJson(const WorkspacePrism& prism) {
  return {{"base", pointsJson(prism.base)},
          {"top", pointsJson(prism.top)},
          {"max_distance_m", prism.max_distance_m},
          {"area_m2", prism.area_m2},
          {"camera_height_m", prism.camera_height_m},
          {"estimated_at", prism.estimated_at_s},
          {"description", prism.description}};
}

Snapshot snapshotFromJson(const json& document, const std::string& source) {
  return parsed(source, "snapshot", [&] {
    Snapshot snapshot;
    snapshot.frame = document.at("frame").get<std::size_t>();
    snapshot.frame_total = document.at("frames_total").get<std::size_t>();
    snapshot.time_s = document.at("time").get<double>();
    for (const json& percept : document.at("percepts")) {
      snapshot.percepts.push_back({percept.at("id").get<std::string>(),
                                   optionalString(percept.at("truth_id")),
                                   percept.at("anchor").get<std::string>(),
                                   actionFrom(percept.at("action").get<std::string>())});
      // Older nodes send no size.
      if (const auto size = percept.find("size"); size != percept.end()) {
        const std::vector<double> extents = size->get<std::vector<double>>();
        if (extents.size() == 3) {
          snapshot.percepts.back().size_m = {extents[0], extents[1], extents[2]};
        }
      }
    }
    for (const json& anchor : document.at("anchors")) {
      snapshot.anchors.push_back(anchorFrom(anchor));
    }
    for (const json& event : document.at("events")) {
      snapshot.events.push_back(eventFrom(event, source));
    }
    snapshot.matcher = document.at("matcher").get<std::string>();
    snapshot.reasoner = document.at("reasoner").get<std::string>();
    snapshot.warnings = document.at("warnings").get<std::vector<std::string>>();
    for (const json& stage : document.at("stage_ms")) {
      snapshot.stage_ms.emplace_back(stage.at("stage").get<std::string>(),
                                     stage.at("ms").get<double>());
    }
    // Written since issue 16; older nodes leave it out.
    snapshot.skipped_frames = document.value("skipped_frames", std::size_t{0});
    // Written since issue 17; older nodes leave it out.
    if (document.contains("workspace") && !document.at("workspace").is_null()) {
      snapshot.workspace = workspaceFrom(document.at("workspace"));
    }
    if (!document.at("view").is_null()) {
      auto view = viewFrom(document.at("view"));
      view->workspace = snapshot.workspace;
      snapshot.view = std::move(view);
    }
    return snapshot;
  });
}

anchoring::Candidate candidateFromJson(const json& value, const std::string& source) {
  return parsed(source, "candidate", [&] {
    return anchoring::Candidate{value.at("anchor").get<std::string>(),
                                similaritiesFrom(value.at("similarities")),
                                value.at("score").get<double>()};
  });
}

learning::Decision decisionFromJson(const json& value, const std::string& source) {
  return parsed(source, "decision", [&] {
    learning::Decision decision;
    decision.annotator = value.at("annotator").get<std::string>();
    decision.session = value.at("session").get<std::string>();
    decision.frame_time_s = value.at("frame_time").get<double>();
    decision.percept_id = value.at("percept").get<std::string>();
    decision.k_s = value.at("k").get<double>();
    for (const json& candidate : value.at("candidates")) {
      decision.candidates.push_back({candidate.at("anchor").get<std::string>(),
                                     similaritiesFrom(candidate.at("similarities")),
                                     candidate.at("label").get<int>()});
    }
    return decision;
  });
}

}  // namespace anchorlab::pipeline
