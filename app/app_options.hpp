#pragma once

#include <cstdint>
#include <memory>
#include <optional>
#include <string>

#include <QCommandLineParser>

#include <anchorlab/anchoring/matcher.hpp>
#include <anchorlab/config/stage_params.hpp>
#include <anchorlab/perception/perception_pipeline.hpp>
#include <anchorlab/pipeline/percept_source.hpp>
#include <anchorlab/sim/scenario.hpp>

namespace anchorlab::app {

/// The scenario played when no input is given.
inline constexpr const char* kDefaultScenario = "shell-game";

/// What every verb shares: configuration, input and matcher, resolved from the command line.
struct CommonInputs {
  config::StageParams params;
  std::unique_ptr<pipeline::PerceptSource> source;
  std::shared_ptr<const anchoring::Matcher> matcher;
};

/// Parses the command line of `verb` (e.g. "run"). A bad one is one line on stderr,
/// "anchorlab VERB: problem", and exit code 2; --help prints the help and exit code 0; both are
/// returned for the verb to return. Nothing is returned when the verb should go on.
std::optional<int> parseVerbArguments(QCommandLineParser& parser, const QStringList& arguments,
                                      const char* verb);

/// The defaults with the --config file of `parser` laid over them, when one is given.
/// Throws InputError naming the file or key.
config::Config configFrom(const QCommandLineParser& parser);

/// The scenarios `values` name: a shipped one by name, a scenario file, or "all" (every shipped
/// scenario). Throws InputError for one that does not resolve.
std::vector<sim::Scenario> scenariosFrom(const QStringList& values);

/// Adds --config, --scenario, --seed, --percepts, --sequence, --perception and --matcher to
/// `parser`.
void addCommonOptions(QCommandLineParser& parser);

/// --perception: "pcl" (the default) or "oracle". Throws InputError for anything else.
std::string perceptionChoice(const QCommandLineParser& parser);

/// `scenario` as percepts: rendered and perceived by `perception`, or, when `perception` is
/// null, the oracle's true masks (params.oracle).
std::unique_ptr<pipeline::PerceptSource> scenarioSource(
    sim::Scenario scenario, std::optional<std::uint64_t> seed, const config::StageParams& params,
    std::shared_ptr<const perception::PerceptionPipeline> perception);

/// Loads the configuration, the input (a --percepts file, a --sequence directory, else a
/// --scenario rendered by the simulator, by default the shell game, perceived by PCL or the
/// oracle) and the matcher (the --matcher model, else matching.model of the configuration).
/// Throws InputError naming the file and what is wrong.
CommonInputs loadCommonInputs(const QCommandLineParser& parser);

}  // namespace anchorlab::app
