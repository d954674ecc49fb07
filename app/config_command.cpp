#include "config_command.hpp"

#include <cstdio>
#include <exception>
#include <optional>

#include <QCommandLineParser>

#include <anchorlab/config/stage_params.hpp>

#include "app_options.hpp"

namespace anchorlab::app {

int configCommand(const QStringList& arguments) {
  QCommandLineParser parser;
  parser.setApplicationDescription(
      "Checks a configuration and prints every key with the value in force: the defaults "
      "(resources/config/anchorlab.yaml) with FILE laid over them.");
  parser.addHelpOption();
  parser.addPositionalArgument("config", "The config verb.");
  parser.addOption({"config", "YAML file laid over the defaults.", "FILE"});
  if (const std::optional<int> exit = parseVerbArguments(parser, arguments, "config")) {
    return *exit;
  }
  try {
    const config::Config config = configFrom(parser);
    config::readStageParams(config);  // the same checks every other verb makes
    std::fputs(config.dump().c_str(), stdout);
    return 0;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "anchorlab config: %s\n", e.what());
    return 1;
  }
}

}  // namespace anchorlab::app
