#pragma once

#include <QStringList>

namespace anchorlab::app {

/// `anchorlab eval-reasoning`: plays the shipped scenarios and seeded shell games of 3–10 swaps
/// with and without the reasoner and prints the two results tables (README "Reasoning").
int evalReasoningCommand(const QStringList& arguments);

}  // namespace anchorlab::app
