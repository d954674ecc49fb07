// The reasoner over generated games, without the camera and PCL (tests/soak, README "Soak"):
// GAMES generated shell games one after another (seeds from SEED), their true-mask percepts
// through the anchoring system and the DDC reasoner, and after each game one line: the
// anchors of the world model, those the filter still tracks, the reasoning time per frame and
// the distinct particles it stepped (mean and most), which that time follows.
// Shows whether the reasoner's working set stays bounded over a long session.
//
//   anchorlab_soak_reasoner [GAMES [SEED [MAX_DISTINCT]]]
//
// MAX_DISTINCT overrides reasoning.max_distinct (0: no bound), to compare the two in one run.
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <memory>

#include <anchorlab/anchoring/anchoring_system.hpp>
#include <anchorlab/config/config.hpp>
#include <anchorlab/config/stage_params.hpp>
#include <anchorlab/pipeline/ddc_reasoner.hpp>
#include <anchorlab/pipeline/matcher_choice.hpp>
#include <anchorlab/pipeline/replay_runner.hpp>
#include <anchorlab/pipeline/scenario_source.hpp>
#include <anchorlab/sim/shell_game_generator.hpp>

using namespace anchorlab;

int main(int argc, char** argv) {
  const int games = argc > 1 ? std::atoi(argv[1]) : 20;
  const std::uint64_t first = argc > 2 ? std::strtoull(argv[2], nullptr, 10) : 300000;
  const config::StageParams params = config::readStageParams(config::Config::defaults());
  anchoring::AnchoringSystem system(
      params.anchoring, pipeline::chooseMatcher(params.matcher_choice, params.rule_matcher));
  pipeline::DdcReasoner::Params reasoner_params;
  reasoner_params.filter.particles = params.reasoning.particles;
  reasoner_params.max_hidden = params.reasoning.max_hidden;
  reasoner_params.filter.max_distinct =
      argc > 3 ? std::strtoull(argv[3], nullptr, 10) : params.reasoning.max_distinct;
  auto reasoner = std::make_shared<pipeline::DdcReasoner>(reasoner_params);
  pipeline::ReplayRunner runner(system);
  runner.setReasoner(reasoner);
  double offset_s = 0.0;
  std::printf(
      "game seed frames world_anchors tracked reasoning_ms_per_frame "
      "distinct_particles_mean distinct_particles_max\n");
  for (int g = 0; g < games; ++g) {
    const std::uint64_t seed = first + static_cast<std::uint64_t>(g);
    pipeline::ScenarioSource source(sim::shellGameScenario(sim::randomShellGameSpec(seed)), seed,
                                    params.oracle);
    pipeline::PerceptFrame frame;
    double reasoning_ms = 0.0;
    std::size_t frames = 0;
    std::size_t distinct_sum = 0;
    std::size_t distinct_max = 0;
    double last_s = offset_s;
    while (source.next(frame)) {
      frame.time_s += offset_s;
      for (anchoring::Percept& percept : frame.percepts) {
        percept.time_s = frame.time_s;
      }
      last_s = frame.time_s;
      const auto snapshot = runner.process(std::move(frame));
      for (const auto& [stage, ms] : snapshot->stage_ms) {
        if (stage == "reasoning") {
          reasoning_ms += ms;
        }
      }
      ++frames;
      distinct_sum += reasoner->distinctParticles();
      distinct_max = std::max(distinct_max, reasoner->distinctParticles());
    }
    offset_s = last_s + 1.0 / 30;
    std::printf("%d %llu %zu %zu %zu %.1f %.1f %zu\n", g + 1, static_cast<unsigned long long>(seed),
                frames, system.world().anchors().size(), reasoner->trackedCount(),
                frames > 0 ? reasoning_ms / static_cast<double>(frames) : 0.0,
                frames > 0 ? static_cast<double>(distinct_sum) / static_cast<double>(frames) : 0.0,
                distinct_max);
    std::fflush(stdout);
  }
  return 0;
}
