#pragma once

#include <QStringList>

namespace anchorlab::app {

/// `anchorlab eval-tracking`: plays the shipped scenarios and seeded generated shell games, in
/// several processes, and prints the multi-object-tracking figures per input and pooled
/// (README "Tracking results").
int evalTrackingCommand(const QStringList& arguments);

}  // namespace anchorlab::app
