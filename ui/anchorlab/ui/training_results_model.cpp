#include <utility>

#include <anchorlab/ui/training_results_model.hpp>

namespace anchorlab::ui {
namespace {

double metricOf(const learning::TrainingResult& result, int column) {
  switch (column) {
    case TrainingResultsModel::kAccuracy:
      return result.metrics.accuracy;
    case TrainingResultsModel::kPrecision:
      return result.metrics.precision;
    case TrainingResultsModel::kRecall:
      return result.metrics.recall;
    default:
      return result.metrics.f1;
  }
}

}  // namespace

TrainingResultsModel::TrainingResultsModel(QObject* parent) : QAbstractTableModel(parent) {}

void TrainingResultsModel::setResults(std::vector<learning::TrainingResult> results) {
  beginResetModel();
  results_ = std::move(results);
  endResetModel();
}

QString TrainingResultsModel::featureSetLabel(anchoring::FeatureSet set) {
  return set == anchoring::FeatureSet::kWithTime ? tr("A: with time") : tr("B: without time");
}

int TrainingResultsModel::rowCount(const QModelIndex& parent) const {
  return parent.isValid() ? 0 : static_cast<int>(results_.size());
}

int TrainingResultsModel::columnCount(const QModelIndex& parent) const {
  return parent.isValid() ? 0 : kColumnCount;
}

QVariant TrainingResultsModel::data(const QModelIndex& index, int role) const {
  if (!index.isValid() || index.row() >= rowCount() || index.column() >= kColumnCount) {
    return {};
  }
  const learning::TrainingResult& result = results_[static_cast<std::size_t>(index.row())];
  const int column = index.column();
  switch (role) {
    case Qt::DisplayRole:
      if (column == kKind) {
        return QString::fromUtf8(anchoring::matcherKindName(result.kind));
      }
      if (column == kFeatureSet) {
        return featureSetLabel(result.feature_set);
      }
      if (column == kSamples) {
        return QString::number(result.metrics.samples);
      }
      return QString::number(metricOf(result, column), 'f', 4);
    case Qt::UserRole:
      if (column == kSamples) {
        return static_cast<qulonglong>(result.metrics.samples);
      }
      if (column >= kAccuracy) {
        return metricOf(result, column);
      }
      return data(index, Qt::DisplayRole);
    case Qt::TextAlignmentRole:
      return column >= kAccuracy ? QVariant(Qt::AlignRight | Qt::AlignVCenter) : QVariant();
    case Qt::ToolTipRole:
      return tr("Model trained on %1").arg(QString::fromStdString(result.training_note));
    default:
      return {};
  }
}

QVariant TrainingResultsModel::headerData(int section, Qt::Orientation orientation,
                                          int role) const {
  if (orientation != Qt::Horizontal || role != Qt::DisplayRole) {
    return QAbstractTableModel::headerData(section, orientation, role);
  }
  switch (section) {
    case kKind:
      return tr("Kind");
    case kFeatureSet:
      return tr("Features");
    case kAccuracy:
      return tr("Accuracy");
    case kPrecision:
      return tr("Precision");
    case kRecall:
      return tr("Recall");
    case kF1:
      return tr("F1 (match)");
    case kSamples:
      return tr("Test samples");
    default:
      return {};
  }
}

}  // namespace anchorlab::ui
