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
  /// --seed, for the scenarios the window opens later.
  std::optional<std::uint64_t> seed;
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

/// Option `name` of `parser` as a whole number ≥ `minimum`, `fallback` when it is not given.
/// Throws InputError "--NAME: expected a whole number ≥ MIN, got 'X'".
int wholeNumber(const QCommandLineParser& parser, const char* name, int fallback, int minimum);

/// --seed of `parser`, when given. Throws InputError for anything but a whole number ≥ 0.
std::optional<std::uint64_t> seedFrom(const QCommandLineParser& parser);

/// --perception: "pcl" (the default) or "oracle". Throws InputError for anything else.
std::string perceptionChoice(const QCommandLineParser& parser);

/// `scenario` as percepts: rendered and perceived by `perception`, or, when `perception` is
/// null, the oracle's true masks (params.oracle).
std::unique_ptr<pipeline::PerceptSource> scenarioSource(
    sim::Scenario scenario, std::optional<std::uint64_t> seed, const config::StageParams& params,
    std::shared_ptr<const perception::PerceptionPipeline> perception);

/// The kinds of input a run or the window plays.
enum class InputKind { kScenario, kSequence, kPercepts, kBag, kRos };
/// An input: its kind and its name, file or directory (empty for kRos).
struct InputChoice {
  InputKind kind = InputKind::kScenario;
  std::string value;
};

/// The input the command line names: --percepts, --sequence, --bag or --ros, else --scenario,
/// else the shell game. Throws InputError when more than one is given.
InputChoice inputChoiceFrom(const QCommandLineParser& parser);

/// Makes `input`'s percept source: perceived by PCL (or, for a scenario with `perception`
/// "oracle", by the simulator's true masks), with `seed` for a scenario; bag topics and the
/// --ros timeout come from `parser`. Throws InputError naming the file, or for a seed given to
/// anything but a scenario.
std::unique_ptr<pipeline::PerceptSource> openInput(const InputChoice& input,
                                                   const config::StageParams& params,
                                                   const std::string& perception,
                                                   std::optional<std::uint64_t> seed,
                                                   const QCommandLineParser& parser);

/// Loads the configuration, the input (a --percepts file, a --sequence directory, else a
/// --scenario rendered by the simulator, by default the shell game, perceived by PCL or the
/// oracle) and the matcher (the --matcher model, else matching.model of the configuration).
/// Throws InputError naming the file and what is wrong.
CommonInputs loadCommonInputs(const QCommandLineParser& parser);

}  // namespace anchorlab::app
