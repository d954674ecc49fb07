#pragma once

#include <nlohmann/json.hpp>

#include <anchorlab/pipeline/snapshot.hpp>

namespace anchorlab::pipeline {

/// One anchor as the run report writes it (the `anchor` of
/// resources/schemas/run-report.schema.json): id, class, colour, state, position, size, times,
/// observations, and for a tracked anchor its belief (mean, stddev, covariance, particle count,
/// relations).
nlohmann::json anchorSummaryJson(const AnchorSummary& anchor);

/// The anchors of one snapshot, as the window's File ▸ Export anchors writes them
/// (resources/schemas/anchors.schema.json): frame, time, matcher, reasoner and every anchor.
nlohmann::json snapshotAnchorsJson(const Snapshot& snapshot);

}  // namespace anchorlab::pipeline
