#pragma once

#include <vector>

#include <QColor>
#include <QRectF>
#include <QSizeF>
#include <QString>

class QFont;
class QPainter;

namespace anchorlab::ui {

/// Places the text labels of a view next to the shapes they name, so that they cover neither
/// each other nor other shapes where that can be avoided. Widget coordinates, pixels. One
/// layout per paint: labels placed earlier keep their place.
class LabelLayout {
 public:
  /// Labels are kept inside `bounds`.
  explicit LabelLayout(const QRectF& bounds) : bounds_(bounds) {}

  /// A shape labels should not cover (an outline's box, a footprint).
  void addObstacle(const QRectF& rect) { obstacles_.push_back(rect); }

  /// A rectangle of `size` beside `target` (above, right, below, left, then further out) that
  /// covers the labels placed so far and the obstacles least; it counts as placed from now on.
  QRectF place(const QRectF& target, const QSizeF& size);

 private:
  QRectF bounds_;
  std::vector<QRectF> obstacles_;
  std::vector<QRectF> placed_;
};

/// The size of `lines` drawn by drawLabel with `font`, pixels.
QSizeF labelSize(const QFont& font, const QStringList& lines);

/// Draws `lines` in a rounded box filling `rect`: white text on `background`, a thin leader line
/// from the box to `target` when they do not touch.
void drawLabel(QPainter& painter, const QRectF& rect, const QStringList& lines,
               const QColor& background, const QRectF& target);

}  // namespace anchorlab::ui
