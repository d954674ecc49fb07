#pragma once

#include <memory>

#include <QCommandLineParser>

#include <anchorlab/config/stage_params.hpp>
#include <anchorlab/pipeline/reasoner.hpp>

namespace anchorlab::app {

/// Adds --no-reasoning, --reasoning-model and --particles to `parser`.
void addReasoningOptions(QCommandLineParser& parser);

/// The reasoner the command line and the configuration ask for, or null for anchoring alone
/// (--no-reasoning, reasoning.enabled false). --particles and --reasoning-model override the
/// configuration. Throws InputError naming the model file and line for a model that does not
/// load, or the option for a bad value.
std::shared_ptr<pipeline::Reasoner> reasonerFrom(const QCommandLineParser& parser,
                                                 const config::ReasoningParams& params);

}  // namespace anchorlab::app
