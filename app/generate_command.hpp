#pragma once

#include <QStringList>

namespace anchorlab::app {

/// `anchorlab generate shell-game --seed N [--cups N] [--swaps N] [--speed X] [--colour NAME]
/// [--layout row|arc] [--pairs any|neighbours] [--hidden block|ball] [--out FILE]`: writes the
/// scenario of shell game N (sim::randomShellGameSpec; each option fixes one field and leaves
/// the others as the seed draws them) to FILE atomically, or prints it.
int generateCommand(const QStringList& arguments);

}  // namespace anchorlab::app
