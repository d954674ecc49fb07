#pragma once

#include <string>

#include <QImage>
#include <QPointF>
#include <QString>
#include <QWidget>

#include <anchorlab/ui/snapshot_types.hpp>

class QPainter;

namespace anchorlab::ui {

class LabelLayout;

/// The camera's picture of a frame: the colour image (or the depth image as a colour map),
/// every percept's outline in its anchor's colour with "cup-1 (red)", and each tracked anchor
/// where the reasoner believes it is (a dashed box, "(tracked)", its particles as dots).
/// Without images (a percept-file input) it says so instead.
class CameraView : public QWidget {
  Q_OBJECT

 public:
  explicit CameraView(QWidget* parent = nullptr);

  /// Shows `snapshot` (may be null: "No frame yet"). The images are converted once here, not
  /// per paint; the snapshot is kept until the next one.
  void showSnapshot(const SnapshotPtr& snapshot);
  /// Depth as a colour map (near blue, far red; no return black) instead of the colour image.
  void setShowDepth(bool on);
  bool showDepth() const { return show_depth_; }
  /// Draws `anchor_id`'s outline thicker; empty for none.
  void setHighlightedAnchor(const QString& anchor_id);

  /// Marks `percept_id`'s segment as the one being annotated (a white ring); empty for none.
  void setSelectedPercept(const QString& percept_id);
  QString selectedPercept() const { return selected_percept_; }

  /// The percept whose outline contains `widget_pos` (widget pixels); empty if none.
  QString perceptAt(const QPoint& widget_pos) const;
  /// The anchor of that percept; empty if none.
  QString anchorAt(const QPoint& widget_pos) const;
  /// Where image pixel `pixel` is drawn, in widget pixels. Pixel coordinates as OpenCV and
  /// projectToImage have them: (0, 0) is the centre of the top-left pixel.
  QPointF imageToWidget(const QPointF& pixel) const;

  QSize sizeHint() const override { return {640, 360}; }
  QSize minimumSizeHint() const override { return {160, 90}; }

 signals:
  /// A click inside a percept's outline: its anchor, and the percept itself.
  void anchorClicked(QString anchor_id);
  void perceptClicked(QString percept_id);
  /// A click outside every outline (annotation: "a new object" when a segment is selected).
  void backgroundClicked();

 protected:
  void paintEvent(QPaintEvent* event) override;
  void mousePressEvent(QMouseEvent* event) override;

 private:
  /// The image's size in pixels; empty without a view.
  QSize imageSize() const;
  /// Where the image is drawn: as large as fits, aspect ratio kept, centred.
  QRectF imageRect() const;
  /// The image for the current mode, scaled to imageRect(); rescaled only on resize.
  const QImage& scaledImage();
  QPointF widgetToImage(const QPointF& widget_pos) const;
  void drawPlaceholder(QPainter& painter, const QString& text) const;
  void drawOutlines(QPainter& painter, LabelLayout& labels) const;
  void drawTrackedAnchors(QPainter& painter, LabelLayout& labels) const;
  /// The anchor that percept `percept_id` of the snapshot became; empty if none.
  std::string anchorOfPercept(const std::string& percept_id) const;

  SnapshotPtr snapshot_;
  QImage colour_;
  QImage depth_;
  QImage scaled_;
  QSize scaled_size_;
  bool scaled_depth_ = false;
  bool show_depth_ = false;
  QString highlighted_;
  QString selected_percept_;
};

}  // namespace anchorlab::ui
