#include <algorithm>
#include <array>
#include <limits>

#include <QFontMetricsF>
#include <QPainter>
#include <QStringList>

#include <anchorlab/ui/label_layout.hpp>

namespace anchorlab::ui {
namespace {

constexpr double kPadding = 3.0;
constexpr double kGap = 3.0;
constexpr double kRingStep = 16.0;

double overlapArea(const QRectF& a, const QRectF& b) {
  const QRectF both = a.intersected(b);
  return both.isValid() ? both.width() * both.height() : 0.0;
}

/// `rect` moved the least to lie inside `bounds` (its top-left corner kept when it is larger).
QRectF keptInside(QRectF rect, const QRectF& bounds) {
  if (rect.right() > bounds.right()) {
    rect.moveRight(bounds.right());
  }
  if (rect.bottom() > bounds.bottom()) {
    rect.moveBottom(bounds.bottom());
  }
  if (rect.left() < bounds.left()) {
    rect.moveLeft(bounds.left());
  }
  if (rect.top() < bounds.top()) {
    rect.moveTop(bounds.top());
  }
  return rect;
}

}  // namespace

QRectF LabelLayout::place(const QRectF& target, const QSizeF& size) {
  const double w = size.width();
  const double h = size.height();
  QRectF best;
  double best_cost = std::numeric_limits<double>::infinity();
  // Rings of candidates, nearest first; within a ring the order is the preferred side.
  for (int ring = 0; ring < 4; ++ring) {
    // Rings a line apart, not a label apart: a tall label would otherwise jump far away.
    const double out = kGap + ring * kRingStep;
    const std::array<QPointF, 6> corners = {
        QPointF(target.left(), target.top() - out - h),          // above, left-aligned
        QPointF(target.right() + out, target.top()),             // right, top-aligned
        QPointF(target.left(), target.bottom() + out),           // below
        QPointF(target.left() - out - w, target.top()),          // left
        QPointF(target.right() + out, target.top() - out - h),   // above right
        QPointF(target.left() - out - w, target.bottom() + out)  // below left
    };
    for (std::size_t i = 0; i < corners.size(); ++i) {
      const QRectF candidate = keptInside(QRectF(corners[i], size), bounds_);
      // Covering another label hides text, covering a shape only part of a line: labels weigh
      // more. The small ring and side terms make the nearest, preferred spot win ties.
      double cost = 0.0;
      for (const QRectF& label : placed_) {
        cost += 4.0 * overlapArea(candidate, label);
      }
      for (const QRectF& obstacle : obstacles_) {
        cost += overlapArea(candidate, obstacle);
      }
      cost += overlapArea(candidate, target) * 2.0 + ring * 20.0 + static_cast<double>(i);
      if (cost < best_cost) {
        best_cost = cost;
        best = candidate;
      }
    }
    if (best_cost < 20.0 * (ring + 1)) {
      break;  // nothing covered: going further out only moves the label away
    }
  }
  placed_.push_back(best);
  return best;
}

QSizeF labelSize(const QFont& font, const QStringList& lines) {
  const QFontMetricsF metrics(font);
  double width = 0.0;
  for (const QString& line : lines) {
    width = std::max(width, metrics.horizontalAdvance(line));
  }
  return {width + 2 * kPadding, metrics.height() * lines.size() + 2 * kPadding - 1};
}

void drawLabel(QPainter& painter, const QRectF& rect, const QStringList& lines,
               const QColor& background, const QRectF& target) {
  painter.save();
  if (!rect.adjusted(-1, -1, 1, 1).intersects(target)) {
    // A leader from the label's nearest corner to the target's nearest point.
    const QPointF from(std::clamp(target.center().x(), rect.left(), rect.right()),
                       std::clamp(target.center().y(), rect.top(), rect.bottom()));
    const QPointF to(std::clamp(from.x(), target.left(), target.right()),
                     std::clamp(from.y(), target.top(), target.bottom()));
    painter.setPen(QPen(background, 1.0));
    painter.drawLine(from, to);
  }
  // A dark rim keeps a label apart from a backdrop of its own hue (a brown label on a table).
  painter.setPen(QPen(background.darker(220), 1.0));
  QColor fill = background;
  fill.setAlpha(235);
  painter.setBrush(fill);
  painter.drawRoundedRect(rect, 3.0, 3.0);
  // White on the light palette hues is hard to read: dark text there.
  painter.setPen(background.lightnessF() > 0.62 ? QColor(20, 20, 20) : QColor(Qt::white));
  const QFontMetricsF metrics(painter.font());
  double y = rect.top() + kPadding + metrics.ascent();
  for (const QString& line : lines) {
    painter.drawText(QPointF(rect.left() + kPadding, y), line);
    y += metrics.height();
  }
  painter.restore();
}

}  // namespace anchorlab::ui
