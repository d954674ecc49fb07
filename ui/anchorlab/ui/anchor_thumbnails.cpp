#include <algorithm>

#include <QSet>

#include <anchorlab/ui/anchor_thumbnails.hpp>

namespace anchorlab::ui {
namespace {

/// The square around `percept_id`'s segment in `snapshot`'s colour image, scaled to `size`.
QImage cutOut(const pipeline::Snapshot& snapshot, const std::string& percept_id, int size) {
  const cv::Mat& bgr = snapshot.view->bgr;
  for (const pipeline::PerceptOutline& outline : snapshot.view->outlines) {
    if (outline.percept_id != percept_id || outline.box.area() == 0) {
      continue;
    }
    // A square with a margin, so thumbnails of tall and flat objects compare at one scale.
    const int side = std::max(outline.box.width, outline.box.height) * 5 / 4 + 4;
    const cv::Point centre = (outline.box.tl() + outline.box.br()) / 2;
    const cv::Rect square = cv::Rect(centre.x - side / 2, centre.y - side / 2, side, side) &
                            cv::Rect(0, 0, bgr.cols, bgr.rows);
    if (square.area() == 0) {
      return {};
    }
    const cv::Mat crop = bgr(square);
    const QImage image(crop.data, crop.cols, crop.rows, static_cast<int>(crop.step),
                       QImage::Format_BGR888);
    // copy(): a crop already of thumbnail size would otherwise share the frame's buffer.
    return image.scaled(size, size, Qt::KeepAspectRatio, Qt::SmoothTransformation).copy();
  }
  return {};
}

}  // namespace

void AnchorThumbnails::add(const SnapshotPtr& snapshot) {
  if (!snapshot || !snapshot->view || snapshot->view->bgr.type() != CV_8UC3 ||
      snapshot->view->bgr.empty()) {
    return;
  }
  QSet<QString> shown;
  for (const pipeline::PerceptOutcome& outcome : snapshot->percepts) {
    shown.insert(QString::fromStdString(outcome.anchor_id));
  }
  // An anchor this frame does not show keeps the picture of the last frame that did, cut now,
  // so that frame can go.
  for (auto it = last_seen_.begin(); it != last_seen_.end();) {
    if (shown.contains(it.key())) {
      ++it;
      continue;
    }
    thumbnail(it.key());
    it = last_seen_.erase(it);
  }
  for (const QString& anchor_id : shown) {
    last_seen_.insert(anchor_id, snapshot);
  }
}

void AnchorThumbnails::clear() {
  last_seen_.clear();
  cut_.clear();
}

std::size_t AnchorThumbnails::heldSnapshots() const {
  QSet<const pipeline::Snapshot*> held;
  for (const SnapshotPtr& snapshot : last_seen_) {
    held.insert(snapshot.get());
  }
  return static_cast<std::size_t>(held.size());
}

QImage AnchorThumbnails::thumbnail(const QString& anchor_id) const {
  const auto cached = cut_.constFind(anchor_id);
  const SnapshotPtr snapshot = last_seen_.value(anchor_id);
  if (!snapshot) {
    return cached != cut_.constEnd() ? cached->second : QImage();
  }
  if (cached != cut_.constEnd() && cached->first == snapshot->frame) {
    return cached->second;
  }
  QImage image;
  for (const pipeline::PerceptOutcome& outcome : snapshot->percepts) {
    if (QString::fromStdString(outcome.anchor_id) == anchor_id) {
      image = cutOut(*snapshot, outcome.percept_id, kSize);
    }
  }
  cut_.insert(anchor_id, {snapshot->frame, image});
  return image;
}

}  // namespace anchorlab::ui
