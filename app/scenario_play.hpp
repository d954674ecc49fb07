#pragma once

#include <memory>
#include <optional>

#include <anchorlab/anchoring/matcher.hpp>
#include <anchorlab/config/stage_params.hpp>
#include <anchorlab/perception/perception_pipeline.hpp>
#include <anchorlab/pipeline/reasoner.hpp>
#include <anchorlab/pipeline/run_report.hpp>
#include <anchorlab/sim/scenario.hpp>

namespace anchorlab::app {

/// Plays `scenario` (with `seed` when given) headless through anchoring, with `reasoner` when it
/// is not null, perceived by `perception` or, when that is null, by the simulator's true masks,
/// and returns the run's summary; warnings go to stderr. What the evaluation verbs share.
pipeline::RunSummary playScenario(
    const sim::Scenario& scenario, std::optional<std::uint64_t> seed,
    const config::StageParams& params, const std::shared_ptr<const anchoring::Matcher>& matcher,
    const std::shared_ptr<const perception::PerceptionPipeline>& perception,
    std::shared_ptr<pipeline::Reasoner> reasoner);

/// The first revealed hidden spell of `summary` (the shell game's one question), if any.
const pipeline::HiddenSpell* firstReveal(const pipeline::RunSummary& summary);

}  // namespace anchorlab::app
