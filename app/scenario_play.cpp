#include "scenario_play.hpp"

#include <cstdio>
#include <string>

#include <anchorlab/anchoring/anchoring_system.hpp>
#include <anchorlab/pipeline/replay_runner.hpp>

#include "app_options.hpp"

namespace anchorlab::app {

pipeline::RunSummary playScenario(
    const sim::Scenario& scenario, std::optional<std::uint64_t> seed,
    const config::StageParams& params, const std::shared_ptr<const anchoring::Matcher>& matcher,
    const std::shared_ptr<const perception::PerceptionPipeline>& perception,
    std::shared_ptr<pipeline::Reasoner> reasoner) {
  const std::unique_ptr<pipeline::PerceptSource> source =
      scenarioSource(scenario, seed, params, perception);
  anchoring::AnchoringSystem system(params.anchoring, matcher);
  pipeline::ReplayRunner runner(*source, system);
  runner.setReasoner(std::move(reasoner));
  pipeline::RunReportBuilder report(*source);
  while (!runner.finished()) {
    const std::shared_ptr<const pipeline::Snapshot> snapshot = runner.step();
    for (const std::string& warning : snapshot->warnings) {
      std::fprintf(stderr, "anchorlab: warning: %s\n", warning.c_str());
    }
    report.addFrame(*snapshot);
  }
  return report.summary();
}

const pipeline::HiddenSpell* firstReveal(const pipeline::RunSummary& summary) {
  for (const pipeline::HiddenSpell& spell : summary.hidden_spells) {
    if (spell.revealed_s) {
      return &spell;
    }
  }
  return nullptr;
}

}  // namespace anchorlab::app
