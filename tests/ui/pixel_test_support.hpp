#pragma once

#include <cstdlib>

#include <QColor>
#include <QImage>
#include <QPointF>
#include <QWidget>

namespace anchorlab::ui::test {

/// What `widget` paints, as an image of its size.
inline QImage rendered(QWidget& widget) {
  return widget.grab().toImage();
}

/// Whether `a` and `b` differ by at most `tolerance` summed over R, G and B.
inline bool similarColour(const QColor& a, const QColor& b, int tolerance = 45) {
  return std::abs(a.red() - b.red()) + std::abs(a.green() - b.green()) +
             std::abs(a.blue() - b.blue()) <=
         tolerance;
}

/// The colour of `image` at `point` (rounded down to a pixel); black outside the image.
inline QColor colourAt(const QImage& image, const QPointF& point) {
  const QPoint pixel(static_cast<int>(point.x()), static_cast<int>(point.y()));
  return image.rect().contains(pixel) ? image.pixelColor(pixel) : QColor(Qt::black);
}

/// Pixels of `image` within `radius` pixels (a square) of `centre` close to `colour`.
inline int pixelsLike(const QImage& image, const QPointF& centre, int radius, const QColor& colour,
                      int tolerance = 45) {
  int count = 0;
  for (int dy = -radius; dy <= radius; ++dy) {
    for (int dx = -radius; dx <= radius; ++dx) {
      const QPoint p(static_cast<int>(centre.x()) + dx, static_cast<int>(centre.y()) + dy);
      if (image.rect().contains(p) && similarColour(image.pixelColor(p), colour, tolerance)) {
        ++count;
      }
    }
  }
  return count;
}

}  // namespace anchorlab::ui::test
