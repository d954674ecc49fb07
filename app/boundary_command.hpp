#pragma once

#include <QStringList>

namespace anchorlab::app {

/// `anchorlab boundary [--matcher MODEL|default|rule] --out FILE.png [--fixed S]`: draws a
/// matcher's decision boundary over position × time similarity as a PNG.
int boundaryCommand(const QStringList& arguments);

}  // namespace anchorlab::app
