#pragma once

#include <QHash>
#include <QImage>
#include <QString>

#include <anchorlab/pipeline/snapshot.hpp>

namespace anchorlab::ui {

/// A small picture of each anchor's latest percept, cut from the colour image of the last frame
/// that observed it, for the annotation panel's candidates (the paper's Fig. 3).
class AnchorThumbnails {
 public:
  /// Edge of a thumbnail, pixels.
  static constexpr int kSize = 40;

  /// Takes the percepts of `snapshot` that re-acquired or acquired an anchor, when the
  /// snapshot carries images.
  void add(const pipeline::Snapshot& snapshot);
  void clear() { images_.clear(); }
  /// The thumbnail of `anchor_id`, null if none was seen with an image.
  QImage thumbnail(const QString& anchor_id) const { return images_.value(anchor_id); }

 private:
  QHash<QString, QImage> images_;
};

}  // namespace anchorlab::ui
