#include <algorithm>
#include <array>
#include <cmath>

#include <QKeyEvent>
#include <QMouseEvent>
#include <QPainter>
#include <QWheelEvent>

#include <anchorlab/ui/anchor_palette.hpp>
#include <anchorlab/ui/label_layout.hpp>
#include <anchorlab/ui/map_view.hpp>
#include <anchorlab/ui/relation_texts.hpp>

namespace anchorlab::ui {
namespace {

const QColor kBackground(246, 246, 243);
const QColor kGridLine(222, 222, 216);
const QColor kTableFill(233, 226, 210);
const QColor kTableEdge(150, 138, 115);
const QColor kWorkspaceEdge(230, 170, 60);
const QColor kLost(150, 150, 150);
/// Footprints are drawn at least this wide so a small object stays visible and clickable.
constexpr double kMinFootprintPx = 8.0;
/// A press that moves less than this is a click, not a drag.
constexpr int kClickSlopPx = 4;
/// The zoom the wheel and fitting may reach, pixels per metre.
constexpr double kMinZoom = 20.0;
constexpr double kMaxZoom = 20000.0;

/// The grid step, metres: the smallest "round" length at least `min_px` pixels long.
double gridStep(double pixels_per_m, double min_px) {
  static const std::array<double, 10> kSteps = {0.01, 0.02, 0.05, 0.1, 0.2,
                                                0.5,  1.0,  2.0,  5.0, 10.0};
  for (const double step : kSteps) {
    if (step * pixels_per_m >= min_px) {
      return step;
    }
  }
  return kSteps.back();
}

QString lengthText(double metres) {
  return metres < 1.0 ? QStringLiteral("%1 cm").arg(std::lround(metres * 100.0))
                      : QStringLiteral("%1 m").arg(metres);
}

}  // namespace

MapView::MapView(QWidget* parent) : QWidget(parent) {
  setAttribute(Qt::WA_OpaquePaintEvent);
  setFocusPolicy(Qt::StrongFocus);
  setSizePolicy(QSizePolicy::Expanding, QSizePolicy::Expanding);
}

void MapView::showSnapshot(const SnapshotPtr& snapshot, const AnchorTrails& trails) {
  snapshot_ = snapshot;
  trails_.clear();
  relations_.clear();
  relation_texts_.clear();
  if (snapshot_) {
    for (const pipeline::AnchorSummary& anchor : snapshot_->anchors) {
      trails_[anchor.id] = trails.trail(anchor.id);
      if (anchor.state == anchoring::AnchorState::kTracked && anchor.belief) {
        const QStringList texts = shownRelationTexts(*anchor.belief);
        relations_[anchor.id] = texts;
        relation_texts_ << texts;
      }
    }
  }
  if (!user_moved_view_) {
    fitView();
  }
  update();
}

void MapView::setHighlightedAnchor(const QString& anchor_id) {
  highlighted_ = anchor_id;
  update();
}

void MapView::setShowParticles(bool on) {
  show_particles_ = on;
  update();
}

void MapView::setShowTrails(bool on) {
  show_trails_ = on;
  update();
}

void MapView::resetView() {
  user_moved_view_ = false;
  fitView();
  update();
}

void MapView::fitView() {
  Eigen::Vector2d low(-0.5, -0.5);
  Eigen::Vector2d high(0.5, 0.5);
  const pipeline::FrameView* view = snapshot_ ? snapshot_->view.get() : nullptr;
  if (view != nullptr && !view->table_xy.empty()) {
    low = high = view->table_xy.front();
    for (const Eigen::Vector2d& corner : view->table_xy) {
      low = low.cwiseMin(corner);
      high = high.cwiseMax(corner);
    }
  } else if (view != nullptr && view->workspace && !view->workspace->base.empty()) {
    low = high = view->workspace->base.front().head<2>();
    for (const Eigen::Vector3d& corner : view->workspace->base) {
      low = low.cwiseMin(corner.head<2>());
      high = high.cwiseMax(corner.head<2>());
    }
  } else if (snapshot_ && !snapshot_->anchors.empty()) {
    low = high = snapshot_->anchors.front().position_m.head<2>();
    for (const pipeline::AnchorSummary& anchor : snapshot_->anchors) {
      low = low.cwiseMin(anchor.position_m.head<2>() - anchor.size_m.head<2>() / 2);
      high = high.cwiseMax(anchor.position_m.head<2>() + anchor.size_m.head<2>() / 2);
    }
  }
  // A margin of a tenth each side, and never closer than 20 cm across.
  const Eigen::Vector2d span = (high - low).cwiseMax(0.2) * 1.2;
  centre_m_ = (low + high) / 2;
  const double fit = std::min(width() / span.x(), height() / span.y());
  pixels_per_m_ = std::clamp(fit, kMinZoom, kMaxZoom);
}

QPointF MapView::worldToWidget(const Eigen::Vector2d& xy) const {
  return {width() / 2.0 + (xy.x() - centre_m_.x()) * pixels_per_m_,
          height() / 2.0 - (xy.y() - centre_m_.y()) * pixels_per_m_};
}

Eigen::Vector2d MapView::widgetToWorld(const QPointF& widget_pos) const {
  return {centre_m_.x() + (widget_pos.x() - width() / 2.0) / pixels_per_m_,
          centre_m_.y() - (widget_pos.y() - height() / 2.0) / pixels_per_m_};
}

QRectF MapView::footprint(const pipeline::AnchorSummary& anchor) const {
  const QPointF centre = worldToWidget(anchor.position_m.head<2>());
  const double w = std::max(anchor.size_m.x() * pixels_per_m_, kMinFootprintPx);
  const double h = std::max(anchor.size_m.y() * pixels_per_m_, kMinFootprintPx);
  return {centre.x() - w / 2, centre.y() - h / 2, w, h};
}

QString MapView::anchorAt(const QPoint& widget_pos) const {
  if (!snapshot_) {
    return {};
  }
  QString nearest;
  double nearest_distance = 0.0;
  for (const pipeline::AnchorSummary& anchor : snapshot_->anchors) {
    const QRectF area = footprint(anchor);
    if (!area.contains(QPointF(widget_pos))) {
      continue;
    }
    const QPointF offset = area.center() - QPointF(widget_pos);
    const double distance = std::hypot(offset.x(), offset.y());
    if (nearest.isEmpty() || distance < nearest_distance) {
      nearest = QString::fromStdString(anchor.id);
      nearest_distance = distance;
    }
  }
  return nearest;
}

void MapView::paintEvent(QPaintEvent* /*event*/) {
  QPainter painter(this);
  painter.fillRect(rect(), kBackground);
  painter.setRenderHint(QPainter::Antialiasing);
  drawGrid(painter);
  if (!snapshot_) {
    painter.setPen(QColor(90, 90, 90));
    painter.drawText(rect(), Qt::AlignCenter, tr("No frame yet"));
    return;
  }
  drawTable(painter);
  drawTrails(painter);
  LabelLayout labels(QRectF(rect()).adjusted(2, 2, -2, -28));  // the scale bar's strip kept
  for (const pipeline::AnchorSummary& anchor : snapshot_->anchors) {
    labels.addObstacle(footprint(anchor));
    // Labels should not hide where the block may be either.
    if (show_particles_ && anchor.belief && !anchor.belief->particles.empty()) {
      QPolygonF cloud;
      for (const anchoring::WeightedPosition& p : anchor.belief->particles) {
        cloud << worldToWidget(p.position_m.head<2>());
      }
      labels.addObstacle(cloud.boundingRect().adjusted(-3, -3, 3, 3));
    }
  }
  drawAnchors(painter, labels);
  drawScaleBar(painter);
}

void MapView::drawGrid(QPainter& painter) const {
  const double step = gridStep(pixels_per_m_, 24.0);
  const Eigen::Vector2d low = widgetToWorld(QPointF(0, height()));
  const Eigen::Vector2d high = widgetToWorld(QPointF(width(), 0));
  painter.setPen(QPen(kGridLine, 1.0));
  for (double x = std::ceil(low.x() / step) * step; x <= high.x(); x += step) {
    const double px = std::round(worldToWidget({x, 0.0}).x()) + 0.5;
    painter.drawLine(QPointF(px, 0), QPointF(px, height()));
  }
  for (double y = std::ceil(low.y() / step) * step; y <= high.y(); y += step) {
    const double py = std::round(worldToWidget({0.0, y}).y()) + 0.5;
    painter.drawLine(QPointF(0, py), QPointF(width(), py));
  }
}

void MapView::drawTable(QPainter& painter) const {
  if (snapshot_->view && snapshot_->view->workspace && !snapshot_->view->workspace->base.empty()) {
    // The workspace found from the data: its prism's base seen from above, dashed.
    QPolygonF base;
    for (const Eigen::Vector3d& corner : snapshot_->view->workspace->base) {
      base << worldToWidget(corner.head<2>());
    }
    painter.setPen(QPen(kWorkspaceEdge, 1.5, Qt::DashLine));
    painter.setBrush(Qt::NoBrush);
    painter.drawPolygon(base);
  }
  if (!snapshot_->view || snapshot_->view->table_xy.empty()) {
    return;
  }
  QPolygonF table;
  for (const Eigen::Vector2d& corner : snapshot_->view->table_xy) {
    table << worldToWidget(corner);
  }
  QColor fill = kTableFill;
  fill.setAlpha(200);
  painter.setPen(QPen(kTableEdge, 1.5));
  painter.setBrush(fill);
  painter.drawPolygon(table);
}

void MapView::drawTrails(QPainter& painter) const {
  if (!show_trails_) {
    return;
  }
  painter.setBrush(Qt::NoBrush);
  for (const auto& [id, trail] : trails_) {
    QPolygonF line;
    for (const Eigen::Vector3d& p : trail) {
      line << worldToWidget(p.head<2>());
    }
    QColor colour = anchorColor(id);
    colour.setAlpha(140);
    painter.setPen(QPen(colour, 1.5, Qt::SolidLine, Qt::RoundCap, Qt::RoundJoin));
    painter.drawPolyline(line);
  }
}

void MapView::drawParticles(QPainter& painter, const pipeline::AnchorSummary& anchor) const {
  if (!show_particles_ || !anchor.belief) {
    return;
  }
  const auto& particles = anchor.belief->particles;
  double heaviest = 0.0;
  for (const anchoring::WeightedPosition& p : particles) {
    heaviest = std::max(heaviest, p.weight);
  }
  painter.setPen(Qt::NoPen);
  for (const anchoring::WeightedPosition& p : particles) {
    QColor colour = anchorColor(anchor.id);
    colour.setAlphaF(heaviest > 0.0 ? 0.15 + 0.75 * p.weight / heaviest : 0.5);
    painter.setBrush(colour);
    painter.drawEllipse(worldToWidget(p.position_m.head<2>()), 2.2, 2.2);
  }
}

void MapView::drawFootprint(QPainter& painter, const pipeline::AnchorSummary& anchor) const {
  const QRectF area = footprint(anchor);
  const bool highlighted = QString::fromStdString(anchor.id) == highlighted_;
  const QColor colour = anchorColor(anchor.id);
  QColor fill = colour;
  switch (anchor.state) {
    case anchoring::AnchorState::kLost: {
      const QPointF c = area.center();
      painter.setPen(QPen(kLost, highlighted ? 3.0 : 1.5));
      painter.drawLine(c + QPointF(-5, -5), c + QPointF(5, 5));
      painter.drawLine(c + QPointF(-5, 5), c + QPointF(5, -5));
      return;
    }
    case anchoring::AnchorState::kTracked:
      fill.setAlpha(40);
      painter.setBrush(fill);
      painter.setPen(QPen(colour, highlighted ? 3.5 : 2.0, Qt::DashLine));
      break;
    case anchoring::AnchorState::kObserved:
      fill.setAlpha(190);
      painter.setBrush(fill);
      painter.setPen(QPen(colour.darker(140), highlighted ? 3.5 : 1.2));
      break;
  }
  painter.drawRect(area);
}

void MapView::drawAnchors(QPainter& painter, LabelLayout& labels) const {
  // Observed and lost first; then particles and tracked boxes, so that a block believed under a
  // cup shows over the cup hiding it; labels last, over every shape.
  for (const pipeline::AnchorSummary& anchor : snapshot_->anchors) {
    if (anchor.state != anchoring::AnchorState::kTracked) {
      drawFootprint(painter, anchor);
    }
  }
  for (const pipeline::AnchorSummary& anchor : snapshot_->anchors) {
    if (anchor.state == anchoring::AnchorState::kTracked) {
      drawParticles(painter, anchor);
      drawFootprint(painter, anchor);
    }
  }
  QFont font = this->font();
  font.setPointSizeF(std::max(7.5, font.pointSizeF() * 0.9));
  for (const pipeline::AnchorSummary& anchor : snapshot_->anchors) {
    const QString id = QString::fromStdString(anchor.id);
    QStringList lines = {id};
    QColor colour = anchorColor(anchor.id);
    if (anchor.state == anchoring::AnchorState::kLost) {
      lines.front() += tr(" (lost)");
      colour = kLost;
    } else if (anchor.state == anchoring::AnchorState::kTracked) {
      lines.front() += tr(" (tracked)");
      const auto relations = relations_.find(anchor.id);
      if (relations != relations_.end()) {
        lines << relations->second;
      }
    }
    font.setBold(id == highlighted_);
    painter.setFont(font);
    const QRectF area = footprint(anchor);
    drawLabel(painter, labels.place(area, labelSize(font, lines)), lines, colour, area);
  }
}

void MapView::drawScaleBar(QPainter& painter) const {
  const double step = gridStep(pixels_per_m_, 60.0);
  const double length_px = step * pixels_per_m_;
  const QPointF start(12.0, height() - 12.0);
  const QPointF end = start + QPointF(length_px, 0.0);
  painter.setPen(QPen(QColor(60, 60, 60), 2.0, Qt::SolidLine, Qt::FlatCap));
  painter.drawLine(start, end);
  painter.drawLine(start, start - QPointF(0, 5));
  painter.drawLine(end, end - QPointF(0, 5));
  painter.setFont(font());
  painter.drawText(QRectF(start.x(), start.y() - 22, length_px + 40, 16),
                   Qt::AlignLeft | Qt::AlignBottom, lengthText(step));
  // Which way the axes point, bottom right.
  const QPointF origin(width() - 40.0, height() - 14.0);
  painter.setPen(QPen(QColor(110, 110, 110), 1.2));
  painter.drawLine(origin, origin + QPointF(20, 0));
  painter.drawLine(origin, origin + QPointF(0, -20));
  painter.drawText(origin + QPointF(23, 4), QStringLiteral("x"));
  painter.drawText(origin + QPointF(-3, -23), QStringLiteral("y"));
}

void MapView::resizeEvent(QResizeEvent* event) {
  QWidget::resizeEvent(event);
  if (!user_moved_view_) {
    fitView();
  }
}

void MapView::wheelEvent(QWheelEvent* event) {
  // Zoom about the cursor: the point under it stays under it.
  const QPointF cursor = event->position();
  const Eigen::Vector2d before = widgetToWorld(cursor);
  const double factor = std::pow(1.0015, event->angleDelta().y());
  pixels_per_m_ = std::clamp(pixels_per_m_ * factor, kMinZoom, kMaxZoom);
  centre_m_ += before - widgetToWorld(cursor);
  user_moved_view_ = true;
  event->accept();
  update();
}

void MapView::mousePressEvent(QMouseEvent* event) {
  if (event->button() == Qt::LeftButton) {
    dragging_ = true;
    press_pos_ = last_drag_pos_ = event->pos();
  }
  QWidget::mousePressEvent(event);
}

void MapView::mouseMoveEvent(QMouseEvent* event) {
  if (dragging_ && (event->pos() - press_pos_).manhattanLength() >= kClickSlopPx) {
    const QPoint moved = event->pos() - last_drag_pos_;
    centre_m_ += Eigen::Vector2d(-moved.x(), moved.y()) / pixels_per_m_;
    last_drag_pos_ = event->pos();
    user_moved_view_ = true;
    update();
  }
  QWidget::mouseMoveEvent(event);
}

void MapView::mouseReleaseEvent(QMouseEvent* event) {
  if (event->button() == Qt::LeftButton && dragging_) {
    dragging_ = false;
    if ((event->pos() - press_pos_).manhattanLength() < kClickSlopPx) {
      const QString anchor = anchorAt(event->pos());
      if (!anchor.isEmpty()) {
        emit anchorClicked(anchor);
      }
    }
  }
  QWidget::mouseReleaseEvent(event);
}

void MapView::keyPressEvent(QKeyEvent* event) {
  if (event->key() == Qt::Key_R && event->modifiers() == Qt::NoModifier) {
    resetView();
    return;
  }
  QWidget::keyPressEvent(event);
}

}  // namespace anchorlab::ui
