#pragma once

#include <vector>

#include <QAbstractTableModel>

#include <anchorlab/pipeline/snapshot.hpp>

namespace anchorlab::ui {

/// The anchors of the permanent world model in the newest snapshot, one row per anchor, oldest
/// first. Display texts under Qt::DisplayRole; under Qt::UserRole the value to sort by (numbers
/// for numeric columns, so a QSortFilterProxyModel with sortRole Qt::UserRole sorts them right).
class AnchorTableModel : public QAbstractTableModel {
  Q_OBJECT

 public:
  enum Column {
    kId,
    kClass,
    kColor,
    kState,
    kLastSeen,  ///< stream time of the last observation, seconds
    kPosition,  ///< "(x, y, z)" in metres; sorts by distance from the origin
    kObservations,
    kParticles,  ///< particles behind a tracked anchor's belief, empty otherwise
    /// "merged with cup-1", and a tracked anchor's believed relations,
    /// "block-1 under cup-2 0.91; …"
    kRelation,
    kColumnCount
  };

  explicit AnchorTableModel(QObject* parent = nullptr);

  /// Shows `snapshot.anchors`. When the anchors only grew (the usual case: the world model never
  /// forgets), existing rows are updated in place and new ones inserted, so views keep their
  /// selection; otherwise (e.g. after a restart) the model resets.
  void setSnapshot(const pipeline::Snapshot& snapshot);
  /// Removes every row.
  void clear();

  /// The relations of `anchor` as the relation column shows them, joined by "; ": "merged with
  /// cup-1" while its segment is merged with another's, then a tracked anchor's believed
  /// relations (shownRelationTexts), e.g. "block-1 under cup-2 0.91"; empty when there are none.
  static QString relationText(const pipeline::AnchorSummary& anchor);

  /// The anchor shown in `row`; `row` must be in [0, rowCount()).
  const pipeline::AnchorSummary& anchorAt(int row) const { return anchors_.at(row); }

  int rowCount(const QModelIndex& parent = QModelIndex()) const override;
  int columnCount(const QModelIndex& parent = QModelIndex()) const override;
  QVariant data(const QModelIndex& index, int role = Qt::DisplayRole) const override;
  QVariant headerData(int section, Qt::Orientation orientation,
                      int role = Qt::DisplayRole) const override;

 private:
  QVariant displayValue(const pipeline::AnchorSummary& anchor, int column) const;
  QVariant sortValue(const pipeline::AnchorSummary& anchor, int column) const;

  std::vector<pipeline::AnchorSummary> anchors_;
};

}  // namespace anchorlab::ui
