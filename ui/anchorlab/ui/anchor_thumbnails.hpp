#pragma once

#include <QHash>
#include <QImage>
#include <QString>

#include <anchorlab/ui/snapshot_types.hpp>

namespace anchorlab::ui {

/// A small picture of each anchor's latest percept, cut from the colour image of the last frame
/// that observed it, for the annotation panel's candidates (the paper's Fig. 3).
///
/// add() runs for every snapshot, so it only notes which snapshot last showed each anchor; the
/// picture is cut when asked for. That keeps one snapshot (and its images) alive per anchor.
class AnchorThumbnails {
 public:
  /// Edge of a thumbnail, pixels.
  static constexpr int kSize = 40;

  /// Notes the anchors `snapshot`'s percepts became, when it carries images.
  void add(const SnapshotPtr& snapshot);
  void clear();
  /// The thumbnail of `anchor_id`, null if it was never seen with an image.
  QImage thumbnail(const QString& anchor_id) const;

 private:
  QHash<QString, SnapshotPtr> last_seen_;
  /// Pictures already cut, with the frame they were cut from.
  mutable QHash<QString, std::pair<std::size_t, QImage>> cut_;
};

}  // namespace anchorlab::ui
