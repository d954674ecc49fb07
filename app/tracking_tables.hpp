#pragma once

#include <string>

#include <nlohmann/json.hpp>

#include <anchorlab/pipeline/run_report.hpp>

namespace anchorlab::app {

/// One input's figures for `anchorlab eval-tracking` (schema eval-tracking.schema.json,
/// `results[]`): frames, anchors, the home-made identity counts, the tracking metrics and the
/// first hidden spell's outcome; `seconds` is how long it played.
nlohmann::json caseJson(const std::string& name, const pipeline::RunSummary& summary,
                        double seconds);

/// The pooled figures of `results` (caseJson objects; those with a "game" are the generated
/// shell games, the others the scenarios): counts summed, MOTA and IDF1 recomputed from the
/// summed counts, switches per 1000 frames, and the share of games whose holder was believed
/// right and whose hidden object was re-acquired under its old anchor.
nlohmann::json trackingTotals(const nlohmann::json& results);

/// The Markdown tables and the summary lines `eval-tracking` prints for `document`
/// (with "results" and "totals").
std::string trackingTables(const nlohmann::json& document);

}  // namespace anchorlab::app
