#include "app_options.hpp"

#include <cstdio>

#include <anchorlab/anchoring/matcher_io.hpp>
#include <anchorlab/anchoring/rule_matcher.hpp>
#include <anchorlab/classification/classifier_choice.hpp>
#include <anchorlab/cloud/pcd_sequence_source.hpp>
#include <anchorlab/common/error.hpp>
#include <anchorlab/pipeline/builtin_sequence.hpp>
#include <anchorlab/pipeline/matcher_choice.hpp>
#include <anchorlab/pipeline/scenario_source.hpp>
#include <anchorlab/pipeline/sequence_source.hpp>
#include <anchorlab/sim/builtin_scenarios.hpp>
#include <anchorlab/sim/generated_games_source.hpp>
#include <anchorlab/sim/scenario_frame_source.hpp>

#include "perception_inputs.hpp"
#include "ros_inputs.hpp"

namespace anchorlab::app {

std::optional<int> parseVerbArguments(QCommandLineParser& parser, const QStringList& arguments,
                                      const char* verb) {
  if (!parser.parse(arguments)) {
    std::fprintf(stderr, "anchorlab %s: %s\n", verb, qPrintable(parser.errorText()));
    return 2;
  }
  if (parser.isSet("help")) {
    std::fputs(qPrintable(parser.helpText()), stdout);
    return 0;
  }
  return std::nullopt;
}

int wholeNumber(const QCommandLineParser& parser, const char* name, int fallback, int minimum) {
  if (!parser.isSet(name)) {
    return fallback;
  }
  bool ok = false;
  const int value = parser.value(name).toInt(&ok);
  if (!ok || value < minimum) {
    throw InputError(std::string("--") + name + ": expected a whole number ≥ " +
                     std::to_string(minimum) + ", got '" + parser.value(name).toStdString() + "'");
  }
  return value;
}

std::optional<std::uint64_t> seedFrom(const QCommandLineParser& parser) {
  if (!parser.isSet("seed")) {
    return std::nullopt;
  }
  bool ok = false;
  const std::uint64_t seed = parser.value("seed").toULongLong(&ok);
  if (!ok) {
    throw InputError("--seed: expected a whole number ≥ 0, got '" +
                     parser.value("seed").toStdString() + "'");
  }
  return seed;
}

config::Config configFrom(const QCommandLineParser& parser) {
  return parser.isSet("config")
             ? config::Config::withOverrides(parser.value("config").toStdString())
             : config::Config::defaults();
}

std::vector<sim::Scenario> scenariosFrom(const QStringList& values) {
  std::vector<sim::Scenario> scenarios;
  for (const QString& name : values) {
    if (name == "all") {
      for (const std::string& builtin : sim::builtinScenarioNames()) {
        scenarios.push_back(sim::builtinScenario(builtin));
      }
    } else {
      scenarios.push_back(sim::resolveScenario(name.toStdString()));
    }
  }
  return scenarios;
}

void addCommonOptions(QCommandLineParser& parser) {
  parser.addOption(
      {"config", "YAML file laid over the defaults (resources/config/anchorlab.yaml).", "FILE"});
  parser.addOption({"scenario",
                    "Simulated scenario to play: a shipped one by name (" +
                        QString::fromStdString([] {
                          std::string names;
                          for (const std::string& name : sim::builtinScenarioNames()) {
                            names += (names.empty() ? "" : ", ") + name;
                          }
                          return names;
                        }()) +
                        "), a scenario file (resources/schemas/scenario.schema.json), or "
                        "games:SEED for generated shell games without end, seeds SEED, "
                        "SEED + 1, …; default: " +
                        kDefaultScenario + ".",
                    "NAME|FILE|games:SEED"});
  parser.addOption({"seed", "Redraws the scenario's random parts (shuffles, jitter, noise).", "S"});
  parser.addOption({"percepts",
                    "Percept sequence to play instead of a scenario (JSON Lines, "
                    "resources/schemas/percepts.schema.json); builtin:tabletop is the one "
                    "compiled in.",
                    "FILE"});
  parser.addOption({"sequence",
                    "Recorded RGB-D sequence to play instead of a scenario: a directory written "
                    "by anchorlab record, or of organized XYZRGB(A) .pcd files.",
                    "DIR"});
  addBagOptions(parser);
  parser.addOption({"perception",
                    "How scenario frames become percepts: 'pcl' (PCL's organized segmentation, "
                    "attributes and classifier; the default) or 'oracle' (the simulator's true "
                    "masks, for evaluation).",
                    "pcl|oracle"});
  parser.addOption({"classifier",
                    "The classifier of PCL perception: 'default' (the shipped feature "
                    "classifier), 'none', feature:PATH or dnn:MODEL[,LABELS] (ONNX, Caffe, "
                    "TensorFlow or Darknet through OpenCV dnn); default: "
                    "perception.classifier.model of the configuration.",
                    "CHOICE"});
  parser.addOption({"matcher",
                    "The matcher: a model file (OpenCV FileStorage), 'default' (the shipped "
                    "trained model) or 'rule' (the rule-based fallback); default: "
                    "matching.model of the configuration.",
                    "MODEL|default|rule"});
}

std::string perceptionChoice(const QCommandLineParser& parser) {
  const std::string perception =
      parser.isSet("perception") ? parser.value("perception").toStdString() : "pcl";
  if (perception != "pcl" && perception != "oracle") {
    throw InputError("--perception: expected pcl or oracle, got '" + perception + "'");
  }
  return perception;
}

std::unique_ptr<pipeline::PerceptSource> scenarioSource(
    sim::Scenario scenario, std::optional<std::uint64_t> seed, const config::StageParams& params,
    std::shared_ptr<const perception::PerceptionPipeline> perception) {
  if (!perception) {
    return std::make_unique<pipeline::ScenarioSource>(std::move(scenario), seed, params.oracle);
  }
  return perceivingSource(std::make_unique<sim::ScenarioFrameSource>(std::move(scenario), seed),
                          std::move(perception));
}

InputChoice inputChoiceFrom(const QCommandLineParser& parser) {
  const std::pair<const char*, InputKind> kOptions[] = {{"percepts", InputKind::kPercepts},
                                                        {"sequence", InputKind::kSequence},
                                                        {"bag", InputKind::kBag},
                                                        {"ros", InputKind::kRos},
                                                        {"scenario", InputKind::kScenario}};
  // The simulator is the default input: the shell game, the paper's showcase.
  InputChoice choice{InputKind::kScenario, kDefaultScenario};
  int given = 0;
  for (const auto& [option, kind] : kOptions) {
    if (parser.isSet(option)) {
      choice = {kind, kind == InputKind::kRos ? std::string() : parser.value(option).toStdString()};
      ++given;
    }
  }
  if (given > 1) {
    throw InputError("give one of --percepts, --scenario, --sequence, --bag and --ros");
  }
  return choice;
}

std::unique_ptr<pipeline::PerceptSource> openInput(const InputChoice& input,
                                                   const config::StageParams& params,
                                                   const std::string& perception,
                                                   std::optional<std::uint64_t> seed,
                                                   const QCommandLineParser& parser) {
  if (seed && input.kind != InputKind::kScenario) {
    throw InputError("--seed applies to scenarios only");
  }
  switch (input.kind) {
    case InputKind::kPercepts:
      return std::make_unique<pipeline::SequenceSource>(
          input.value == pipeline::kBuiltinSequenceName
              ? pipeline::builtinSequence()
              : pipeline::readPerceptSequenceFile(input.value));
    case InputKind::kSequence:
      return perceivingSource(std::make_unique<cloud::PcdSequenceSource>(input.value),
                              makePerception(params));
    case InputKind::kBag:
      return perceivingSource(bagFramesAt(input.value, parser), makePerception(params));
    case InputKind::kRos:
      return perceivingSource(rosFrames(parser), makePerception(params));
    case InputKind::kScenario:
      break;
  }
  if (const std::optional<std::uint64_t> first = sim::generatedGamesSeed(input.value)) {
    if (perception == "oracle" || seed) {
      throw InputError("--scenario " + input.value +
                       ": generated games take PCL perception and their own seeds");
    }
    return perceivingSource(std::make_unique<sim::GeneratedGamesSource>(*first),
                            makePerception(params));
  }
  return scenarioSource(sim::resolveScenario(input.value), seed, params,
                        perception == "oracle" ? nullptr : makePerception(params));
}

CommonInputs loadCommonInputs(const QCommandLineParser& parser) {
  CommonInputs inputs;
  const config::Config config = configFrom(parser);
  inputs.params = config::readStageParams(config);
  if (parser.isSet("classifier")) {
    inputs.params.classifier.model = parser.value("classifier").toStdString();
    classification::checkClassifierModel(inputs.params.classifier.model, "--classifier");
  }
  const InputChoice input = inputChoiceFrom(parser);
  const std::string perception = perceptionChoice(parser);
  if (parser.isSet("perception") && input.kind != InputKind::kScenario && perception == "oracle") {
    throw InputError("--perception oracle needs a scenario: only the simulator knows the truth");
  }
  inputs.seed = seedFrom(parser);
  inputs.source = openInput(input, inputs.params, perception, inputs.seed, parser);
  inputs.matcher =
      pipeline::chooseMatcher(parser.isSet("matcher") ? parser.value("matcher").toStdString()
                                                      : inputs.params.matcher_choice,
                              inputs.params.rule_matcher);
  return inputs;
}

}  // namespace anchorlab::app
