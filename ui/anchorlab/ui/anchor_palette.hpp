#pragma once

#include <string>

#include <QColor>

namespace anchorlab::ui {

/// The colour every view draws `anchor_id` in (outline, box, particles, trail, table swatch):
/// one of twelve well-separated hues, given out in the order ids are first asked for in this
/// process. So the first twelve anchors all differ (a hash of the id made block-1 and cup-2
/// alike), and an anchor keeps its colour across frames, views and restarts. Thread-safe.
QColor anchorColor(const std::string& anchor_id);

}  // namespace anchorlab::ui
