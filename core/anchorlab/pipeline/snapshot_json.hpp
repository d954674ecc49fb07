#pragma once

#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include <anchorlab/anchoring/anchoring_event.hpp>
#include <anchorlab/learning/label_store.hpp>
#include <anchorlab/pipeline/snapshot.hpp>

namespace anchorlab::pipeline {

/// The five similarities by feature name ("class", "color", …).
nlohmann::json similaritiesJson(const anchoring::SimilarityVector& similarities);
/// One event as the run report writes it (its `event`).
nlohmann::json eventJson(const anchoring::AnchoringEvent& event);
/// A candidate pair: anchor, similarities and score.
nlohmann::json candidateJson(const anchoring::Candidate& candidate);
/// The labels of one annotation decision (learning::Decision).
nlohmann::json decisionJson(const learning::Decision& decision);

/// One frame as the run report writes it (its `frame`: frame, time, percepts, truth, anchors);
/// `truth_ids` are the input's objects, null where this frame does not see them.
nlohmann::json frameJson(const Snapshot& snapshot, const std::vector<std::string>& truth_ids);

/// A whole snapshot for another process (resources/schemas/live-snapshot.schema.json): the
/// report's frame and, besides, the frame's events, matcher, reasoner, warnings, stage times and
/// what views need besides the images — the camera pose, the table and the segment outlines.
/// Particles are not in it (`anchorlab ros` publishes them as a point cloud).
nlohmann::json liveSnapshotJson(const Snapshot& snapshot);

/// The workspace found from the data (schemas' "workspace"): the prism's rings in the target
/// frame, its reach, area, the camera's height above the support and the estimate's time.
nlohmann::json workspaceJson(const WorkspacePrism& prism);

/// The snapshot a liveSnapshotJson document describes, without particles or images (its view,
/// when the document has one, holds the pose, table and outlines only). Throws InputError
/// naming `source` and the first field that is missing or of the wrong type.
Snapshot snapshotFromJson(const nlohmann::json& document, const std::string& source);

/// The parsers of the pieces above, for the annotation protocol; InputError naming `source`.
anchoring::Candidate candidateFromJson(const nlohmann::json& value, const std::string& source);
learning::Decision decisionFromJson(const nlohmann::json& value, const std::string& source);

}  // namespace anchorlab::pipeline
