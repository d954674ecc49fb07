#include "generate_command.hpp"

#include <cstdio>
#include <exception>
#include <optional>
#include <string>

#include <QCommandLineParser>

#include <anchorlab/common/atomic_file.hpp>
#include <anchorlab/common/error.hpp>
#include <anchorlab/sim/shell_game_generator.hpp>

#include "app_options.hpp"

namespace anchorlab::app {
namespace {

int wholeOption(const QCommandLineParser& parser, const char* name, int low, int high) {
  bool ok = false;
  const int value = parser.value(name).toInt(&ok);
  if (!ok || value < low || value > high) {
    throw InputError(std::string("--") + name + ": expected a whole number from " +
                     std::to_string(low) + " to " + std::to_string(high) + ", got '" +
                     parser.value(name).toStdString() + "'");
  }
  return value;
}

std::string choiceOption(const QCommandLineParser& parser, const char* name,
                         const std::string& first, const std::string& second) {
  const std::string value = parser.value(name).toStdString();
  if (value != first && value != second) {
    throw InputError(std::string("--") + name + ": expected " + first + " or " + second +
                     ", got '" + value + "'");
  }
  return value;
}

/// The ranges of the documented defaults, narrowed to one value by each option given. Every
/// field is still drawn in the same order, so an option changes its own field only.
sim::ShellGameRanges rangesFrom(const QCommandLineParser& parser) {
  sim::ShellGameRanges ranges;
  if (parser.isSet("cups")) {
    ranges.min_cups = ranges.max_cups = wholeOption(parser, "cups", 3, 6);
  }
  if (parser.isSet("swaps")) {
    ranges.min_swaps = ranges.max_swaps = wholeOption(parser, "swaps", 1, 20);
  }
  if (parser.isSet("speed")) {
    bool ok = false;
    const double speed = parser.value("speed").toDouble(&ok);
    if (!ok || !(speed >= 0.5 && speed <= 2.0)) {
      throw InputError("--speed: expected a factor from 0.5 to 2, got '" +
                       parser.value("speed").toStdString() + "'");
    }
    ranges.min_speed = ranges.max_speed = speed;
  }
  if (parser.isSet("colour")) {
    const std::string colour = parser.value("colour").toStdString();
    if (!sim::shellGameColour(colour)) {
      std::string names;
      for (const sim::NamedColour& named : sim::shellGamePalette()) {
        names += (names.empty() ? "" : ", ") + named.name;
      }
      throw InputError("--colour: unknown colour '" + colour + "' (expected one of " + names + ")");
    }
    ranges.cup_colours = {colour};
  }
  if (parser.isSet("layout")) {
    ranges.arc_share = choiceOption(parser, "layout", "row", "arc") == "arc" ? 1.0 : 0.0;
  }
  if (parser.isSet("pairs")) {
    ranges.non_neighbour_share =
        choiceOption(parser, "pairs", "any", "neighbours") == "any" ? 1.0 : 0.0;
  }
  if (parser.isSet("hidden")) {
    ranges.hidden_classes = {choiceOption(parser, "hidden", "block", "ball")};
  }
  return ranges;
}

}  // namespace

int generateCommand(const QStringList& arguments) {
  QCommandLineParser parser;
  parser.setApplicationDescription(
      "Writes a scenario file (resources/schemas/scenario.schema.json) for a seeded variant of "
      "the shell game: 3 to 6 cups of one colour in a row or on an arc, a block or a ball "
      "covered by one of them, 3 to 10 swaps of neighbours only or of any two cups at 0.5x to "
      "2x speed, then every cup lifted and put back in turn. The seed draws every field (README "
      "\"Generated shell games\"); each option below fixes one field and leaves the others as "
      "the seed draws them. Play the file with anchorlab run --scenario FILE.");
  parser.addHelpOption();
  parser.addPositionalArgument("generate", "The generate verb.");
  parser.addPositionalArgument("shell-game", "What to generate (only shell-game so far).");
  parser.addOption({"seed", "The game's seed, a whole number ≥ 0 (required).", "N"});
  parser.addOption({"cups", "Number of cups, 3 to 6.", "N"});
  parser.addOption({"swaps", "Swaps of the shuffle, 1 to 20 (drawn from 3 to 10).", "N"});
  parser.addOption({"speed", "Speed of the shuffle, 0.5 to 2 (1: 1.2 s a swap).", "X"});
  parser.addOption({"colour",
                    "Colour of every cup: red, orange, yellow, green, cyan, blue, "
                    "purple or pink.",
                    "NAME"});
  parser.addOption({"layout", "Cups in a row or on an arc.", "row|arc"});
  parser.addOption({"pairs", "Swaps of any two cups, or of neighbours only.", "any|neighbours"});
  parser.addOption({"hidden", "What the cup covers.", "block|ball"});
  parser.addOption(
      {"out", "Write the scenario to FILE (atomically) instead of printing it.", "FILE"});
  if (const std::optional<int> exit = parseVerbArguments(parser, arguments, "generate")) {
    return *exit;
  }
  const QStringList positional = parser.positionalArguments();
  if (positional.size() != 2 || positional[1] != "shell-game") {
    const std::string problem = positional.size() < 2 ? std::string("say what to generate")
                                : positional.size() > 2
                                    ? "unexpected argument '" + positional[2].toStdString() + "'"
                                    : "unknown kind '" + positional[1].toStdString() + "'";
    std::fprintf(stderr, "anchorlab generate: %s (expected: generate shell-game --seed N)\n",
                 problem.c_str());
    return 2;
  }
  sim::ShellGameSpec spec;
  try {
    if (!parser.isSet("seed")) {
      throw InputError("--seed: missing (every game is drawn from its seed)");
    }
    spec = sim::randomShellGameSpec(*seedFrom(parser), rangesFrom(parser));
  } catch (const std::exception& e) {
    std::fprintf(stderr, "anchorlab generate: %s\n", e.what());
    return 2;
  }
  try {
    const std::string document = sim::shellGameText(spec);
    if (!parser.isSet("out")) {
      std::fputs(document.c_str(), stdout);
      return 0;
    }
    const std::string path = parser.value("out").toStdString();
    writeFileAtomically(path, document);
    std::printf("wrote %s: %s\n", path.c_str(), sim::shellGameScenario(spec).description.c_str());
    return 0;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "anchorlab generate: %s\n", e.what());
    return 1;
  }
}

}  // namespace anchorlab::app
