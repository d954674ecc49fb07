#pragma once

#include <string>

#include <QColor>

namespace anchorlab::ui {

/// The colour every view draws `anchor_id` in (outline, box, particles, trail, table swatch):
/// one of twelve well-separated hues, fixed by the id, so an anchor keeps its colour across
/// frames, runs and views.
QColor anchorColor(const std::string& anchor_id);

}  // namespace anchorlab::ui
