#pragma once

#include <QHash>
#include <QImage>
#include <QString>

#include <anchorlab/ui/snapshot_types.hpp>

namespace anchorlab::ui {

/// A small picture of each anchor's latest percept, cut from the colour image of the last frame
/// that observed it, for the annotation panel's candidates (the paper's Fig. 3).
///
/// add() runs for every snapshot, so while an anchor is observed it only notes the snapshot that
/// shows it, and the picture is cut when asked for. Once a snapshot with images no longer shows
/// the anchor, its picture is cut from the last one that did, and that snapshot is let go: only
/// the frames of the anchors observed now stay alive. (Keeping one snapshot per anchor, with its
/// images and cloud, for every anchor ever made held hundreds of MB in the monitor window after
/// half an hour of PCL phantoms, found by the soak.)
class AnchorThumbnails {
 public:
  /// Edge of a thumbnail, pixels.
  static constexpr int kSize = 40;

  /// Notes the anchors `snapshot`'s percepts became, when it carries images.
  void add(const SnapshotPtr& snapshot);
  void clear();
  /// The thumbnail of `anchor_id`, null if it was never seen with an image.
  QImage thumbnail(const QString& anchor_id) const;
  /// Snapshots held for pictures not yet cut: those of the anchors the newest snapshot with
  /// images shows.
  std::size_t heldSnapshots() const;

 private:
  /// The snapshot that last showed each anchor the newest snapshot with images shows.
  QHash<QString, SnapshotPtr> last_seen_;
  /// Pictures already cut, with the frame they were cut from.
  mutable QHash<QString, std::pair<std::size_t, QImage>> cut_;
};

}  // namespace anchorlab::ui
