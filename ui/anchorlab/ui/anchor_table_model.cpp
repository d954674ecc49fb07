#include <algorithm>
#include <cmath>

#include <QBrush>
#include <QColor>
#include <QString>
#include <QStringList>

#include <anchorlab/ui/anchor_palette.hpp>
#include <anchorlab/ui/anchor_table_model.hpp>
#include <anchorlab/ui/relation_texts.hpp>

namespace anchorlab::ui {
namespace {

QString text(const std::string& s) {
  return QString::fromStdString(s);
}

/// Dark enough to read on a white background, distinct for colour-blind users by lightness too.
QColor stateColor(anchoring::AnchorState state) {
  switch (state) {
    case anchoring::AnchorState::kObserved:
      return QColor(0x2e, 0x7d, 0x32);  // green
    case anchoring::AnchorState::kTracked:
      return QColor(0xb2, 0x6a, 0x00);  // amber
    case anchoring::AnchorState::kLost:
      break;
  }
  return QColor(0x80, 0x80, 0x80);  // grey
}

/// Metres to the millimetre, without "-0.000" for values that round to zero.
QString metres(double v) {
  constexpr double kHalfMillimetre = 0.0005;
  return QString::number(std::abs(v) < kHalfMillimetre ? 0.0 : v, 'f', 3);
}

QString formatPosition(const Eigen::Vector3d& p) {
  return QStringLiteral("(%1, %2, %3)").arg(metres(p.x()), metres(p.y()), metres(p.z()));
}

bool sameAnchors(const std::vector<pipeline::AnchorSummary>& old_anchors,
                 const std::vector<pipeline::AnchorSummary>& new_anchors) {
  if (new_anchors.size() < old_anchors.size()) {
    return false;
  }
  for (std::size_t i = 0; i < old_anchors.size(); ++i) {
    if (old_anchors[i].id != new_anchors[i].id) {
      return false;
    }
  }
  return true;
}

}  // namespace

AnchorTableModel::AnchorTableModel(QObject* parent) : QAbstractTableModel(parent) {}

void AnchorTableModel::setSnapshot(const pipeline::Snapshot& snapshot) {
  const auto& incoming = snapshot.anchors;
  if (!sameAnchors(anchors_, incoming)) {
    beginResetModel();
    anchors_ = incoming;
    endResetModel();
    return;
  }
  const int old_rows = static_cast<int>(anchors_.size());
  if (old_rows > 0) {
    std::copy(incoming.begin(), incoming.begin() + old_rows, anchors_.begin());
    emit dataChanged(index(0, 0), index(old_rows - 1, kColumnCount - 1));
  }
  if (incoming.size() > anchors_.size()) {
    beginInsertRows(QModelIndex(), old_rows, static_cast<int>(incoming.size()) - 1);
    anchors_.insert(anchors_.end(), incoming.begin() + old_rows, incoming.end());
    endInsertRows();
  }
}

void AnchorTableModel::clear() {
  beginResetModel();
  anchors_.clear();
  endResetModel();
}

int AnchorTableModel::rowCount(const QModelIndex& parent) const {
  return parent.isValid() ? 0 : static_cast<int>(anchors_.size());
}

int AnchorTableModel::columnCount(const QModelIndex& parent) const {
  return parent.isValid() ? 0 : kColumnCount;
}

QVariant AnchorTableModel::data(const QModelIndex& index, int role) const {
  if (!index.isValid() || index.row() >= rowCount() || index.column() >= kColumnCount) {
    return {};
  }
  const auto& anchor = anchors_[static_cast<std::size_t>(index.row())];
  switch (role) {
    case Qt::DisplayRole:
      return displayValue(anchor, index.column());
    case Qt::UserRole:
      return sortValue(anchor, index.column());
    case Qt::ForegroundRole:
      if (index.column() == kState) {
        return QBrush(stateColor(anchor.state));
      }
      return {};
    case Qt::DecorationRole:
      if (index.column() == kId) {
        return anchorColor(anchor.id);  // the swatch of the anchor's colour in every view
      }
      return {};
    case Qt::TextAlignmentRole:
      if (index.column() == kLastSeen || index.column() == kObservations ||
          index.column() == kParticles) {
        return static_cast<int>(Qt::AlignRight | Qt::AlignVCenter);
      }
      return {};
    case Qt::ToolTipRole:
      if (index.column() == kPosition) {
        const auto& s = anchor.size_m;
        return QStringLiteral("position (m) %1\nsize (m) %2 × %3 × %4")
            .arg(formatPosition(anchor.position_m))
            .arg(metres(s.x()), metres(s.y()), metres(s.z()));
      }
      return {};
    default:
      return {};
  }
}

QVariant AnchorTableModel::displayValue(const pipeline::AnchorSummary& anchor, int column) const {
  switch (column) {
    case kId:
      return text(anchor.id);
    case kClass:
      return text(anchor.class_label);
    case kColor:
      return text(anchor.color_word);
    case kState:
      return QString::fromLatin1(anchoring::anchorStateName(anchor.state));
    case kLastSeen:
      return QString::number(anchor.last_observed_s, 'f', 3);
    case kPosition:
      return formatPosition(anchor.position_m);
    case kObservations:
      return QString::number(static_cast<qulonglong>(anchor.observation_count));
    case kParticles:
      return anchor.state == anchoring::AnchorState::kTracked && anchor.belief
                 ? QString::number(static_cast<qulonglong>(anchor.belief->particle_count))
                 : QString();
    case kRelation:
      return relationText(anchor);
    default:
      return {};
  }
}

QString AnchorTableModel::relationText(const pipeline::AnchorSummary& anchor) {
  QStringList texts;
  // A merge is the anchoring system's own finding (two objects in one segment), shown first.
  if (anchor.merged_with) {
    texts << QStringLiteral("merged with %1").arg(QString::fromStdString(*anchor.merged_with));
  }
  if (anchor.state == anchoring::AnchorState::kTracked && anchor.belief) {
    texts << shownRelationTexts(*anchor.belief);
  }
  return texts.join(QStringLiteral("; "));
}

QVariant AnchorTableModel::sortValue(const pipeline::AnchorSummary& anchor, int column) const {
  switch (column) {
    case kState:
      // observed < tracked < lost: the order of certainty.
      return static_cast<int>(anchor.state);
    case kLastSeen:
      return anchor.last_observed_s;
    case kPosition:
      return anchor.position_m.norm();
    case kObservations:
      return static_cast<qulonglong>(anchor.observation_count);
    case kParticles:
      return anchor.belief ? static_cast<qulonglong>(anchor.belief->particle_count) : 0ULL;
    default:
      return displayValue(anchor, column);
  }
}

QVariant AnchorTableModel::headerData(int section, Qt::Orientation orientation, int role) const {
  if (orientation != Qt::Horizontal) {
    return QAbstractTableModel::headerData(section, orientation, role);
  }
  if (role == Qt::DisplayRole) {
    switch (section) {
      case kId:
        return tr("id");
      case kClass:
        return tr("class");
      case kColor:
        return tr("colour");
      case kState:
        return tr("state");
      case kLastSeen:
        return tr("last seen (s)");
      case kPosition:
        return tr("position (m)");
      case kObservations:
        return tr("observations");
      case kParticles:
        return tr("particles");
      case kRelation:
        return tr("believed relations");
      default:
        return {};
    }
  }
  if (role == Qt::ToolTipRole && section == kPosition) {
    return tr("Believed position x, y, z in metres (the particle mean while tracked)");
  }
  return {};
}

}  // namespace anchorlab::ui
