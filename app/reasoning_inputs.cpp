#include "reasoning_inputs.hpp"

#include <algorithm>
#include <thread>

#include <anchorlab/common/error.hpp>
#include <anchorlab/pipeline/ddc_reasoner.hpp>

namespace anchorlab::app {

void addReasoningOptions(QCommandLineParser& parser) {
  parser.addOption(
      {"no-reasoning", "Anchoring alone: no DDC reasoner, so nothing is tracked while unseen."});
  parser.addOption({"reasoning-model",
                    "The DDC model of the reasoner (models/README.md); default: "
                    "reasoning.model of the configuration (the shipped shell-game model).",
                    "FILE.pl"});
  parser.addOption({"particles", "Particles of the reasoner; default: reasoning.particles.", "N"});
  parser.addOption({"threads",
                    "Threads that step the reasoner's particles (0: one per core); default: "
                    "reasoning.threads. The beliefs do not depend on it.",
                    "N"});
}

std::shared_ptr<pipeline::Reasoner> reasonerFrom(const QCommandLineParser& parser,
                                                 const config::ReasoningParams& params) {
  if (parser.isSet("no-reasoning") || !params.enabled) {
    if (parser.isSet("reasoning-model") || parser.isSet("particles") || parser.isSet("threads")) {
      throw InputError(
          "--reasoning-model, --particles and --threads need the reasoner, which is off");
    }
    return nullptr;
  }
  pipeline::DdcReasoner::Params reasoner;
  const std::string model = parser.isSet("reasoning-model")
                                ? parser.value("reasoning-model").toStdString()
                                : params.model;
  if (model != "default") {
    reasoner.model = model;
  }
  reasoner.filter.particles = params.particles;
  if (parser.isSet("particles")) {
    bool ok = false;
    const qulonglong particles = parser.value("particles").toULongLong(&ok);
    if (!ok || particles < 1) {
      throw InputError("--particles: expected a whole number ≥ 1, got '" +
                       parser.value("particles").toStdString() + "'");
    }
    reasoner.filter.particles = particles;
  }
  std::size_t threads = params.threads;
  if (parser.isSet("threads")) {
    bool ok = false;
    threads = parser.value("threads").toULongLong(&ok);
    if (!ok) {
      throw InputError("--threads: expected a whole number (0: one per core), got '" +
                       parser.value("threads").toStdString() + "'");
    }
  }
  reasoner.filter.threads =
      threads > 0 ? threads : std::max(1u, std::thread::hardware_concurrency());
  reasoner.filter.seed = params.seed;
  reasoner.filter.resample_below = params.resample_below;
  reasoner.max_hidden = params.max_hidden;
  reasoner.filter.max_distinct = params.max_distinct;
  return std::make_shared<pipeline::DdcReasoner>(reasoner);
}

}  // namespace anchorlab::app
