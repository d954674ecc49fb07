#pragma once

#include <map>
#include <string>
#include <vector>

#include <QPoint>
#include <QString>
#include <QStringList>
#include <QWidget>

#include <anchorlab/ui/anchor_trails.hpp>
#include <anchorlab/ui/snapshot_types.hpp>

#include <Eigen/Core>

class QPainter;

namespace anchorlab::ui {

class LabelLayout;

/// A top-down map of the target frame's x–y plane (x right, y up the screen: away from a
/// camera at the bottom): the table, a metric grid with a scale bar, each anchor's footprint in
/// its colour (observed filled, tracked dashed, lost a grey cross), the particles and trails,
/// and the most probable relations of each tracked anchor. Wheel zooms about the cursor, left
/// drag pans, R (or resetView) fits the table again. Drawn with QPainter only, so it works
/// offscreen.
class MapView : public QWidget {
  Q_OBJECT

 public:
  explicit MapView(QWidget* parent = nullptr);

  /// Shows `snapshot` (may be null: "No frame yet") with the trails of its anchors (copied).
  /// Until the user zooms or pans, the view keeps fitting the table.
  void showSnapshot(const SnapshotPtr& snapshot, const AnchorTrails& trails);
  /// Draws `anchor_id` thicker; empty for none.
  void setHighlightedAnchor(const QString& anchor_id);
  void setShowParticles(bool on);
  void setShowTrails(bool on);
  /// Fits the table (or, without one, every anchor) with a margin, undoing zoom and pan.
  void resetView();

  /// Where the target-frame point `xy` (metres) is drawn, widget pixels.
  QPointF worldToWidget(const Eigen::Vector2d& xy) const;
  /// The anchor whose footprint (or lost cross) is under `widget_pos`, the one whose centre is
  /// nearest when several are; empty if none.
  QString anchorAt(const QPoint& widget_pos) const;
  /// The relation texts drawn for the current snapshot ("block-1 under cup-2 0.91"), in
  /// anchor order, most probable first per anchor.
  QStringList relationTexts() const { return relation_texts_; }

  QSize sizeHint() const override { return {480, 400}; }
  QSize minimumSizeHint() const override { return {160, 140}; }

 signals:
  /// A click (not a drag) on an anchor.
  void anchorClicked(QString anchor_id);

 protected:
  void paintEvent(QPaintEvent* event) override;
  void resizeEvent(QResizeEvent* event) override;
  void wheelEvent(QWheelEvent* event) override;
  void mousePressEvent(QMouseEvent* event) override;
  void mouseMoveEvent(QMouseEvent* event) override;
  void mouseReleaseEvent(QMouseEvent* event) override;
  void keyPressEvent(QKeyEvent* event) override;

 private:
  Eigen::Vector2d widgetToWorld(const QPointF& widget_pos) const;
  /// Centres and scales the view on the table or the anchors.
  void fitView();
  /// An anchor's footprint, widget pixels, at least a few pixels wide.
  QRectF footprint(const pipeline::AnchorSummary& anchor) const;
  void drawGrid(QPainter& painter) const;
  void drawTable(QPainter& painter) const;
  void drawTrails(QPainter& painter) const;
  void drawParticles(QPainter& painter, const pipeline::AnchorSummary& anchor) const;
  /// The footprint (observed filled, tracked dashed) or, for a lost anchor, a cross.
  void drawFootprint(QPainter& painter, const pipeline::AnchorSummary& anchor) const;
  void drawAnchors(QPainter& painter, LabelLayout& labels) const;
  void drawScaleBar(QPainter& painter) const;

  SnapshotPtr snapshot_;
  std::map<std::string, std::vector<Eigen::Vector3d>> trails_;
  /// Per anchor id, the relation texts drawn next to it.
  std::map<std::string, QStringList> relations_;
  QStringList relation_texts_;
  QString highlighted_;
  bool show_particles_ = true;
  bool show_trails_ = true;
  /// The target-frame point at the widget's centre, metres, and the zoom, pixels per metre.
  Eigen::Vector2d centre_m_ = Eigen::Vector2d::Zero();
  double pixels_per_m_ = 600.0;
  bool user_moved_view_ = false;
  bool dragging_ = false;
  QPoint press_pos_;
  QPoint last_drag_pos_;
};

}  // namespace anchorlab::ui
