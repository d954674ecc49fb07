#pragma once

#include <vector>

#include <QAbstractTableModel>
#include <QString>

#include <anchorlab/learning/training_run.hpp>

namespace anchorlab::ui {

/// The results of a training run as a table, one row per kind × feature set in run order:
/// kind, feature set (the paper's column A or B), accuracy, precision, recall and F1 of the match
/// class, and the number of held-out samples. Display text has 4 decimals; Qt::UserRole gives
/// the raw numbers, and the tooltip what the row's model was trained on.
class TrainingResultsModel : public QAbstractTableModel {
  Q_OBJECT

 public:
  enum Column { kKind, kFeatureSet, kAccuracy, kPrecision, kRecall, kF1, kSamples, kColumnCount };

  explicit TrainingResultsModel(QObject* parent = nullptr);

  /// Replaces every row.
  void setResults(std::vector<learning::TrainingResult> results);
  const std::vector<learning::TrainingResult>& results() const { return results_; }

  /// "A: with time" or "B: without time".
  static QString featureSetLabel(anchoring::FeatureSet set);

  int rowCount(const QModelIndex& parent = QModelIndex()) const override;
  int columnCount(const QModelIndex& parent = QModelIndex()) const override;
  QVariant data(const QModelIndex& index, int role = Qt::DisplayRole) const override;
  QVariant headerData(int section, Qt::Orientation orientation,
                      int role = Qt::DisplayRole) const override;

 private:
  std::vector<learning::TrainingResult> results_;
};

}  // namespace anchorlab::ui
