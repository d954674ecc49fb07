#include <algorithm>
#include <array>
#include <cmath>

#include <QMouseEvent>
#include <QPainter>
#include <QPainterPath>
#include <opencv2/imgproc.hpp>

#include <anchorlab/ui/anchor_palette.hpp>
#include <anchorlab/ui/camera_view.hpp>
#include <anchorlab/ui/label_layout.hpp>

namespace anchorlab::ui {
namespace {

const QColor kBackground(32, 33, 36);
const QColor kUnmatched(190, 190, 190);
/// Radius of the dashed circle for a tracked anchor without a size, widget pixels.
constexpr double kTrackedRadius = 14.0;
/// More particles than this add nothing visible and cost paint time.
constexpr std::size_t kMaxParticlesDrawn = 2000;

/// A CV_8UC3 BGR image as a QImage Qt paints without converting again.
QImage toQImage(const cv::Mat& bgr) {
  const QImage wrapped(bgr.data, bgr.cols, bgr.rows, static_cast<int>(bgr.step),
                       QImage::Format_BGR888);
  return wrapped.convertToFormat(QImage::Format_RGB32);  // a deep copy in the native format
}

/// Depth as a colour map over the frame's own range, so near and far objects of any scene are
/// told apart; pixels without a return black.
QImage depthImage(const cv::Mat& depth_mm) {
  const cv::Mat valid = depth_mm > 0;
  double near_mm = 0.0;
  double far_mm = 0.0;
  cv::minMaxLoc(depth_mm, &near_mm, &far_mm, nullptr, nullptr, valid);
  cv::Mat scaled;
  const double span = std::max(far_mm - near_mm, 1.0);
  depth_mm.convertTo(scaled, CV_8U, 255.0 / span, -near_mm * 255.0 / span);
  cv::Mat coloured;
  cv::applyColorMap(scaled, coloured, cv::COLORMAP_TURBO);
  coloured.setTo(cv::Scalar::all(0), ~valid);
  return toQImage(coloured);
}

QFont labelFont(const QFont& base, bool bold) {
  QFont font = base;
  font.setPointSizeF(std::max(7.5, base.pointSizeF() * 0.9));
  font.setBold(bold);
  return font;
}

}  // namespace

CameraView::CameraView(QWidget* parent) : QWidget(parent) {
  setAttribute(Qt::WA_OpaquePaintEvent);
  setSizePolicy(QSizePolicy::Expanding, QSizePolicy::Expanding);
}

void CameraView::showSnapshot(const SnapshotPtr& snapshot) {
  snapshot_ = snapshot;
  colour_ = QImage();
  depth_ = QImage();
  scaled_ = QImage();
  const pipeline::FrameView* view = snapshot_ ? snapshot_->view.get() : nullptr;
  if (view != nullptr && view->bgr.type() == CV_8UC3 && !view->bgr.empty()) {
    colour_ = toQImage(view->bgr);
  }
  update();
}

void CameraView::setShowDepth(bool on) {
  if (on != show_depth_) {
    show_depth_ = on;
    update();
  }
}

void CameraView::setHighlightedAnchor(const QString& anchor_id) {
  if (anchor_id != highlighted_) {
    highlighted_ = anchor_id;
    update();
  }
}

QSize CameraView::imageSize() const {
  const pipeline::FrameView* view = snapshot_ ? snapshot_->view.get() : nullptr;
  if (view == nullptr) {
    return {};
  }
  const cv::Mat& image = view->bgr.empty() ? view->depth_mm : view->bgr;
  return {image.cols, image.rows};
}

QRectF CameraView::imageRect() const {
  const QSize image = imageSize();
  if (image.isEmpty()) {
    return {};
  }
  const QSizeF fitted = QSizeF(image).scaled(QSizeF(size()), Qt::KeepAspectRatio);
  return {QPointF((width() - fitted.width()) / 2.0, (height() - fitted.height()) / 2.0), fitted};
}

QPointF CameraView::imageToWidget(const QPointF& pixel) const {
  const QRectF rect = imageRect();
  if (rect.isEmpty()) {
    return {};
  }
  const double scale = rect.width() / imageSize().width();
  return rect.topLeft() + (pixel + QPointF(0.5, 0.5)) * scale;
}

QPointF CameraView::widgetToImage(const QPointF& widget_pos) const {
  const QRectF rect = imageRect();
  const double scale = rect.width() / imageSize().width();
  return (widget_pos - rect.topLeft()) / scale - QPointF(0.5, 0.5);
}

const QImage& CameraView::scaledImage() {
  const pipeline::FrameView* view = snapshot_ ? snapshot_->view.get() : nullptr;
  if (show_depth_ && depth_.isNull() && view != nullptr && view->depth_mm.type() == CV_16UC1 &&
      !view->depth_mm.empty()) {
    depth_ = depthImage(view->depth_mm);
  }
  const QImage& source = show_depth_ ? depth_ : colour_;
  const QSize target = imageRect().size().toSize();
  if (scaled_.isNull() || scaled_size_ != target || scaled_depth_ != show_depth_) {
    scaled_ = source.isNull()
                  ? QImage()
                  : source.scaled(target, Qt::IgnoreAspectRatio, Qt::SmoothTransformation);
    scaled_size_ = target;
    scaled_depth_ = show_depth_;
  }
  return scaled_;
}

std::string CameraView::anchorOfPercept(const std::string& percept_id) const {
  for (const pipeline::PerceptOutcome& percept : snapshot_->percepts) {
    if (percept.percept_id == percept_id) {
      return percept.anchor_id;
    }
  }
  return {};
}

QString CameraView::anchorAt(const QPoint& widget_pos) const {
  const QString percept = perceptAt(widget_pos);
  return percept.isEmpty() ? QString()
                           : QString::fromStdString(anchorOfPercept(percept.toStdString()));
}

void CameraView::setSelectedPercept(const QString& percept_id) {
  if (selected_percept_ != percept_id) {
    selected_percept_ = percept_id;
    update();
  }
}

QString CameraView::perceptAt(const QPoint& widget_pos) const {
  if (!snapshot_ || !snapshot_->view || imageSize().isEmpty()) {
    return {};
  }
  const QPointF pixel = widgetToImage(QPointF(widget_pos));
  const cv::Point2f point(static_cast<float>(pixel.x()), static_cast<float>(pixel.y()));
  // Outlines of different percepts do not overlap, but their boxes can: test the contours.
  for (const pipeline::PerceptOutline& outline : snapshot_->view->outlines) {
    for (const std::vector<cv::Point>& contour : outline.contours) {
      if (contour.size() >= 3 && cv::pointPolygonTest(contour, point, false) >= 0) {
        return QString::fromStdString(outline.percept_id);
      }
    }
  }
  return {};
}

void CameraView::mousePressEvent(QMouseEvent* event) {
  if (event->button() == Qt::LeftButton) {
    const QString percept = perceptAt(event->pos());
    if (percept.isEmpty()) {
      emit backgroundClicked();
    } else {
      emit perceptClicked(percept);
      const QString anchor = QString::fromStdString(anchorOfPercept(percept.toStdString()));
      if (!anchor.isEmpty()) {
        emit anchorClicked(anchor);
      }
    }
  }
  QWidget::mousePressEvent(event);
}

void CameraView::paintEvent(QPaintEvent* /*event*/) {
  QPainter painter(this);
  painter.fillRect(rect(), kBackground);
  if (!snapshot_) {
    drawPlaceholder(painter, tr("No frame yet"));
    return;
  }
  if (!snapshot_->view) {
    drawPlaceholder(painter, tr("No camera images: this input is a percept file"));
    return;
  }
  const QImage& image = scaledImage();
  if (image.isNull()) {
    drawPlaceholder(painter, show_depth_ ? tr("No depth image in this frame")
                                         : tr("No colour image in this frame"));
    return;
  }
  painter.drawImage(imageRect().topLeft(), image);
  painter.setRenderHint(QPainter::Antialiasing);
  LabelLayout labels(QRectF(rect()).adjusted(2, 2, -2, -2));
  for (const pipeline::PerceptOutline& outline : snapshot_->view->outlines) {
    const QRectF box(imageToWidget(QPointF(outline.box.x, outline.box.y)),
                     imageToWidget(QPointF(outline.box.br().x, outline.box.br().y)));
    labels.addObstacle(box);
  }
  drawOutlines(painter, labels);
  drawTrackedAnchors(painter, labels);
}

void CameraView::drawPlaceholder(QPainter& painter, const QString& text) const {
  painter.setPen(QColor(200, 200, 200));
  painter.drawText(rect().adjusted(12, 12, -12, -12), Qt::AlignCenter | Qt::TextWordWrap, text);
}

void CameraView::drawOutlines(QPainter& painter, LabelLayout& labels) const {
  for (const pipeline::PerceptOutline& outline : snapshot_->view->outlines) {
    const std::string anchor_id = anchorOfPercept(outline.percept_id);
    const bool highlighted =
        !anchor_id.empty() && QString::fromStdString(anchor_id) == highlighted_;
    const QColor colour = anchor_id.empty() ? kUnmatched : anchorColor(anchor_id);
    QPainterPath path;
    for (const std::vector<cv::Point>& contour : outline.contours) {
      QPolygonF polygon;
      for (const cv::Point& p : contour) {
        polygon << imageToWidget(QPointF(p.x, p.y));
      }
      path.addPolygon(polygon);
      path.closeSubpath();
    }
    const double width = highlighted ? 4.0 : 2.0;
    painter.setBrush(Qt::NoBrush);
    if (QString::fromStdString(outline.percept_id) == selected_percept_) {
      // The segment being annotated: a wide white dashed ring around its outline.
      painter.setPen(QPen(Qt::white, width + 7.0, Qt::DashLine, Qt::RoundCap, Qt::RoundJoin));
      painter.drawPath(path);
    }
    // A pale halo under the line: a dark hue on a dark object (brown on a red cup) still shows.
    painter.setPen(
        QPen(QColor(255, 255, 255, 140), width + 2.5, Qt::SolidLine, Qt::RoundCap, Qt::RoundJoin));
    painter.drawPath(path);
    painter.setPen(QPen(colour, width, Qt::SolidLine, Qt::RoundCap, Qt::RoundJoin));
    painter.drawPath(path);

    QString text = tr("unmatched %1").arg(QString::fromStdString(outline.percept_id));
    if (!anchor_id.empty()) {
      text = QString::fromStdString(anchor_id);
      for (const pipeline::AnchorSummary& anchor : snapshot_->anchors) {
        if (anchor.id == anchor_id && !anchor.color_word.empty()) {
          text += QStringLiteral(" (%1)").arg(QString::fromStdString(anchor.color_word));
        }
      }
    }
    painter.setFont(labelFont(font(), highlighted));
    const QRectF target = path.boundingRect();
    const QRectF place = labels.place(target, labelSize(painter.font(), {text}));
    drawLabel(painter, place, {text}, colour, target);
  }
}

void CameraView::drawTrackedAnchors(QPainter& painter, LabelLayout& labels) const {
  const pipeline::FrameView& view = *snapshot_->view;
  for (const pipeline::AnchorSummary& anchor : snapshot_->anchors) {
    if (anchor.state != anchoring::AnchorState::kTracked) {
      continue;
    }
    const QColor colour = anchorColor(anchor.id);
    const bool highlighted = QString::fromStdString(anchor.id) == highlighted_;
    const Eigen::Vector3d centre = anchor.belief ? anchor.belief->mean_m : anchor.position_m;
    cv::Point2d pixel;
    if (!projectToImage(view, centre, pixel)) {
      continue;  // behind the camera
    }
    if (anchor.belief) {
      const auto& particles = anchor.belief->particles;
      double heaviest = 0.0;
      for (const anchoring::WeightedPosition& p : particles) {
        heaviest = std::max(heaviest, p.weight);
      }
      const std::size_t stride = std::max<std::size_t>(1, particles.size() / kMaxParticlesDrawn);
      painter.setPen(Qt::NoPen);
      for (std::size_t i = 0; i < particles.size(); i += stride) {
        cv::Point2d dot;
        if (!projectToImage(view, particles[i].position_m, dot)) {
          continue;
        }
        QColor c = colour;
        c.setAlphaF(heaviest > 0.0 ? 0.3 + 0.7 * particles[i].weight / heaviest : 0.6);
        painter.setBrush(c);
        painter.drawEllipse(imageToWidget(QPointF(dot.x, dot.y)), 1.8, 1.8);
      }
    }
    // The image outline of the anchor's 3-D box; a circle when its size is unknown.
    QPolygonF corners;
    bool projected = anchor.size_m.minCoeff() > 0.0;
    for (int corner = 0; corner < 8 && projected; ++corner) {
      const Eigen::Vector3d offset((corner & 1) ? 0.5 : -0.5, (corner & 2) ? 0.5 : -0.5,
                                   (corner & 4) ? 0.5 : -0.5);
      cv::Point2d p;
      projected = projectToImage(view, centre + anchor.size_m.cwiseProduct(offset), p);
      corners << imageToWidget(QPointF(p.x, p.y));
    }
    QRectF box = corners.boundingRect();
    const QPointF centre_w = imageToWidget(QPointF(pixel.x, pixel.y));
    painter.setBrush(Qt::NoBrush);
    painter.setPen(QPen(colour, highlighted ? 3.5 : 2.0, Qt::DashLine));
    if (projected) {
      painter.drawRect(box);
    } else {
      box = QRectF(centre_w - QPointF(kTrackedRadius, kTrackedRadius),
                   QSizeF(2 * kTrackedRadius, 2 * kTrackedRadius));
      painter.drawEllipse(box);
    }
    painter.setFont(labelFont(font(), highlighted));
    const QString text = tr("%1 (tracked)").arg(QString::fromStdString(anchor.id));
    const QRectF place = labels.place(box, labelSize(painter.font(), {text}));
    drawLabel(painter, place, {text}, colour, box);
  }
}

}  // namespace anchorlab::ui
