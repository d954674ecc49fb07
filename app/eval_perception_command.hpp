#pragma once

#include <QStringList>

namespace anchorlab::app {

/// `anchorlab eval-perception`: segments simulated scenarios and scores the segments against
/// the simulator's truth (found, split, missed, merged objects; mean IoU; time per frame).
int evalPerceptionCommand(const QStringList& arguments);

}  // namespace anchorlab::app
